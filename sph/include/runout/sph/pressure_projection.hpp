#pragma once
// Pressure projection of the ISPH model (Liang & He 2014 eqs. 15–20; Cummins & Rudman 1999,
// JCP 152; Shao & Lo 2003, Adv. Water Resour. 26).
//
// PPE, eq. (18), density-invariant source:
//   sum_b c_ab (p_a - p_b) = (rho_0 - rho_a*)/(rho_0 dt^2),
//   c_ab = 8 m_b F_ab / ((rho_a* + rho_b*)^2 (r_ab^2 + eps^2)) < 0,   F_ab = x_ab . grad_a W*_ab,
// eps^2 = 0.01 h^2 (the paper's eta, "a small value"). Rows of free-surface particles (p = 0)
// are eliminated (doc/numerics.md §1.4), and the Neumann condition on the walls comes from
// virtual particles mirroring the fluid across each wall plane and across the corners (double
// mirror) which carry the parent's pressure and density; their coupling is written into the
// parent's column, so the matrix is exactly symmetric for equal masses and -A is SPD: it is
// solved by CG on -A with the two-level aggregation preconditioner (aggregation_cg.hpp) and an
// explicit tolerance, warm-started from the previous pressure; success is checked by the caller
// every step.
//
// Corrector, eq. (15): dv_a,2 = -dt sum_b m_b (p_b/rho_b^2 + p_a/rho_a^2) grad_a W*_ab over
// fluid and wall dummies. The paper does not say which pressure dummies carry; here it is
// extrapolated from the fluid with the hydrostatic term (Adami, Hu & Adams 2012, JCP 231, fixed
// walls): p_w = max(0, [sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf),
// rho_w = rho_0 (clipped at 0: dummies above the fluid level must not attract surface particles).

#include <cstddef>
#include <vector>

#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/options.hpp"
#include "runout/sph/point_cloud.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/sparse_rows.hpp"

