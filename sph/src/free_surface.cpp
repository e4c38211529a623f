// Two-step free-surface detection (see free_surface.hpp).

#include "runout/sph/free_surface.hpp"

#include "runout/sph/pair_kernel.hpp"

namespace runout::sph {

std::vector<char> detect_free_surface(const std::vector<Vec2>& points,
                                      const NeighbourList& neighbours, std::size_t fluid_count,
                                      std::size_t real_count, const std::vector<double>& volume,
                                      const CubicSplineKernel& kernel,
                                      const FreeSurfaceParameters& parameters) {
  std::vector<char> surface(fluid_count, 0);
  const double h = kernel.smoothing_length();
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    Vec2 gradient_sum{};
    std::size_t count = 0;
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      gradient_sum += volume[b] * pair.gradient(k, a, b);
      if (b < fluid_count) ++count;
    }
    if (count < parameters.min_neighbours) {
      surface[a] = 1;
      continue;
    }
    const double magnitude = norm(gradient_sum);
    // Step 1, eq. (26) corrected: candidate.
    if (!(h * magnitude > parameters.threshold)) continue;
    // Step 2, eq. (25) with the outward sign and eq. (27) corrected: the cone test.
    const Vec2 outward = (-1.0 / magnitude) * gradient_sum;
    bool neighbour_in_cone = false;
    // Only fluid neighbours can cover a free surface: the dummies of a side wall rising above the
    // fluid level would otherwise hide the surface particles touching that wall. "Within the cone"
    // is strict (the paper: an angle smaller than 45 deg), with a round-off margin, so that a
    // lattice corner, whose neighbours lie exactly on the cone, stays surface.
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a) && !neighbour_in_cone; ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= fluid_count) continue;
      const Vec2 x_ba = points[b] - points[a];
      const double r = norm(x_ba);
      if (r > 0.0 && dot(outward, x_ba) > parameters.cone_cos * r * (1.0 + 1e-9))
        neighbour_in_cone = true;
    }
    surface[a] = neighbour_in_cone ? 0 : 1;
  }
  return surface;
}

}  // namespace runout::sph
