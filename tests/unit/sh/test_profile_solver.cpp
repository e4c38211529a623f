// Unit tests of profile_solver.hpp: cell averages, instability detection, landing on times.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "runout/common/run_control.hpp"
#include "runout/sh/profile_solver.hpp"

namespace runout::sh {
namespace {

ProfileProblem dam_break(long cells) {
  ProfileProblem problem;
  problem.grid = Grid::planar(cells, 2.0);
  problem.right = BoundaryKind::open;
  problem.depth = cell_averages(problem.grid, [](double s) { return s < 0.5 ? 1.0 : 0.0; }, {0.5});
  problem.discharge.assign(problem.depth.size(), 0.0);
  return problem;
}

TEST(ProfileSolver, CellAveragesAreExactForPiecewisePolynomials) {
  const Grid grid = Grid::planar(7, 1.0);
  const auto averages = cell_averages(grid, [](double s) { return s < 0.3 ? s * s : 2.0; }, {0.3});
  for (long i = 0; i < 7; ++i) {
    const double a = static_cast<double>(i) / 7.0, b = static_cast<double>(i + 1) / 7.0;
    const double cut = std::clamp(0.3, a, b);
    const double exact = ((cut * cut * cut - a * a * a) / 3.0 + 2.0 * (b - cut)) / (b - a);
    EXPECT_NEAR(averages[i], exact, 4e-15);  // round-off of the quadrature sum
  }
  // Axisymmetric: area-weighted, (1/V) int f r dr.
  const Grid radial = Grid::axisymmetric_grid(4, 1.0);
  const auto disc = cell_averages(radial, [](double r) { return r < 0.6 ? 1.0 : 0.0; }, {0.6});
  EXPECT_NEAR(disc[2], (0.6 * 0.6 - 0.5 * 0.5) / (0.75 * 0.75 - 0.5 * 0.5), 1e-15);
}

TEST(ProfileSolver, NonFiniteStateIsReportedWithCellPositionAndTime) {
  ProfileProblem problem = dam_break(20);
  problem.depth[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    ProfileSolver solver(problem, ProfileNumerics{});
    FAIL() << "no SimulationError";
  } catch (const common::SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cell 3"), std::string::npos) << message;
    EXPECT_NE(message.find("s = 0.35"), std::string::npos) << message;
    EXPECT_NE(message.find("depth = nan"), std::string::npos) << message;
    EXPECT_NE(message.find("t = 0"), std::string::npos) << message;
  }
}

TEST(ProfileSolver, AStepFarBeyondTheCflLimitIsCaught) {
  // dt = 50 dx / c: the explicit scheme blows up (negative depth or non-finite values) and the
  // solver must stop with a SimulationError instead of carrying on.
  ProfileProblem problem = dam_break(40);
  ProfileNumerics numerics;
  numerics.fixed_step = 50.0 * problem.grid.dx / std::sqrt(9.81);
  ProfileSolver solver(problem, numerics);
  EXPECT_THROW(
      {
        for (int n = 0; n < 200; ++n) solver.step(numerics.fixed_step);
      },
      common::SimulationError);
}

TEST(ProfileSolver, AdvanceToLandsExactlyAndConservesMass) {
  ProfileProblem problem = dam_break(50);
  problem.right = BoundaryKind::wall;
  ProfileSolver solver(problem, ProfileNumerics{});
  const double volume = solver.volume();
  solver.advance_to(0.123);
  EXPECT_DOUBLE_EQ(solver.time(), 0.123);
  EXPECT_NEAR(solver.volume() / volume, 1.0, 1e-14);
  const auto counters = solver.counters();
  EXPECT_EQ(counters.at("steps"), static_cast<double>(solver.steps()));
  // Heun–Euler with the step hook: two RHS evaluations per step (+1 at the start).
  EXPECT_LE(counters.at("rhs_evaluations"), 2.0 * static_cast<double>(solver.steps()) + 1.0);
}

}  // namespace
}  // namespace runout::sh
