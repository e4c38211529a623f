#pragma once
// Observed orders of convergence.
//
// Least-squares fit of  error = C * measure^order  on logarithms (GSL gsl_fit_linear):
//   ln(error) = log_constant + order * ln(measure).
// Sign convention: `measure` is a resolution measure that DEcreases under refinement (dx, dt, or
// 1/N). order > 0 means the error decreases as the measure decreases; order = 2 is second-order
// convergence. (Pass 1/N, not N, as the measure.)
//
// Richardson's observed order from three solutions f1 (coarse), f2, f3 (fine) on grids refined
// by the same ratio r > 1 (Roache 1998; Liang & He 2014 §3 after Shao & Lo 2003):
//   p = ln((f1 - f2)/(f2 - f3)) / ln r.

#include <cstddef>
#include <vector>

namespace runout::common {

struct OrderFit {
  double order = 0.0;                 // slope of ln(error) against ln(measure) [-]
  double log_constant = 0.0;          // ln C, intercept [ln of the error's unit]
  double order_standard_error = 0.0;  // standard error of the slope; NaN with only 2 points
  std::size_t points = 0;             // number of (measure, error) pairs used
};

// Requires at least two pairs, equal lengths, all measures and errors > 0 (throws
// std::invalid_argument otherwise).
OrderFit fit_convergence_order(const std::vector<double>& resolution_measure,
                               const std::vector<double>& error);

// p of three successive solutions; NaN when (f1 - f2)/(f2 - f3) <= 0 (oscillatory or stalled
// convergence, no order defined). Requires refinement_ratio > 1 (throws std::invalid_argument).
double richardson_order(double coarse, double medium, double fine, double refinement_ratio);

}  // namespace runout::common
