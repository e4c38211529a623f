#pragma once
// The kernel of every neighbour pair, evaluated once per point cloud.
//
// Within one step the same pairs (a, b) of a cloud pass through half a dozen kernel sums: the
// density, the free-surface test, the gradient corrections, the PPE rows, the pressure gradient,
// the viscous rows. Each evaluation of W or grad W costs a square root, a division and a branch
// on q = r/h < 1 that the processor cannot predict (a particle's neighbours fall on both sides in
// no order). evaluate_pair_kernel() stores r_ab, W(r_ab) and dW/dr(r_ab) per list entry once;
// a PairKernel reads them back. It computes the same expressions as CubicSplineKernel, so every
// sum is the same to the bit with or without the table
// (doc/decisions/0034-kernel-evaluated-once-per-pair.md).
//
// A PairKernel uses the table only for the positions it was evaluated at (the same vector, by
// address, and the same smoothing length); for any other points (the shifting step's moved
// particles, a list without a table) it evaluates the kernel as before.

#include <cstddef>
#include <vector>

#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/vec2.hpp"

namespace runout::sph {

// r_ab = |x_a - x_b|, W(r_ab) and dW/dr(r_ab) for every entry of `list` (found for `points`), in
// the list; `points` must outlive the list's use and stay unchanged (the table records its
// address). OpenMP over targets.
void evaluate_pair_kernel(const std::vector<Vec2>& points, const CubicSplineKernel& kernel,
                          NeighbourList& list);

// The kernel of entry k of a list: target a, neighbour b = list.indices[k], x_ab = x_a - x_b of
// `points`. Without a table for `points` it evaluates the kernel; with one it reads r, W and dW/dr
// (and reads the positions only for the direction of the gradient).
class PairKernel {
 public:
  PairKernel(const NeighbourList& list, const std::vector<Vec2>& points,
             const CubicSplineKernel& kernel)
      : kernel_(kernel),
        points_(points.data()),
        tabled_(list.kernel_points == &points &&
                list.kernel_smoothing_length == kernel.smoothing_length() &&
                list.distance.size() == list.pair_count()),
        distance_(list.distance.data()),
        value_(list.kernel_value.data()),
        slope_(list.kernel_slope.data()) {}

  bool tabled() const { return tabled_; }
  // r_ab
  double distance(std::size_t k, std::size_t a, std::size_t b) const {
    return tabled_ ? distance_[k] : norm(points_[a] - points_[b]);
  }
  // W(r_ab)
  double value(std::size_t k, std::size_t a, std::size_t b) const {
    return tabled_ ? value_[k] : kernel_.value(norm(points_[a] - points_[b]));
  }
  // dW/dr at r = r_ab, as distance() gave it
  double slope(std::size_t k, double r) const {
    return tabled_ ? slope_[k] : kernel_.derivative(r);
  }
  // grad_a W_ab, as CubicSplineKernel::gradient computes it: (dW/dr / r) x_ab, zero at r = 0.
  Vec2 gradient(std::size_t k, std::size_t a, std::size_t b) const {
    const Vec2 x_ab = points_[a] - points_[b];
    if (!tabled_) return kernel_.gradient(x_ab);
    const double r = distance_[k];
    if (r <= 0.0) return {};
    return (slope_[k] / r) * x_ab;
  }

 private:
  const CubicSplineKernel& kernel_;
  const Vec2* points_;
  bool tabled_;
  const double* distance_;
  const double* value_;
  const double* slope_;
};

}  // namespace runout::sph
