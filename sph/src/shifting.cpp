// Fickian particle shifting (see shifting.hpp).

#include "runout/sph/shifting.hpp"

#include <algorithm>
#include <cmath>

namespace runout::sph {

double shift_particles(std::vector<Vec2>& points, const std::vector<Vec2>& velocity,
                       const NeighbourList& neighbours, std::size_t fluid_count,
                       std::size_t real_count, const std::vector<char>& free_surface,
                       double volume, double spacing, double dt, const CubicSplineKernel& kernel) {
  constexpr double coefficient = 2.0, tensile = 0.2;  // A and R of Lind et al. 2012
  const double h = kernel.smoothing_length();
  const double reference = kernel.value(spacing);
  std::vector<Vec2> shift(fluid_count);
  const long n = static_cast<long>(fluid_count);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    if (free_surface[a]) continue;
    Vec2 gradient{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      const Vec2 x_ab = points[a] - points[b];
      const double ratio = kernel.value(norm(x_ab)) / reference;
      gradient += (volume * (1.0 + tensile * ratio * ratio * ratio * ratio)) * kernel.gradient(x_ab);
    }
    Vec2 dr = (-coefficient * h * norm(velocity[a]) * dt) * gradient;
    const double length = norm(dr), cap = 0.2 * spacing;
    if (length > cap) dr = (cap / length) * dr;
    shift[a] = dr;
  }
  double largest = 0.0;
  for (std::size_t a = 0; a < fluid_count; ++a) {
    points[a] += shift[a];
    largest = std::max(largest, norm(shift[a]));
  }
  return largest;
}

}  // namespace runout::sph
