// Unit tests of IsphSolver::state() and restore() (isph_solver.hpp) and their checkpoint fields
// (isph_checkpoint.hpp): a solver restored from the state after step 15 (or the first step after
// it that is checkpoint_ready) takes the next 25 steps bit for bit as the solver that never
// stopped, on one thread, for the default options and for the explicit predictor (whose step
// size reads max_viscosity); the viscous coarse level is kept over coarse_reuse_steps steps.

#include <gtest/gtest.h>

#include <cstring>

#include "runout/sph/isph_checkpoint.hpp"
#include "runout/sph/isph_solver.hpp"

using namespace runout::sph;
namespace rh = runout::common::rheology;

namespace {

rh::Material material() {
  rh::Material m;
  m.bulk_density = 1590.0;
  m.mu_i = {0.6009, 0.8391, 0.279, 1e-3, 2650.0, 0.6};
  return m;
}

Scene column() {
  Scene scene;
  scene.spacing = 4e-3;
  scene.bulk_density = 1590.0;
  scene.gravity = {0.0, -9.81};
  scene.height_scale = 0.04;
  add_lattice_block(scene.fluid, 0.0, 0.06, 0.0, 0.04, scene.spacing);
  scene.planes.has_left = true;
  scene.planes.bed_x_max = 0.3;
  add_walls(scene, 3, 0.06);
  return scene;
}

void run_steps(IsphSolver& solver, int steps) {
  for (int k = 0; k < steps; ++k) solver.step(solver.stable_time_step());
}

bool same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

void expect_bitwise_continuation(const SphOptions& options, rh::RheologyKind kind,
                                 bool through_checkpoint) {
  IsphSolver whole(column(), material(), kind, options);
  whole.set_hydrostatic_pressure();
  run_steps(whole, 15);
  // A checkpoint waits for a step after which nothing is kept beyond the state (the viscous
  // step's coarse level, rebuilt every coarse_reuse_steps steps): fewer than that many steps.
  int waited = 0;
  while (!whole.checkpoint_ready()) {
    run_steps(whole, 1);
    ++waited;
  }
  EXPECT_LT(waited, options.viscous.coarse_reuse_steps);
  IsphState saved = whole.state();
  run_steps(whole, 25);

  if (through_checkpoint) {
    runout::common::CheckpointWriter out;
    save_isph_state(out, saved);
    runout::common::CheckpointReader in(out.content(), "isph");
    saved = restore_isph_state(in);
    EXPECT_TRUE(in.at_end());
  }
  // The solver restored into has stepped on its own and keeps a coarse level of its own state,
  // which restore() must drop.
  IsphSolver resumed(column(), material(), kind, options);
  resumed.set_hydrostatic_pressure();
  run_steps(resumed, 2);
  resumed.restore(saved);
  run_steps(resumed, 25);
  EXPECT_EQ(resumed.time(), whole.time());
  EXPECT_EQ(resumed.steps(), whole.steps());
  EXPECT_TRUE(same_bits(resumed.positions(), whole.positions()));
  EXPECT_TRUE(same_bits(resumed.velocities(), whole.velocities()));
  EXPECT_EQ(resumed.pressure(), whole.pressure());
  EXPECT_EQ(resumed.viscosity(), whole.viscosity());
  EXPECT_EQ(resumed.free_surface(), whole.free_surface());
  EXPECT_EQ(resumed.stable_time_step(), whole.stable_time_step());
  EXPECT_EQ(resumed.ppe_iterations_total(), whole.ppe_iterations_total());
  EXPECT_EQ(resumed.viscous_iterations_total(), whole.viscous_iterations_total());
  EXPECT_EQ(resumed.inertial_number_evaluations(), whole.inertial_number_evaluations());
  EXPECT_EQ(resumed.wall_contacts(), whole.wall_contacts());
  EXPECT_EQ(resumed.max_density_error(), whole.max_density_error());
}

TEST(IsphState, ARestoredSolverContinuesBitForBit) {
  SphOptions options;
  options.spacing = 4e-3;
  expect_bitwise_continuation(options, rh::RheologyKind::mu_i, false);
  expect_bitwise_continuation(options, rh::RheologyKind::coulomb, true);
}

TEST(IsphState, ARestoredExplicitPredictorContinuesBitForBit) {
  SphOptions options;
  options.spacing = 4e-3;
  options.predictor.scheme = PredictorKind::explicit_stress;
  options.shifting.enabled = false;
  expect_bitwise_continuation(options, rh::RheologyKind::mu_i, true);
}

TEST(IsphState, TheViscousCoarseLevelIsBuiltOnceEveryReuseSteps) {
  SphOptions options;
  options.spacing = 4e-3;
  for (const long reuse : {1L, 4L}) {
    options.viscous.coarse_reuse_steps = reuse;
    IsphSolver solver(column(), material(), rh::RheologyKind::coulomb, options);
    solver.set_hydrostatic_pressure();
    EXPECT_TRUE(solver.checkpoint_ready());
    int ready = 0;
    for (int step = 1; step <= 16; ++step) {
      run_steps(solver, 1);
      if (solver.checkpoint_ready()) ++ready;
    }
    // Built at steps 1, 1 + reuse, 1 + 2 reuse, ...; ready after the last step of each cycle.
    EXPECT_EQ(solver.viscous_coarse_builds(), 16 / reuse) << reuse;
    EXPECT_EQ(ready, 16 / reuse) << reuse;
  }
}

TEST(IsphState, AStateOfAnotherLatticeIsRefused) {
  SphOptions options;
  options.spacing = 4e-3;
  IsphSolver solver(column(), material(), rh::RheologyKind::coulomb, options);
  IsphState state = solver.state();
  state.position.pop_back();
  EXPECT_THROW(solver.restore(state), std::invalid_argument);
}

}  // namespace
