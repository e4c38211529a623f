// The front of an ISPH deposit (sph/diagnostics.hpp): the body connected to the back wall, a
// detached clump ahead of it left out.

#include <gtest/gtest.h>

#include <vector>

#include "runout/common/runout_metrics.hpp"
#include "runout/sph/diagnostics.hpp"

using runout::sph::Vec2;

namespace {

// A lattice block [0, width] x [0, height] of spacing dx (centres at (i + 1/2) dx).
std::vector<Vec2> block(double x0, double width, double height, double dx) {
  std::vector<Vec2> points;
  for (double y = 0.5 * dx; y < height; y += dx)
    for (double x = x0 + 0.5 * dx; x < x0 + width; x += dx) points.push_back({x, y});
  return points;
}

}  // namespace

TEST(DepositFront, DetachedClumpIsNotPartOfTheDeposit) {
  // Body: 40 x 10 particles of dx = 1 mm on [0, 0.04] m; a 2 x 2 clump, 2 mm thick, 30 mm ahead
  // (a gap far above 2h). The clump is a "layer" thicker than d_s = 1 mm: without the cut it would
  // be the front.
  const double dx = 1e-3, h = 1.3 * dx;
  std::vector<Vec2> points = block(0.0, 0.04, 0.01, dx);
  const std::vector<Vec2> clump = block(0.070, 0.002, 0.002, dx);
  points.insert(points.end(), clump.begin(), clump.end());

  const double cut = runout::sph::particle_front(points, h);
  EXPECT_DOUBLE_EQ(cut, 0.0395);  // the last particle column of the body
  const auto body = runout::sph::thickness_profile(points, dx, dx, 0.1, cut);
  const auto all = runout::sph::thickness_profile(points, dx, dx, 0.1);
  // Linear interpolation between the last covered bin (centre 0.0395 m, thickness 10 mm) and the
  // empty bin at 0.0405 m: the 1 mm level is crossed at 0.0395 + (10 - 1)/10 * 1e-3 m.
  EXPECT_NEAR(runout::common::front_position(body, 1e-3), 0.0395 + 0.9e-3, 1e-12);
  // Without the cut, the clump's far bin (centre 0.0715 m, 2 mm) is the front.
  EXPECT_GT(runout::common::front_position(all, 1e-3), 0.0715);
}
