#pragma once
// Cell-linked-list neighbour search (Monaghan 1992 §9; Hockney & Eastwood 1988): points are
// sorted into square cells of side >= the search radius, and each target gathers the points of
// its 3x3 block of cells. Rebuilt every step. The result is a compressed list per target (CSR),
// in ascending point index, so every later sum over neighbours is a gather in a fixed order and
// results do not depend on the number of OpenMP threads.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runout/sph/vec2.hpp"

namespace runout::sph {

struct NeighbourList {
  // Neighbours of target t (a point index in [first_target, first_target + target_count)):
  // indices[offsets[t - first_target] .. offsets[t - first_target + 1]), the target itself excluded.
  std::size_t first_target = 0;
  std::vector<std::size_t> offsets;
  // 32-bit point indices: half the memory traffic of every sum over neighbours (a cloud has
  // fewer than 2^32 points: NeighbourSearch::find refuses more).
  std::vector<std::uint32_t> indices;

  // The kernel at every entry, r_ab, W(r_ab) and dW/dr(r_ab), when the list's owner has evaluated
  // it for the positions `kernel_points` (evaluate_pair_kernel, pair_kernel.hpp); empty after
  // every search.
  const std::vector<Vec2>* kernel_points = nullptr;
  double kernel_smoothing_length = 0.0;
  std::vector<double> distance, kernel_value, kernel_slope;

  std::size_t begin(std::size_t target) const { return offsets[target - first_target]; }
  std::size_t end(std::size_t target) const { return offsets[target - first_target + 1]; }
  std::size_t pair_count() const { return indices.size(); }
};

// The search with its work arrays, kept from one call to the next (a step's phases own their
// buffers, doc/decisions/0028-isph-point-cloud-and-phases.md).
class NeighbourSearch {
 public:
  // All points within `radius` (strictly less) of each target among `points`, into `list` (its
  // storage reused). Targets are the points [first_target, first_target + target_count). OpenMP
  // over targets.
  void find(const std::vector<Vec2>& points, std::size_t first_target, std::size_t target_count,
            double radius, NeighbourList& list);

 private:
  std::vector<std::size_t> cell_start_, point_cell_, fill_;
  std::vector<std::uint32_t> sorted_;
  std::vector<Vec2> sorted_position_;
  std::vector<std::vector<std::uint32_t>> blocks_;
};

// NeighbourSearch::find into a new list.
NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t first_target,
                              std::size_t target_count, double radius);

}  // namespace runout::sph
