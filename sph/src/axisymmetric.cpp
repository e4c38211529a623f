// Axisymmetric (r, z) operators of the ISPH model (see axisymmetric.hpp).

#include "runout/sph/axisymmetric.hpp"

#include "runout/sph/pair_kernel.hpp"

namespace runout::sph {

std::vector<double> ring_density(const std::vector<Vec2>& points, const NeighbourList& neighbours,
                                 std::size_t fluid_count, std::size_t real_count,
                                 const std::vector<double>& ring_mass,
                                 const CubicSplineKernel& kernel) {
  std::vector<double> density(fluid_count);
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    double sum = ring_mass[a] * kernel.value(0.0);
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      sum += ring_mass[b] * pair.value(k, a, b);
    }
    density[a] = sum / points[a].x;
  }
  return density;
}

std::vector<double> hoop_strain_rate(const std::vector<Vec2>& position,
                                     const std::vector<Vec2>& velocity) {
  std::vector<double> rate(position.size());
  for (std::size_t a = 0; a < position.size(); ++a) rate[a] = velocity[a].x / position[a].x;
  return rate;
}

}  // namespace runout::sph