namespace runout::sph {

struct MirrorSet {
  std::vector<Vec2> position;
  std::vector<std::size_t> parent;  // fluid index
  // Periodic images (add_periodic_mirrors): the translation x_image - x_parent along x [m] per
  // mirror, taken out of the hydrostatic offset (a periodic pressure); empty: none.
  std::vector<double> shift;
  Vec2 shift_of(std::size_t k) const { return {shift.empty() ? 0.0 : shift[k], 0.0}; }
};

// Mirror images of the fluid particles within `radius` of a wall plane (and double mirrors at
// corners where the particle is within `radius` of both planes).
MirrorSet make_mirrors(const std::vector<Vec2>& fluid, const WallPlanes& planes, double radius);

// Appends the periodic images of the fluid within `radius` of x = 0 or x = length (and their
// mirrors across the bed) as PPE mirrors carrying the parent's pressure (ghost_particles.hpp).
void add_periodic_mirrors(MirrorSet& mirrors, const std::vector<Vec2>& fluid,
                          const WallPlanes& planes, double length, double radius);

struct PpeReport {
  long iterations = 0;
  double error = 0.0;  // relative residual reached
  bool success = true;
  std::size_t unknowns = 0;
  std::size_t floating = 0;  // unknowns of clusters without a p = 0 neighbour, set to p = 0
  long non_finite_row = -1;  // an unknown whose right-hand side or warm start is not finite
  double assembly_seconds = 0.0;
  double solve_seconds = 0.0;
};

// The per-particle fields of eq. (18) (each indexed by particle; those the source does not use
// may be empty).
struct PpeFields {
  const std::vector<double>& density;  // rho* per particle, the weights c_ab
  // rho* of the source term [kg/m^3]: `density`, or with the own-mirror offset rho* less
  // wall_gravity_compression() (see PpeParameters::own_mirror_offset).
  const std::vector<double>& source_density;
  // rho^n of the mixed source (Asai et al. 2012 form, doc/numerics.md §1.6): the target density
  // is rho^n + relaxation (rho_0 - rho^n), the compression of this step plus a fraction of the
  // accumulated error.
  const std::vector<double>& previous_density;
  // div(v*)_a [1/s] of the divergence-free source (Cummins & Rudman 1999; Lind et al. 2012,
  // JCP 231): the right-hand side is div(v*)_a / dt instead of the density error.
  const std::vector<double>& divergence;
  const std::vector<char>& free_surface;
};

struct PpeParameters {
  // One of density_invariant (target rho_0, the paper), mixed (target above), compression_only
  // (min(0, rho_0 - rho*): only compression drives the pressure), divergence_free (above); never
  // automatic (resolved_source(), isph_solver.hpp).
  PpeSourceKind source = PpeSourceKind::density_invariant;
  double relaxation = 1.0;         // alpha of the mixed source (mixed_relaxation_fraction())
  double reference_density = 0.0;  // rho_0
  Vec2 gravity{};
  // Mirrors carry p_b + rho_0 g.(x_mirror - x_b) (hydrostatic extension, dp/dn = rho_0 g.n) instead
  // of p_b (dp/dn = 0).
  bool hydrostatic_mirrors = false;
  // The hydrostatic offset of a particle's OWN mirror (across the bed, at distance 2y < 2h) enters
  // the right-hand side. This is what the hydrostatic Neumann condition requires, and the PPE then
  // converges at second order with hydrostatic mirrors (tests/unit/sph/
  // test_axisymmetric_operators.cpp); false drops that term, an O(1) error in the bed flux of
  // about 0.4 rho_0 |g| at h = 1.3 dx. With the term the Neumann condition carries the whole
  // gravity flux through the bed, so the solver takes the compression the gravity predictor
  // causes against the wall dummies out of the kernel-sum source (PpeFields::source_density,
  // wall_gravity_compression()); kept, it counts that flux twice. Default false because of the
  // collapse: with the consistent condition the PPE holds the weight at any rho* <= rho_0 and a
  // flowing layer dilates (doc/decisions/0004-ppe-own-mirror-offset-off.md has the measurements).
  bool own_mirror_offset = false;
  double epsilon2 = 0.0;  // eps^2 [m^2]
  double dt = 0.0;
  double rtol = 1e-8;
  long max_iterations = 10000;
};

// Compression of rho* against the wall dummies of `cloud` caused by the gravity part
// displacement = dt^2 g / 2 of the predictor's x* = x^n + dt (v^n + v*)/2, to first order:
// sum_w m_w grad_a W(x*_a - x_w) . displacement per particle [kg/m^3] (planar: the lattice mass
// of `metric`); axisymmetric: the ring masses, divided by r_a, as in ring_density(). The
// hydrostatic Neumann condition with the own-mirror offset carries this flux.
void wall_gravity_compression(const PointCloud& cloud, const Metric& metric, Vec2 displacement,
                              const CubicSplineKernel& kernel, std::vector<double>& compression);

// The fraction alpha of the accumulated density error that the mixed source removes in a step of
// dt [s]: min(1, rate U dt / h), the step's Courant number times `rate`, with U [m/s] the speed of
// the time-step rule and h [m] the smoothing length. The error then relaxes at rate U / h per
// unit time, over the time the fastest material crosses a smoothing length, whatever the step;
// a fixed fraction per step relaxed it at alpha / dt, ever faster as the step shrinks, and the
// kernel-sum deficit of a thin front, so relaxed, resisted its spreading
// (doc/decisions/0030-mixed-relaxation-per-unit-time.md).
double mixed_relaxation_fraction(double rate, double speed, double dt, double smoothing_length);

// Solves eq. (18) on `cloud` (particles, ghosts, dummies, mirrors; the particles' neighbours):
// the mirrors couple into their parent's column, the dummies are not in the PPE. Planar: the
// lattice mass of `metric`; axisymmetric (doc/numerics.md §2.2): the planar mass mu_b = m_b / r_b
// of the cloud (a mirror takes its parent's) replaces it, each pair is weighted by
// w_ab = (r_a + r_b)/(2 r_a) with the signed radius r = x of the points (the axis mirrors at
// -r), and the matrix, no longer symmetric, is solved by two-level BiCGSTAB. `pressure` (per
// particle) is the warm start on entry and p^{t+1} on exit (exactly 0 on the free surface).
PpeReport solve_pressure_poisson(const PointCloud& cloud, const Metric& metric,
                                 const CubicSplineKernel& kernel, const PpeFields& fields,
                                 const PpeParameters& parameters, std::vector<double>& pressure);

// The assembly's buffers, kept from one solve to the next (the step's ProjectionPhase owns one).
struct PpeWorkspace {
  std::vector<long> unknown;  // per particle: its row, -1 on the free surface
  long unknowns = 0;
  std::vector<std::size_t> capacity;
  SparseRows rows;
  std::vector<char> anchored;      // per particle: coupled to a p = 0 particle
  std::vector<char> anchored_row;  // the same per unknown
  Eigen::VectorXd rhs, guess;
};
PpeReport solve_pressure_poisson(const PointCloud& cloud, const Metric& metric,
                                 const CubicSplineKernel& kernel, const PpeFields& fields,
                                 const PpeParameters& parameters, std::vector<double>& pressure,
                                 PpeWorkspace& workspace);

// Adami et al. 2012 pressure of the wall dummies [wall_begin, wall_begin + wall_count) of `points`
// from their fluid neighbours (`wall_neighbours` has the walls as targets).
std::vector<double> wall_pressure(const std::vector<Vec2>& points,
                                  const NeighbourList& wall_neighbours, std::size_t fluid_count,
                                  std::size_t wall_count, const std::vector<double>& pressure,
                                  const std::vector<double>& density, Vec2 gravity,
                                  const CubicSplineKernel& kernel);

// -(grad p / rho)_a of eq. (15) for the particles of `cloud`, over its summed points;
// `pressure`, `density` and `planar_mass` per summed point. Planar: the lattice mass of `metric`;
// axisymmetric: planar_mass (mu_b = m_b / r_b, the ghosts their parent's, axisymmetric.hpp; the
// operator is then the planar gradient of p on the (r, z) half-plane, which needs no hoop term).
void pressure_acceleration(const PointCloud& cloud, const Metric& metric,
                           const std::vector<double>& planar_mass,
                           const std::vector<double>& density, const std::vector<double>& pressure,
                           const CubicSplineKernel& kernel, std::vector<Vec2>& acceleration);

// Variant "mirrored_difference" of eq. (15) (SphOptions::ppe.pressure_gradient): the difference form
//   (grad p)_a = L_a sum_b V_b (p_b - p_a) grad_a W_ab
// (Lind et al. 2012, JCP 231, who use it with a kernel-gradient correction; L_a of Bonet & Lok 1999
// over the same neighbours), summed over fluid particles and the PPE mirrors (pressure
// p_parent [+ rho_0 g.(x_mirror - x_parent)], the values the PPE's Neumann condition assumed),
// the wall dummies left out. It vanishes for uniform p, unlike the symmetric form, whose
// p_a sum_b grad W term pushes particles next to a p = 0 surface twice as hard as the PPE
// Laplacian predicts (a projection then over-corrects; measured: a water column blows up within
// 6 steps at the back-wall corner with the symmetric form and Adami walls).
// `pressure`, `density`, `volume` (planar: m/rho; axisymmetric: the area A_b): per point, mirrors
// included.
std::vector<Tensor2> mirrored_gradient_correction(const std::vector<Vec2>& points,
                                                  const NeighbourList& neighbours,
                                                  std::size_t fluid_count, std::size_t real_count,
                                                  const std::vector<double>& volume,
                                                  const CubicSplineKernel& kernel);

std::vector<Vec2> mirrored_pressure_acceleration(
    const std::vector<Vec2>& points, const NeighbourList& neighbours, std::size_t fluid_count,
    std::size_t real_count, const std::vector<double>& volume, const std::vector<double>& density,
    const std::vector<double>& pressure, const std::vector<Tensor2>& correction,
    const CubicSplineKernel& kernel);

}  // namespace runout::sph
