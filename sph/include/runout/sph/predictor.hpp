#pragma once
// The shear-stress part of the momentum equation, two treatments (doc/numerics.md §1.11).
//
// Explicit, Liang & He 2014 eqs. (8)–(11) (symmetric form of Monaghan 1992):
//   dv_a/dt|_tau = sum_b m_b (tau_b/rho_b^2 + tau_a/rho_a^2) . grad_a W_ab,    tau = 2 eta D,
// wall dummies carry tau = 0 (doc/numerics.md §1.7 option a; the paper does not say); with the
// Khayyer option grad_a W_ab -> (L_a + L_b)/2 grad_a W_ab, antisymmetric in (a, b) so that
// linear momentum stays conserved (walls: L_b = L_a).
//
// Semi-implicit (option c of doc/numerics.md §1.11), frozen eta from the start of the step, Morris,
// Fox & Zhu 1997 (JCP 136) operator:
//   (L_eta v)_a = sum_b m_b (eta_a + eta_b)/(rho_a rho_b) F_ab/(r_ab^2 + eps^2) (v_a - v_b),
//   F_ab = x_ab . grad_a W_ab,   solve (I - dt L_eta) v^{n+1} = v^dagger for both components in
// one two-level aggregation CG (aggregation_cg.hpp; the matrix is symmetric for equal masses and
// SPD); wall dummies have v = 0 and eta_b = eta_a. Initial guess: the solver passes
// v^n + (dt/dt_prev)(v^n - v^{n-1}), extrapolated from the previous steps' solutions, shaped by
// the viscous operator (near-rigid where eta is capped). Not v^dagger, whose residual
// -dt L_eta v^dagger is large in those stiff regions, and which needed more iterations than a zero
// guess (doc/numerics.md §1.5). Measured, Group A a = 0.6, dx = 1 mm, first 0.06 s (324 steps):
// 26551 iterations from zero, 20840 from v^n, 16858 from 2 v^n - v^{n-1} (all with
// free_surface_max_compression = 0); 16758 from the dt-scaled form with the default 0.03.
// The Morris form drops div(eta grad v^T), non-zero where eta varies (documented limitation).

#include <cstddef>
#include <memory>
#include <vector>

#include "runout/sph/coarse_correction.hpp"
#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"

namespace runout::sph {

class CoupledCoarseLevel;  // aggregation_cg.hpp

// Acceleration of eq. (11) without gravity, for fluid targets. `density` has one entry per real
// point (walls: rho_0); `stress` one per fluid particle (walls: 0). `correction` empty: symmetric.
std::vector<Vec2> stress_acceleration(const std::vector<Vec2>& points,
                                      const NeighbourList& neighbours, std::size_t fluid_count,
                                      std::size_t real_count, double mass,
                                      const std::vector<double>& density,
                                      const std::vector<Tensor2>& stress,
                                      const CubicSplineKernel& kernel,
                                      const std::vector<Tensor2>& correction);

// Which stress the implicit step discretises: `laplacian`, div(eta grad v) by the Morris operator
// alone; `deviatoric`, div(2 eta D) = div(eta grad v) + div(eta grad v^T), the second term by
// transpose_stress.hpp, both solved together.
enum class ViscousStressForm { laplacian, deviatoric };

struct LinearSolveReport {
  long iterations = 0;
  double error = 0.0;  // relative residual reached
  bool success = true;
  bool coarse_built = false;  // deviatoric form: a coupled coarse level built, not reused
};

// The points of a step: [fluid | ghosts | wall dummies], as the operators index them.
struct GhostLayout {
  std::size_t fluid_count = 0;
  std::size_t ghost_count = 0;
  const std::vector<std::size_t>* ghost_parent = nullptr;  // fluid index of ghost fluid_count + k
  bool reflected = false;                                  // ghosts mirror v_x
  bool axisymmetric = false;                               // r-weighted operator and hoop term
};

// The semi-implicit viscous step with ghosts (ghost_particles.hpp), per component
//   (L_eta v)_a = sum_b mu_b w_ab (eta_a + eta_b)/(rho_a rho_b) F_ab/(r_ab^2 + eps^2) (v_a - v_b),
// with w_ab = 1 and mu_b = m planar; axisymmetric: w_ab = (r_a + r_b)/(2 r_a), mu_b = m_b / r_b
// and the hoop term -eta v_r/(rho r^2) of the r component (axisymmetric.hpp). A ghost b couples
// into the column of its parent with the sign of the copy (-1 for v_r of an axis ghost).
// In place on velocity[0, fluid_count):
// (I - dt L_eta [+ dt H]) v = v^dagger. planar_mass and density per real point (ghosts: the
// parent's; dummies: rho_0 dx^2 and rho_0), viscosity per fluid particle; `initial_guess` (per
// fluid particle [m/s]) starts the Krylov solve, nullptr: 0. The deviatoric form is one block
// solve of both components; the Laplacian form shares one SPD matrix between the components
// (one two-level CG with two right-hand sides) unless axis ghosts or the hoop term make the r
// component's own, non-symmetric one (two-level BiCGSTAB per component, aggregation_cg.hpp;
// the iterations of both are summed). The ISPH step calls it for every cloud, with or without
// ghosts (point_cloud.hpp). `kept_coarse` (deviatoric form): the coupled preconditioner's coarse
// level to use, or to build and store (CoupledCoarseSpace::kept, aggregation_cg.hpp), and
// `coarse_correction` how it enters the preconditioner (coarse_correction.hpp).
LinearSolveReport ghosted_viscous_step(
    const std::vector<Vec2>& points, const NeighbourList& neighbours, const GhostLayout& layout,
    std::size_t real_count, const std::vector<double>& planar_mass,
    const std::vector<double>& density, const std::vector<double>& viscosity,
    const CubicSplineKernel& kernel, double epsilon2, double dt, double rtol, long max_iterations,
    std::vector<Vec2>& velocity, const std::vector<Vec2>* initial_guess = nullptr,
    ViscousStressForm form = ViscousStressForm::laplacian,
    std::shared_ptr<const CoupledCoarseLevel>* kept_coarse = nullptr,
    CoarseCorrection coarse_correction = CoarseCorrection::multiplicative);

}  // namespace runout::sph
