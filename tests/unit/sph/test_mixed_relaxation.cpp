// The relaxation of the mixed PPE source (pressure_projection.hpp, mixed_relaxation_fraction):
// a rate per unit time, not a fraction per step.
//
// The source removes the fraction alpha of the accumulated density error rho_0 - rho^n in a step.
// With a fixed alpha the error relaxed at alpha / dt, ever faster as the step shrank: the kernel-
// sum deficit of a thin front, relaxed so, resisted its spreading, and halving the CFL number
// moved delta_d at a 2.5 mm front of Group A a = 0.6 by -5.2 % (mu(I)) and -3.7 % (Coulomb) at
// dx = 1 mm, at 2 mm quartering it by -24 % (Coulomb)
// (doc/decisions/0030-mixed-relaxation-per-unit-time.md).

#include <gtest/gtest.h>

#include <cmath>

#include "runout/sph/pressure_projection.hpp"

using namespace runout::sph;

namespace {

constexpr double kH = 1.3e-3;      // smoothing length [m] (dx = 1 mm)
constexpr double kSpeed = 0.7;     // U [m/s], sqrt(g H) of Group A a = 0.6
constexpr double kDuration = 0.1;  // [s], about the collapse

// What is left of a unit density error after kDuration in steps of cfl h / U, each removing the
// source's fraction of it.
double error_left(double cfl) {
  const double dt = cfl * kH / kSpeed;
  const long steps = std::lround(kDuration / dt);
  const double alpha = mixed_relaxation_fraction(1.0, kSpeed, dt, kH);
  return std::pow(1.0 - alpha, static_cast<double>(steps));
}

}  // namespace

// At the default CFL number 0.1 the fraction is the old default alpha = 0.1.
TEST(MixedRelaxation, IsTheStepsCourantNumberTimesTheRate) {
  EXPECT_DOUBLE_EQ(mixed_relaxation_fraction(1.0, kSpeed, 0.1 * kH / kSpeed, kH), 0.1);
  EXPECT_DOUBLE_EQ(mixed_relaxation_fraction(0.5, kSpeed, 0.1 * kH / kSpeed, kH), 0.05);
  EXPECT_DOUBLE_EQ(mixed_relaxation_fraction(1.0, 2.0 * kSpeed, 0.1 * kH / kSpeed, kH), 0.2);
}

// The error left after a fixed time converges as the step shrinks, to exp(-U t / h) (with a fixed
// fraction 0.1 per step, halving the CFL number would square what is left).
TEST(MixedRelaxation, RelaxesPerUnitTimeWhateverTheStep) {
  const double limit = std::exp(-kSpeed * kDuration / kH);
  const double coarse = error_left(0.1), fine = error_left(0.05), finer = error_left(0.025);
  EXPECT_LT(std::abs(std::log(fine / coarse)), 0.06 * kSpeed * kDuration / kH);
  EXPECT_LT(std::abs(std::log(finer / limit)), std::abs(std::log(fine / limit)));
  EXPECT_LT(std::abs(std::log(fine / limit)), std::abs(std::log(coarse / limit)));
}

// Never more than the whole error in one step.
TEST(MixedRelaxation, IsAtMostOne) {
  EXPECT_DOUBLE_EQ(mixed_relaxation_fraction(1.0, kSpeed, 10.0 * kH / kSpeed, kH), 1.0);
}
