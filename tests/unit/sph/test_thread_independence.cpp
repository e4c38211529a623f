// Results of the ISPH step do not depend on the number of OpenMP threads (gather loops, no
// scattered adds, fixed neighbour order): two threads reproduce one thread to round-off.
// This test sets the thread count itself (it is the property under test).

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "runout/sph/isph_solver.hpp"

using namespace runout::sph;
namespace rh = runout::common::rheology;

namespace {

std::vector<Vec2> run(int threads) {
  omp_set_num_threads(threads);
  rh::Material material;
  material.bulk_density = 1590.0;
  material.mu_i = {0.6009, 0.8391, 0.279, 1e-3, 2650.0, 0.6};
  Scene scene;
  scene.spacing = 4e-3;
  scene.bulk_density = 1590.0;
  scene.gravity = {0.0, -9.81};
  scene.height_scale = 0.04;
  add_lattice_block(scene.fluid, 0.0, 0.06, 0.0, 0.04, scene.spacing);
  scene.planes.has_left = true;
  scene.planes.bed_x_max = 0.3;
  add_walls(scene, 3, 0.06);
  SphOptions options;
  options.spacing = scene.spacing;
  IsphSolver solver(scene, material, rh::RheologyKind::mu_i, options);
  solver.set_hydrostatic_pressure();
  for (int k = 0; k < 30; ++k) solver.step(solver.stable_time_step());
  return solver.positions();
}

}  // namespace

TEST(ThreadIndependence, TwoThreadsReproduceOne) {
  const int saved = omp_get_max_threads();
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  double difference = 0.0, travel = 0.0;
  for (std::size_t a = 0; a < one.size(); ++a) {
    difference = std::max(difference, norm(one[a] - two[a]));
    travel = std::max(travel, std::abs(one[a].x));
  }
  // Round-off only: the CG dot products are sequential in Eigen, the mat-vec is row-parallel.
  EXPECT_LE(difference, 1e-12 * travel);
}
