// The front of an ISPH deposit (sph/diagnostics.hpp): the main body, a detached clump ahead of it
// left out, a residue left behind at the back wall not mistaken for it.

#include <gtest/gtest.h>

#include <vector>

#include "runout/common/runout_metrics.hpp"
#include "runout/sph/diagnostics.hpp"

using runout::sph::Vec2;

namespace {

// A lattice block [x0, x0 + columns dx] x [0, rows dx], centres at (x0 + (i + 1/2) dx, (j + 1/2) dx).
std::vector<Vec2> block(double x0, int columns, int rows, double dx) {
  std::vector<Vec2> points;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) points.push_back({x0 + (i + 0.5) * dx, (j + 0.5) * dx});
  return points;
}

}  // namespace

TEST(DepositFront, DetachedClumpIsNotPartOfTheDeposit) {
  // Body: 40 x 10 particles of dx = 1 mm on [0, 0.04] m; a 2 x 2 clump, 2 mm thick, 30 mm ahead
  // (a gap far above 2h). The clump is a "layer" thicker than d_s = 1 mm: without the cut it would
  // be the front.
  const double dx = 1e-3, h = 1.3 * dx;
  std::vector<Vec2> points = block(0.0, 40, 10, dx);
  const std::vector<Vec2> clump = block(0.070, 2, 2, dx);
  points.insert(points.end(), clump.begin(), clump.end());

  const double cut = runout::sph::particle_front(points, h);
  EXPECT_NEAR(cut, 0.0395, 1e-12);  // the last particle column of the body
  const auto body = runout::sph::thickness_profile(points, dx, dx, 0.1, cut);
  const auto all = runout::sph::thickness_profile(points, dx, dx, 0.1);
  // Linear interpolation between the last covered bin (centre 0.0395 m, thickness 10 mm) and the
  // empty bin at 0.0405 m: the 1 mm level is crossed at 0.0395 + (10 - 1)/10 * 1e-3 m.
  EXPECT_NEAR(runout::common::front_position(body, 1e-3), 0.0395 + 0.9e-3, 1e-12);
  // Without the cut, the clump's far bin (centre 0.0715 m, 2 mm) is the front.
  EXPECT_GT(runout::common::front_position(all, 1e-3), 0.0715);
}

TEST(DepositFront, ResidueAtTheBackWallIsNotTheMainBody) {
  // On a slope steeper than the friction angle the mass slides away and leaves a few particles
  // held by the no-slip back wall: a 3 x 2 residue at the wall, the 40 x 10 body 0.2 m down the
  // bed. The main body is the larger group: its front is its last particle column.
  const double dx = 1e-3, h = 1.3 * dx;
  std::vector<Vec2> points = block(0.0, 3, 2, dx);
  const std::vector<Vec2> body = block(0.2, 40, 10, dx);
  points.insert(points.end(), body.begin(), body.end());
  EXPECT_NEAR(runout::sph::particle_front(points, h), 0.2395, 1e-12);
}
