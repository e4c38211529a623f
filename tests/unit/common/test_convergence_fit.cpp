// Observed orders of convergence (common/include/runout/common/convergence_fit.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "runout/common/convergence_fit.hpp"

using runout::common::fit_convergence_order;
using runout::common::richardson_order;

TEST(ConvergenceFit, RecoversSecondOrderOfExactPowerLaw) {
  // Synthetic error = 3 h^2: the log-log line has slope 2 and intercept ln 3 exactly.
  std::vector<double> spacing, error;
  for (double h = 0.1; h > 0.005; h /= 2.0) {
    spacing.push_back(h);
    error.push_back(3.0 * h * h);
  }
  const auto fit = fit_convergence_order(spacing, error);
  EXPECT_NEAR(fit.order, 2.0, 1e-12);
  EXPECT_NEAR(fit.log_constant, std::log(3.0), 1e-11);
  EXPECT_NEAR(fit.order_standard_error, 0.0, 1e-10);
  EXPECT_EQ(fit.points, spacing.size());
}

TEST(ConvergenceFit, SignConventionWithCellCounts) {
  // Measure 1/N: error = 3 N^-2 gives order +2; passing N instead would give -2.
  std::vector<double> inverse_cells, cells, error;
  for (double n : {50.0, 100.0, 200.0}) {
    inverse_cells.push_back(1.0 / n);
    cells.push_back(n);
    error.push_back(3.0 / (n * n));
  }
  EXPECT_NEAR(fit_convergence_order(inverse_cells, error).order, 2.0, 1e-12);
  EXPECT_NEAR(fit_convergence_order(cells, error).order, -2.0, 1e-12);
}

TEST(ConvergenceFit, StandardErrorOfNoisyData) {
  // error = h^1 (1 + small alternating perturbation): order near 1 with a positive standard error.
  const std::vector<double> h{0.4, 0.2, 0.1, 0.05};
  const std::vector<double> e{0.4 * 1.05, 0.2 * 0.95, 0.1 * 1.05, 0.05 * 0.95};
  const auto fit = fit_convergence_order(h, e);
  EXPECT_NEAR(fit.order, 1.0, 0.1);
  EXPECT_GT(fit.order_standard_error, 0.0);
  // Two points: exact line, no standard error.
  EXPECT_TRUE(std::isnan(fit_convergence_order({0.2, 0.1}, {0.04, 0.01}).order_standard_error));
  EXPECT_THROW(fit_convergence_order({0.1}, {0.01}), std::invalid_argument);
  EXPECT_THROW(fit_convergence_order({0.1, 0.05}, {0.01, 0.0}), std::invalid_argument);
}

TEST(ConvergenceFit, RichardsonOrderOfQuadraticSamples) {
  // f(h) = 1 + h^2 at h = 0.1, 0.05, 0.025 (r = 2): (f1 - f2)/(f2 - f3) = 4, p = 2 exactly.
  auto f = [](double h) { return 1.0 + h * h; };
  EXPECT_NEAR(richardson_order(f(0.1), f(0.05), f(0.025), 2.0), 2.0, 1e-10);
  // r = 3: f = 1 + h^2 at 0.09, 0.03, 0.01 gives 9, p = 2.
  EXPECT_NEAR(richardson_order(f(0.09), f(0.03), f(0.01), 3.0), 2.0, 1e-10);
  // Oscillatory convergence has no order.
  EXPECT_TRUE(std::isnan(richardson_order(1.1, 0.95, 1.01, 2.0)));
  EXPECT_THROW(richardson_order(1.0, 0.5, 0.25, 1.0), std::invalid_argument);
}
