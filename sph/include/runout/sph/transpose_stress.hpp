#pragma once
// The rest of the deviatoric stress in the implicit viscous step.
//
// The Morris, Fox & Zhu 1997 operator of predictor.hpp discretises div(eta grad v), one velocity
// component at a time. The stress of a generalised Newtonian (granular) material is
// tau = 2 eta D' with D' the deviator of D = (grad v + grad v^T)/2. Where eta is uniform and the
// flow incompressible, div tau = div(eta grad v); where eta varies, the Morris form alone carries
// half the normal deviatoric stress: for v = (e x, -e y) its normal stress difference
// sigma_xx - sigma_yy is 2 eta e where 2 eta D' gives 4 eta e (tau_xx = eta e against 2 eta e), so a
// frictional material yields at half its strength in extension and compression
// (doc/decisions/0024-deviatoric-viscous-stress.md). This operator adds the rest,
//   div S_T,   S_T = eta (grad v)^T - q I,   (S_T)_ij = eta d_i v_j - q delta_ij,
// with the bulk part q = eta div v: planar, the in-plane deviator (traceless in the plane of a
// plane-strain flow); axisymmetric, q = eta (d_r v_r + v_r/r + d_z v_z), so that the bulk parts
// of both geometries are the same and T vanishes in the continuum for uniform eta (div S_T =
// eta grad(div v) - grad(q) = 0): the operator then changes nothing there, and it adds no bulk
// viscosity to resist the divergence that the pressure projection imposes to correct density
// errors. Discretised as Liang & He 2014 discretise the whole stress, eqs. (11) and (22):
//   (grad v)_c   = sum_d (mu_d / rho_c) (v_d - v_c) (x) grad_c W_cd,
//   (T v)_a      = sum_b mu_b (S_a / rho_a^2 + S_b / rho_b^2) . grad_a W_ab     [m/s^2],
// over fluid particles, ghosts (the parent's S, mirrored for axis ghosts) and wall dummies (v = 0
// in the gradient, S = 0 in the divergence), with mu_b the (planar) particle mass. The volume
// mu_d/rho_c of the gradient makes T the negative adjoint of the gradient in the mass inner
// product, so T is symmetric for equal masses; with the Morris part the step dissipates in the
// continuum, grad v : grad v + grad v : grad v^T - (div v)^2 = 2 D' : D' >= 0 (planar).
// Axisymmetric (r, z): in cylindrical coordinates eta (grad v)^T contributes, besides its planar
// divergence, eta (d_r v_r - v_r / r) / r to the r component and eta d_z v_r / r to the z
// component (with the Morris part's hoop term -eta v_r / r^2 the hoop stress is that of
// 2 eta D); q I has no extra term. Both extra terms are eta grad(phi) with phi = v_r / r
// (d_r phi = (d_r v_r - v_r/r)/r, d_z phi = d_z v_r / r), and they are computed so: the SPH
// difference gradient of phi (even across the axis: a ghost carries its parent's phi) is
// exactly zero for v_r proportional to r, where the difference of two gradients divided by r
// would leave the kernel's discretisation error amplified by 1/r next to the axis.
// Gradients are evaluated once per step (frozen positions, eta and rho: the same linearisation
// as the Morris part) and the operator is applied matrix-free inside the Krylov solve; its coarse
// image P2^T T P2 (coarse_image) enters the coupled preconditioner of aggregation_cg.hpp.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "runout/sph/aggregation_cg.hpp"
#include "runout/sph/double_pair.hpp"
#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"

namespace runout::sph {

struct GhostLayout;

class TransposeStress {
 public:
  // points/neighbours/planar_mass/density as ghosted_viscous_step takes them (predictor.hpp);
  // viscosity per fluid particle [Pa s].
  TransposeStress(const std::vector<Vec2>& points, const NeighbourList& neighbours,
                  const GhostLayout& layout, std::size_t real_count,
                  const std::vector<double>& planar_mass, const std::vector<double>& density,
                  const std::vector<double>& viscosity, const CubicSplineKernel& kernel);

  // acceleration (n x 2: the x or r and the y or z components) = T velocity (n x 2).
  void apply(const Eigen::MatrixXd& velocity, Eigen::MatrixXd& acceleration) const;

  // The coarse image P2^T T P2 (N x N) of the coupled preconditioner's coarse space
  // (aggregation_cg.hpp): the two passes of apply run on the basis functions of every aggregate
  // that reaches a particle, at the cost of about as many applications of T as basis functions
  // per aggregate, instead of the 2N applications of probing.
  // Adds scale P2^T T P2 to `blocks`.
  void coarse_image(const CoarseBasis& basis, double scale, CoarseBlocks& blocks) const;

 private:
  const NeighbourList& neighbours_;
  const std::vector<double>& viscosity_;
  std::size_t fluid_count_;
  std::size_t ghost_end_;
  const std::vector<std::size_t>* ghost_parent_;
  bool reflected_;
  // mu_b grad_a W_ab per neighbour-list entry: the divergence's weight, and over rho_a the
  // gradient's.
  std::vector<Vec2> pair_weight_;
  std::vector<double> inverse_density2_;  // 1/rho^2 of fluid and ghosts
  std::vector<double> inverse_density_;   // 1/rho of the fluid
  std::vector<double> radius_;            // r_a of the fluid particles (axisymmetric), else empty
  // Scratch of apply, over every point up to real_count (dummies: v = 0, S = 0).
  mutable std::vector<Vec2> point_velocity_;
  mutable std::vector<DoublePair> point_stress_;   // S_T / rho^2 by columns: (xx, yx), (xy, yy)
  mutable std::vector<Vec2> extra_;                // axisymmetric extra terms per fluid particle
  mutable std::vector<double> point_radial_rate_;  // phi = v_r / r per point (axisymmetric)

  // coarse_image: S_T / rho^2 and the axisymmetric extra term of the basis functions of one
  // aggregate at a particle.
  struct CoarseStress {
    int aggregate;
    std::array<Tensor2, 4> gradient;  // g_ij = d_j v_i, as in apply
    std::array<Tensor2, 4> stress;
    std::array<Vec2, 4> extra;
  };
  void coarse_stress(std::size_t c, const CoarseBasis& basis,
                     std::vector<CoarseStress>& stresses) const;
  void divergence_image(const CoarseBasis& basis,
                        const std::vector<std::vector<CoarseStress>>& stress, double scale,
                        CoarseBlocks& blocks) const;
  void adjoint_image(const CoarseBasis& basis, double scale, CoarseBlocks& blocks) const;
  // All fluid masses equal, no ghosts, planar: T = -G^* rho S G in the Euclidean inner product.
  bool adjoint_form_ = false;
};

}  // namespace runout::sph
