// Observed orders of convergence (convergence_fit.hpp).

#include "runout/common/convergence_fit.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace runout::common {

OrderFit fit_convergence_order(const std::vector<double>& resolution_measure,
                               const std::vector<double>& error) {
  if (resolution_measure.size() != error.size()) {
    throw std::invalid_argument("fit_convergence_order: measure and error differ in length");
  }
  if (error.size() < 2) {
    throw std::invalid_argument("fit_convergence_order: need at least two resolutions");
  }
  std::vector<double> log_measure, log_error;
  log_measure.reserve(error.size());
  log_error.reserve(error.size());
  for (std::size_t i = 0; i < error.size(); ++i) {
    if (!(resolution_measure[i] > 0.0) || !(error[i] > 0.0)) {
      throw std::invalid_argument(
          "fit_convergence_order: measures and errors must be > 0 (log-log fit)");
    }
    log_measure.push_back(std::log(resolution_measure[i]));
    log_error.push_back(std::log(error[i]));
  }
  double intercept = 0.0, slope = 0.0, cov00 = 0.0, cov01 = 0.0, cov11 = 0.0, sum_squares = 0.0;
  gsl_fit_linear(log_measure.data(), 1, log_error.data(), 1, log_error.size(), &intercept, &slope,
                 &cov00, &cov01, &cov11, &sum_squares);
  OrderFit fit;
  fit.order = slope;
  fit.log_constant = intercept;
  fit.points = error.size();
  // Two points determine the line exactly: no residual degrees of freedom, no standard error.
  fit.order_standard_error =
      error.size() > 2 ? std::sqrt(cov11) : std::numeric_limits<double>::quiet_NaN();
  return fit;
}

double richardson_order(double coarse, double medium, double fine, double refinement_ratio) {
  if (!(refinement_ratio > 1.0)) {
    throw std::invalid_argument("richardson_order: refinement ratio must be > 1");
  }
  const double quotient = (coarse - medium) / (medium - fine);
  if (!(quotient > 0.0) || !std::isfinite(quotient)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::log(quotient) / std::log(refinement_ratio);
}

}  // namespace runout::common
