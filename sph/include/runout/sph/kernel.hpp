#pragma once
// 2-D cubic spline kernel (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30; Liang & He 2014 §2):
//
//   q = r/h,  W = sigma_2 f(q),  sigma_2 = 10/(7 pi h^2),  support 2h,
//   f = 1 - 1.5 q^2 + 0.75 q^3      (0 <= q < 1)
//     = 0.25 (2 - q)^3              (1 <= q < 2)
//     = 0                           (q >= 2)
//   dW/dr = (sigma_2/h) (-3 q + 2.25 q^2)   (q < 1),   -(0.75 sigma_2/h) (2 - q)^2   (1 <= q < 2)
//
// grad_a W_ab = (x_ab / r_ab) dW/dr with x_ab = x_a - x_b; dW/dr < 0, so the gradient points from
// a towards b (doc/numerics.md §0). h = h_over_dx * dx with h_over_dx = 1.3 by default
// (the paper gives no value; 1.2–1.33 is usual for this kernel, pairing sets in beyond ~1.5,
// Dehnen & Aly 2012; doc/numerics.md §1.3).

#include <cmath>

#include "runout/sph/vec2.hpp"

namespace runout::sph {

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double smoothing_length)
      : h_(smoothing_length),
        sigma_(10.0 / (7.0 * M_PI * smoothing_length * smoothing_length)),
        inner_slope_(sigma_ / h_),
        outer_slope_(-0.75 * sigma_ / h_) {}

  double smoothing_length() const { return h_; }
  double support_radius() const { return 2.0 * h_; }

  // W(r, h) [1/m^2]
  double value(double r) const {
    const double q = r / h_;
    if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma_ * 0.25 * t * t * t;
    }
    return 0.0;
  }

  // dW/dr [1/m^3] (<= 0)
  double derivative(double r) const {
    const double q = r / h_;
    if (q < 1.0) return inner_slope_ * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return outer_slope_ * t * t;
    }
    return 0.0;
  }

  // W(r) and dW/dr(r) together, with one division and one branch: the same expressions as
  // value() and derivative(), so the same values to the bit (pair_kernel.hpp tabulates both).
  void value_and_derivative(double r, double& w, double& dw_dr) const {
    const double q = r / h_;
    if (q < 1.0) {
      w = sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      dw_dr = inner_slope_ * (-3.0 * q + 2.25 * q * q);
    } else if (q < 2.0) {
      const double t = 2.0 - q;
      w = sigma_ * 0.25 * t * t * t;
      dw_dr = outer_slope_ * t * t;
    } else {
      w = 0.0;
      dw_dr = 0.0;
    }
  }

  // grad_a W_ab for x_ab = x_a - x_b [1/m^3]; zero at r = 0.
  Vec2 gradient(Vec2 x_ab) const {
    const double r = norm(x_ab);
    if (r <= 0.0) return {};
    return (derivative(r) / r) * x_ab;
  }

 private:
  double h_;
  double sigma_;
  // sigma_2 / h and -0.75 sigma_2 / h, divided once: the members are doubles, so a loop that
  // stores doubles could not keep them in registers and divided again for every pair. The same
  // quotients as the formula's left-to-right evaluation, so the same values to the bit.
  double inner_slope_;
  double outer_slope_;
};

}  // namespace runout::sph
