// The kernel of every neighbour pair, evaluated once per point cloud (see pair_kernel.hpp).

#include "runout/sph/pair_kernel.hpp"

namespace runout::sph {

void evaluate_pair_kernel(const std::vector<Vec2>& points, const CubicSplineKernel& kernel,
                          NeighbourList& list) {
  const std::size_t pairs = list.pair_count();
  list.distance.resize(pairs);
  list.kernel_value.resize(pairs);
  list.kernel_slope.resize(pairs);
  const long targets = static_cast<long>(list.offsets.empty() ? 0 : list.offsets.size() - 1);
#pragma omp parallel for schedule(static)
  for (long t = 0; t < targets; ++t) {
    const std::size_t a = list.first_target + static_cast<std::size_t>(t);
    for (std::size_t k = list.begin(a); k < list.end(a); ++k) {
      const double r = norm(points[a] - points[list.indices[k]]);
      list.distance[k] = r;
      kernel.value_and_derivative(r, list.kernel_value[k], list.kernel_slope[k]);
    }
  }
  list.kernel_points = &points;
  list.kernel_smoothing_length = kernel.smoothing_length();
}

}  // namespace runout::sph
