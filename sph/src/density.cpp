// Kernel-sum densities (see density.hpp).

#include "runout/sph/density.hpp"

#include <cmath>

#include "runout/sph/pair_kernel.hpp"

namespace runout::sph {

std::vector<double> kernel_density(const std::vector<Vec2>& points, const NeighbourList& neighbours,
                                   std::size_t fluid_count, std::size_t real_count, double mass,
                                   const CubicSplineKernel& kernel) {
  std::vector<double> density(fluid_count);
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    double sum = kernel.value(0.0);
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      sum += pair.value(k, a, b);
    }
    density[a] = mass * sum;
  }
  return density;
}

double lattice_reference_density(const CubicSplineKernel& kernel, double spacing, double mass) {
  const long reach = static_cast<long>(std::ceil(kernel.support_radius() / spacing)) + 1;
  double sum = 0.0;
  for (long j = -reach; j <= reach; ++j)
    for (long i = -reach; i <= reach; ++i)
      sum += kernel.value(spacing * std::hypot(static_cast<double>(i), static_cast<double>(j)));
  return mass * sum;
}

}  // namespace runout::sph
