#pragma once
// Numerics of the ISPH model: the [sph] table of a case file and its sub-tables. Every key
// except spacing_m is defaulted; the defaults and ranges are those of read_options (options.cpp)
// and are printed with the effective case. Design notes: doc/numerics.md §1.
//
// Where the defaults depart from Liang & He 2014, and why (against the mu(I) Navier-Stokes
// solution of Group A a = 0.6, cases/column_collapse/reference/continuum/, at dx = 1 mm: deposit
// L1 difference over the column area, E_k peak 0.0653 J/m, delta_d/d_i 0.595 at 2.5 mm):
//  * the viscous stress is implicit, after the projection (the paper: explicit, in the
//    predictor, whose step ~ rho h^2 / eta_max is unusable at the viscosities of a column at
//    rest; doc/decisions/0007-semi-implicit-viscous-step.md), and it is the full deviator 2 eta D'
//    (Morris operator plus transpose_stress.hpp): with the Morris operator alone the column
//    collapsed too fast, E_k peak 0.0712 J/m at 0.074 s and delta_d/d_i 0.668, against 0.0667 J/m
//    at 0.080 s and 0.611 with it (doc/decisions/0024-deviatoric-viscous-stress.md);
//  * the PPE source is the mixed one, not the density-invariant eq. (18), and particles are
//    shifted (the paper does not shift): the paper's source jams a granular flow with spurious
//    pressure, a compression-only one lets it open voids (deposit L1 16.6 %, area 1.13); mixed
//    with shifting gives L1 1.6 %, area 0.994
//    (doc/decisions/0025-mixed-source-and-shifting-for-granular-flow.md);
//  * free-surface particles pass half a layer of overburden to the rheology (the paper: p = 0;
//    with 0 no run stops, doc/decisions/0006-surface-pressure-half-layer.md), and a compressed
//    particle is never free surface (doc/decisions/0005-free-surface-max-compression.md);
//  * the viscosity is capped at 1e6 times the grid viscosity (doc/decisions/0008-viscosity-ratio-cap.md).

#include <string>

#include "runout/common/case_document.hpp"
#include "runout/sph/predictor.hpp"

namespace runout::sph {

enum class PredictorKind {
  semi_implicit,  // gravity predictor, projection, then implicit frozen-eta Morris viscous step (default)
  explicit_stress  // Liang & He 2014 eqs. (8)–(11): explicit stress divergence in the predictor
};
enum class StressGradientKind {
  symmetric,  // Liang & He 2014 eq. (11), Monaghan's symmetric form, no correction (default)
  khayyer     // kernel-gradient correction L_a (Khayyer, Gotoh & Shao 2008; Bonet & Lok 1999)
};

enum class PpeSourceKind {
  automatic,          // mixed for the granular laws, density_invariant for newtonian (default)
  density_invariant,  // (rho_0 - rho*)/(rho_0 dt^2), Liang & He 2014 eq. (18), Shao & Lo 2003 (default)
  mixed,  // (rho^n - rho*)/(rho_0 dt^2) + alpha (rho_0 - rho^n)/(rho_0 dt^2), after Asai et al. 2012
  compression_only,  // min(0, rho_0 - rho*)/(rho_0 dt^2): no suction from kernel-sum deficits
  divergence_free    // div(v*)/dt, Cummins & Rudman 1999, Lind et al. 2012 (use with shifting)
};
enum class WallNeumannKind {
  hydrostatic,  // mirrors carry p_b + rho_0 g.(x_mirror - x_b): dp/dn = rho_0 g.n, consistent with the
                // gravity predictor (doc/numerics.md §1.8 consistency caveat) (default)
  zero          // mirrors carry p_b: dp/dn = 0 (Cummins & Rudman 1999, the paper)
};

enum class PressureGradientKind {
  symmetric,           // eq. (15), symmetric form, wall dummies with the Adami pressure (default)
  mirrored_difference  // corrected difference form over fluid and PPE mirrors (pressure_projection.hpp)
};

enum class ShiftingSurfaceKind {
  tangential,  // free-surface particles shift along the surface only (Lind et al. 2012) (default)
  fixed        // free-surface particles are not shifted
};

std::string to_string(PredictorKind kind);         // "semi_implicit" | "explicit"
std::string to_string(StressGradientKind kind);    // "symmetric" | "khayyer"
std::string to_string(PpeSourceKind kind);         // "density_invariant" | "mixed"
std::string to_string(WallNeumannKind kind);       // "hydrostatic" | "zero"
std::string to_string(PressureGradientKind kind);  // "symmetric" | "mirrored_difference"
std::string to_string(ShiftingSurfaceKind kind);   // "tangential" | "fixed"
std::string to_string(ViscousStressForm form);     // "deviatoric" | "laplacian"

// The [sph] table and its sub-tables, one per concern (cases/README.md, "[sph]"). Keys are
// given as table.key, e.g. [sph.ppe] source (--set sph.ppe.source=mixed).
struct SphOptions {
  double spacing = 1e-3;   // dx [m], initial lattice spacing ([sph] spacing_m, required)
  double h_over_dx = 1.3;  // smoothing length over spacing ([sph] h_over_dx, [1.0, 2.0])

