#pragma once
// Shear rate and stress of the ISPH model; stress.cpp is the rheology adapter of the ISPH model,
// the only place computing the inputs of the shared rheology module (doc/numerics.md §5).
//
//   gamma_dot'_a = sum_b V_b [(v_b - v_a) (x) grad_a W_ab + grad_a W_ab (x) (v_b - v_a)]   eq. (22)
//   D_a = gamma_dot'_a / 2,   |gamma_dot| = sqrt(2 D:D)   (simple shear u = G y gives |gamma_dot| = G;
//                                                          doc/numerics.md §3.1)
//   tau_a = 2 eta_eff D_a,    eta_eff = mu(I) P_+ / |gamma_dot|  (eqs. 2, 5: tau = mu P gamma_dot'/|gamma_dot'|)
//
// Wall dummies carry v = 0 (no slip), so they enter eq. (22) as neighbours with v_b = 0.
// Optional Khayyer correction: grad_a W_ab -> L_a grad_a W_ab, L_a = [sum_b V_b (x_b - x_a) (x)
// grad_a W_ab]^-1 (Khayyer, Gotoh & Shao 2008, Coastal Eng. 55; Bonet & Lok 1999, CMAME 180).
// eta_eff comes from common::rheology::effective_viscosity with Material::parameters_for(kind) and
// Material::regularisation; RheologyKind::newtonian uses the constant Material::newtonian_viscosity.
// eta_eff is capped at `viscosity_cap` [Pa s] (SphOptions::viscous.viscosity_ratio_cap).

#include <cstddef>
#include <vector>

#include "runout/common/rheology/material.hpp"
#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"

namespace runout::sph {

class RheologyAdapter {
 public:
  RheologyAdapter(const common::rheology::Material& material, common::rheology::RheologyKind kind,
                  double viscosity_cap);
  // eta_eff [Pa s] for |gamma_dot| [1/s] and the particle pressure p [Pa] (clipped at 0 here).
  double viscosity(double shear_rate, double pressure) const;
  // True when mu depends on I: then every viscosity() call evaluates one inertial number.
  bool rate_dependent() const { return rate_dependent_; }
  // False for the Newtonian law, whose viscosity does not depend on the strain rate.
  bool uses_shear_rate() const { return kind_ != common::rheology::RheologyKind::newtonian; }
  double viscosity_cap() const { return viscosity_cap_; }

 private:
  common::rheology::RheologyKind kind_;
  common::rheology::MuIParameters parameters_;
  common::rheology::Regularisation regularisation_;
  double newtonian_viscosity_;
  double viscosity_cap_;
  bool rate_dependent_;
};

// Which neighbours b enter L_a = [sum_b V_b (x_b - x_a) (x) grad_a W_ab]^-1 (Bonet & Lok 1999):
// the real particles (fluid and wall dummies), or the fluid and the PPE mirrors (points past
// real_count) with the dummies left out.
enum class CorrectionNeighbours { real_particles, fluid_and_mirrors };

// L_a for the fluid targets; identity where |det| of the moment matrix is below
// minimum_determinant (a one-sided or line-like neighbourhood, det -> 0 against 1 inside).
std::vector<Tensor2> bonet_lok_correction(const std::vector<Vec2>& points,
                                          const NeighbourList& neighbours, std::size_t fluid_count,
                                          std::size_t real_count, const std::vector<double>& volume,
                                          const CubicSplineKernel& kernel,
                                          CorrectionNeighbours selection,
                                          double minimum_determinant);

// L_a over the real particles for the stress term (identity where |det| < 1e-3).
std::vector<Tensor2> kernel_correction(const std::vector<Vec2>& points,
                                       const NeighbourList& neighbours, std::size_t fluid_count,
                                       std::size_t real_count, const std::vector<double>& volume,
                                       const CubicSplineKernel& kernel);

// D_a from eq. (22) for fluid targets. velocity has one entry per real point (walls: 0).
// `correction` empty: uncorrected gradients.
std::vector<Tensor2> strain_rate(const std::vector<Vec2>& points, const std::vector<Vec2>& velocity,
                                 const NeighbourList& neighbours, std::size_t fluid_count,
                                 std::size_t real_count, const std::vector<double>& volume,
                                 const CubicSplineKernel& kernel,
                                 const std::vector<Tensor2>& correction);

// |gamma_dot| = sqrt(2 D:D) [1/s].
double shear_rate_norm(const Tensor2& strain_rate_tensor);
// Axisymmetric: with the hoop rate D_theta_theta = v_r/r [1/s] in D:D (axisymmetric.hpp).
double shear_rate_norm(const Tensor2& strain_rate_tensor, double hoop_rate);

// eta_a for every fluid particle; adds the number of inertial-number evaluations to *evaluations.
// hoop_rate: D_theta_theta per fluid particle of an axisymmetric run, nullptr when planar.
std::vector<double> effective_viscosities(const std::vector<Tensor2>& strain_rate_tensor,
                                          const std::vector<double>& pressure,
                                          const RheologyAdapter& adapter, long* evaluations,
                                          const std::vector<double>* hoop_rate = nullptr);

}  // namespace runout::sph