  // [sph.ppe]: the pressure Poisson equation, eq. (18), and the pressure gradient, eq. (15).
  struct Ppe {
    double rtol = 1e-8;  // relative residual of the PPE CG solve (rtol)
    long max_iterations =
        20000;  // Krylov iteration cap of the PPE and the viscous step (max_iterations)
    PpeSourceKind source = PpeSourceKind::automatic;  // (source)
    // The mixed source relaxes the density error at the rate mixed_relaxation_rate U / h [1/s]
    // (U: the speed of the time-step rule; mixed_relaxation_fraction(), pressure_projection.hpp;
    // doc/decisions/0030-mixed-relaxation-per-unit-time.md) (mixed_relaxation_rate)
    double mixed_relaxation_rate = 1.0;
    WallNeumannKind wall_neumann = WallNeumannKind::hydrostatic;  // (wall_neumann)
    PressureGradientKind pressure_gradient =
        PressureGradientKind::symmetric;  // (pressure_gradient)
    // Keep the hydrostatic offset of a particle's own bed mirror in the PPE and take the gravity
    // predictor's compression against the wall dummies out of the source (PpeParameters::
    // own_mirror_offset, wall_gravity_compression: the consistent Neumann term; with
    // wall_neumann = "hydrostatic"; the divergence-free source keeps its wall flux); default false
    // (doc/decisions/0004-ppe-own-mirror-offset-off.md) (own_mirror_offset).
    bool own_mirror_offset = false;
    double epsilon2_over_h2 = 0.01;  // eta^2 / h^2 of eq. (18) (epsilon^2 here) (epsilon2_over_h2)
  } ppe;

  // [sph.predictor]: the predictor, eqs. (8)–(11).
  struct Predictor {
    PredictorKind scheme = PredictorKind::semi_implicit;                 // (scheme)
    StressGradientKind stress_gradient = StressGradientKind::symmetric;  // (stress_gradient)
  } predictor;

  // [sph.viscous]: the implicit viscous step of the semi-implicit predictor.
  struct Viscous {
    // The stress of the implicit viscous step (predictor.hpp, transpose_stress.hpp): deviatoric,
    // div(2 eta D); laplacian, div(eta grad v) alone (stress).
    ViscousStressForm stress = ViscousStressForm::deviatoric;
    double rtol = 1e-8;  // relative residual of the viscous solve (rtol)
    // The coupled preconditioner's coarse level (aggregation_cg.hpp) is built every this many
    // steps (1 to 16) and kept in between; 1 builds it every step. A checkpoint waits for the end
    // of a cycle, at most coarse_reuse_steps - 1 steps (coarse_reuse_steps,
    // doc/decisions/0036-viscous-coarse-level-kept-over-steps.md).
    long coarse_reuse_steps = 4;
    // How that level enters the preconditioner: multiplicative, between two Jacobi sweeps on the
    // Morris blocks, or additive (coarse_correction.hpp; coarse_correction,
    // doc/decisions/0037-viscous-multiplicative-coarse-correction.md).
    CoarseCorrection coarse_correction = CoarseCorrection::multiplicative;
    // eta_eff is capped at this ratio times the grid viscosity rho_0 h sqrt(g h), so that the
    // conditioning of the implicit viscous solve stays bounded (viscosity_ratio_cap).
    double viscosity_ratio_cap = 1e6;
  } viscous;

  // [sph.time_step]: the step-size rules of isph_solver.hpp.
  struct TimeStep {
    double cfl = 0.1;            // C_u of dt = C_u h / U_max (cfl, (0, 0.5])
    double force_factor = 0.25;  // C_f of dt = C_f sqrt(h/|a|_max) (force_factor)
    double viscous_factor =
        0.125;                 // C_nu of dt = C_nu rho h^2/eta_max, explicit only (viscous_factor)
    double max = 0.0;          // [s], 0: no cap beyond the limits above (max_s)
    long max_steps = 5000000;  // guard against a collapsing time step (max_steps)
  } time_step;

  // [sph.free_surface]: the free-surface classification, eqs. (23)–(27), and the surface
  // pressure the rheology sees.
  struct FreeSurface {
    double threshold = 0.3;  // c_1 of h |sum V grad W| > c_1 (threshold)
    // If > 0: a particle with rho* > (1 + this) rho_0 is never free surface; 0: off
    // (max_compression; doc/decisions/0005-free-surface-max-compression.md).
    double max_compression = 0.03;
    // If > 0: a fluid particle with rho* < this x rho_0 is free surface as well (the number-density
    // criterion of MPS, Koshizuka & Oka 1996, Nucl. Sci. Eng. 123, beta = 0.97 there): fragments,
    // splashes and the roof of an entrained air cavity, which the geometric test sees as interior,
    // then get p = 0 instead of the suction a density source asks for; 0: off (default)
    // (min_density_ratio, [0, 1)).
    double min_density_ratio = 0.0;
    double cone_deg = 45.0;  // half-angle of the cone test, eq. (27) (cone_deg)
    // Confining pressure of free-surface particles in the rheology, in layers of rho_0 |g| dx
    // (0.5: the overburden at the centre of the top layer; 0: the paper's p = 0)
    // (rheology_pressure_layers; doc/decisions/0006-surface-pressure-half-layer.md).
    double rheology_pressure_layers = 0.5;
  } free_surface;

  // [sph.shifting]: Lind et al. 2012 particle shifting (shifting.hpp).
  struct Shifting {
    bool enabled = true;       // (enabled)
    double coefficient = 2.0;  // A of D = A h |v| dt (coefficient, (0, 10])
    ShiftingSurfaceKind surface = ShiftingSurfaceKind::tangential;  // (surface)
    bool velocity_correction = true;  // v += (grad v) . dr (velocity_correction)
  } shifting;

  // [sph.walls]: the dummy particles and the length of bed the run simulates. A physical end
  // wall is the case's [case] end_wall_m (common/case_spec.hpp).
  struct Walls {
    int layers = 3;               // dummy layers, must cover 2h (layers)
    double channel_length = 0.0;  // [m] along the bed, 0: default of scene.cpp (channel_length_m)
  } walls;

  // [sph.run]: how a run ends and what it guards against.
  struct Run {
    // If > 0: every fluid particle of a collapse starts displaced by a random vector of length up
    // to 1e-6 dx (std::mt19937_64 seeded with this), one member of an ensemble that samples how
    // much of a result is run-to-run sensitivity (`runout study spread`); 0: the exact lattice
    // (perturbation_seed).
    long perturbation_seed = 0;
    // End the run once the stop detector (runout_metrics.hpp, the one the summary reports) has
    // established the stop, as the depth-averaged model does (end_when_stopped).
    bool end_when_stopped = true;
    // Stability guard: no rheology of the project is an energy source, so a run whose mechanical
    // energy E_m rises above E_m(0) by more than this fraction of the column's energy scale
    // (runout_metrics.hpp) is unstable and stops with a diagnosis (energy_growth_limit).
    double energy_growth_limit = 0.05;
  } run;

  // [sph.profiles]: the thickness profile and the station velocity profiles (Liang & He 2014
  // Fig. 5; station_profiles.hpp).
  struct Profiles {
    double bin = 0.0;  // [m] bin width of the thickness profile, 0: dx (bin_m)
    // Positions and velocities are kept every interval of simulated time, and at the end the
    // profiles over the depth at the station and the static/flowing interface there are computed
    // (velocity_profile.csv, flow_interface.csv). 0.02 s gives 15-25 profiles over the 0.3-0.5 s
    // flow of Group A and costs one copy of the particle state per sample; 0: off (interval_s).
    double interval = 0.02;  // [s]
    // Station s_0 along the bed [m]; 0: the paper's x = d_i + (d_inf - d_i)/3, along the bed
    // s_0 = d_i/cos(theta) + (d_inf - d_i/cos(theta))/3 with d_inf of the final deposit
    // (runout_metrics.hpp) (station_m).
    double station = 0.0;
    double half_width = 0.0;  // [m] half-width of the sampling strip, 0: dx (half_width_m)
    // Speed below which a particle counts as static [m/s]; 0: 0.01 sqrt(g h_i), the choice
    // documented in common/velocity_profile.hpp (speed_threshold_m_s).
    double speed_threshold = 0.0;
  } profiles;
};

SphOptions read_options(common::CaseDocument& document);

// The first [sph] choice the axisymmetric form (axisymmetric.hpp) does not implement, as
// {key, value}: predictor.scheme = "explicit", ppe.source = "divergence_free"; empty strings when
// there is none. The driver rejects such a case file, the solver refuses to start.
struct OptionChoice {
  std::string key, value;
};
OptionChoice unsupported_axisymmetric_option(const SphOptions& options);

}  // namespace runout::sph
