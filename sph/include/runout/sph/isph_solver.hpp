#pragma once
// One ISPH run on a Scene: the time step of Liang & He 2014 §2 (doc/numerics.md §1.1), planar
// or, with Scene::axisymmetric, in (r, z) (axisymmetric.hpp: ring masses, axis ghosts, hoop
// terms, r-weighted PPE solved by BiCGSTAB; the explicit predictor, shifting and the
// divergence-free source are refused there), or periodic in x with Scene::periodic_length
// (ghost_particles.hpp):
//
//  1. at x^n: neighbours, rho^n (eq. 12), D^n (eq. 22), eta^n from the rheology adapter with p^n;
//  2. predictor, eqs. (8)–(10): v* = v^n + dt g [+ dt div(tau^n)/rho, eq. (11), predictor
//     "explicit"], x* = x^n + (v^n + v*) dt/2;
//  3. at x*: rho* (eq. 13), free surface (eqs. 23–27 corrected), PPE (eq. 18) with p = 0 on the
//     surface and mirrored virtual particles at the walls;
//  4. corrector, eq. (15): v^dagger = v* - dt grad p^{n+1}/rho (walls: Adami pressure; or, with
//     SphOptions::ppe.pressure_gradient = mirrored_difference, the corrected difference form over
//     fluid and PPE mirrors, pressure_projection.hpp: the water runs need it);
//  5. predictor "semi_implicit" (default): v^{n+1} = (I - dt L_eta^n)^-1 v^dagger, the frozen-eta
//     Morris viscous step (doc/numerics.md §1.11 option c); "explicit": v^{n+1} = v^dagger (eq. 19);
//  6. x^{n+1} = x^n + (v^n + v^{n+1}) dt/2, eq. (20); optional shifting (shifting.hpp); a
//     particle closer than dx/4 to a wall plane is put back there (safeguard, counted).
//
// Each item is a phase of isph_phases.hpp, run on the point clouds at x^n and x*
// (point_cloud.hpp; doc/decisions/0028-isph-point-cloud-and-phases.md).
//
// Further choices the paper leaves open (doc/numerics.md §1.2): the PPE source (see
// resolved_source below; divergence_free: div(v*)/dt with v = 0 on the wall dummies), mirrors with the hydrostatic extension p_b + rho_0 g.(x' - x_b)
// (dp/dn = rho_0 g.n, SphOptions::ppe.wall_neumann), a pressure floor of half a layer of overburden
// for free-surface particles in the rheology (SphOptions::free_surface.rheology_pressure_layers), isolated or
// Dirichlet-less clusters get p = 0.
//
// deviation from option (c) of doc/numerics.md §1.11: the viscous step comes after the projection, not
// before it. With eta ~ mu P/|gamma_dot| frozen from a state at rest (|gamma_dot| -> floor), an
// implicit step before the projection holds the weight by viscous stress, the projection then
// sees no compression, p -> 0, hence eta -> 0 at the next step: an on/off oscillation. After the
// projection the pressure carries the weight and the viscous step only resists shear.
//
// Time step (doc/numerics.md §1.11): dt = min(C_u h / max(U_max, sqrt(g H)), C_f sqrt(h/|a|_max),
// [explicit: C_nu rho_0 h^2 / eta_max], max_time_step). The sqrt(g H) floor (H: initial height)
// bounds the first steps from a state at rest.

#include <cstddef>
#include <string>
#include <vector>

#include "runout/common/rheology/material.hpp"
#include "runout/sph/isph_phases.hpp"
#include "runout/sph/kernel.hpp"
#include "runout/sph/options.hpp"
#include "runout/sph/point_cloud.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/stress.hpp"

namespace runout::sph {

struct StepStatistics {
  long ppe_iterations = 0;
  double ppe_error = 0.0;
  std::size_t ppe_unknowns = 0;
  long viscous_iterations = 0;
  std::size_t free_surface_count = 0;
  double density_error_max = 0.0;  // max |rho*/rho_0 - 1| over interior (non-surface) particles
  double density_error_mean = 0.0;
};

struct SolverTimers {
  double neighbours = 0.0, predictor = 0.0, ppe_assembly = 0.0, ppe_solve = 0.0, corrector = 0.0,
         viscous = 0.0;  // [s] wall time
};

// The state a checkpoint keeps (isph_state.cpp): every member step() and stable_time_step()
// read from the previous step, and the counters and timers of the summary. A member added to
// IsphSolver that step() carries over must be added here too (tests/unit/sph/test_isph_state.cpp
// checks that a restored solver continues bit for bit). The one exception, the viscous step's kept
// coarse level, is handled by checkpoint_ready(): a checkpoint is taken only when the next step
// rebuilds it.
struct IsphState {
  std::vector<Vec2> position, velocity;
  std::vector<Vec2> previous_velocity;  // v^{n-1}: the viscous solve's extrapolated guess
  double previous_dt = 0.0;             // [s]
  std::vector<double> pressure;         // the PPE's warm start and the rheology's pressure
  std::vector<double> density, viscosity;
  std::vector<char> free_surface;  // the rheology's surface pressure floor
  double time = 0.0;
  long steps = 0;
  double max_acceleration = 0.0, max_viscosity = 0.0;  // the step-size rules
  bool left_channel = false;
  SolverTimers timers;
  long inertial_number_evaluations = 0, ppe_iterations_total = 0, viscous_iterations_total = 0;
  double max_density_error = 0.0;
  long wall_contacts = 0;
};

// The PPE source a run uses: `automatic` is compression_only for the granular laws (a granular
// material carries no tension; with the density-invariant source the kernel-sum deficits of
// dilating or near-surface particles, divided by dt^2, become spurious pressure that the
// pressure-dependent viscosity turns into jamming: measured on Group A a = 0.6 at dx = 1 mm,
// E_k falls from 0.068 to 0.0005 J/m within 0.02 s and the runout is 0.022 m against 0.052 m)
// and density_invariant (the paper) for newtonian fluids.
// deviation from Liang & He 2014 (eq. 18 with the full density-invariant source).
PpeSourceKind resolved_source(PpeSourceKind requested, common::rheology::RheologyKind kind);

class IsphSolver {
 public:
  IsphSolver(Scene scene, const common::rheology::Material& material,
             common::rheology::RheologyKind kind, const SphOptions& options);

  // p = rho_0 |g_y| (top of the particle column above x - y): the warm start and initial state.
  void set_hydrostatic_pressure();

  // The step size allowed by the rules above, and which limit set it ("cfl", "force", "viscous", "cap").
  double stable_time_step(std::string* limit = nullptr) const;
  // U [m/s] of the CFL rule dt = cfl h / U: the fastest particle's speed, at least sqrt(g H)
  // (H: Scene::height_scale). The mixed source's relaxation rate is U / h too.
  double courant_speed() const;
  // Advances by dt. Throws common::SimulationError on NaN, a failed linear solve or a particle
  // leaving the domain (message: particle index, position, quantity, time, step).
  StepStatistics step(double dt);

  // True once a fluid particle has passed Scene::channel_end (the run should end).
  bool front_left_channel() const { return left_channel_; }

  const Scene& scene() const { return scene_; }
  const std::vector<Vec2>& positions() const { return position_; }
  const std::vector<Vec2>& velocities() const { return velocity_; }
  const std::vector<double>& pressure() const { return pressure_; }
  const std::vector<char>& free_surface() const { return free_surface_; }
  const std::vector<double>& density() const { return density_; }
  const std::vector<double>& viscosity() const { return viscosity_; }
  // Velocities to set (an initial state): the next viscous solve then starts from v, not from the
  // extrapolation over the previous step.
  std::vector<Vec2>& mutable_velocities() {
    previous_velocity_.clear();
    return velocity_;
  }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double reference_density() const { return reference_density_; }
  double particle_mass() const { return mass_; }  // planar rho dx^2 of the lattice [kg/m]
  bool axisymmetric() const { return scene_.axisymmetric; }
  // Axisymmetric ring masses per radian m_a = rho dx^2 r_a(0) [kg/rad] (empty when planar).
  const std::vector<double>& ring_masses() const { return metric_.particle_ring_mass; }
  PpeSourceKind ppe_source() const { return source_; }
  const CubicSplineKernel& kernel() const { return kernel_; }
  const SolverTimers& timers() const { return timers_; }
  long inertial_number_evaluations() const { return inertial_number_evaluations_; }
  long ppe_iterations_total() const { return ppe_iterations_total_; }
  long viscous_iterations_total() const { return viscous_iterations_total_; }
  double max_density_error() const { return max_density_error_; }
  long wall_contacts() const { return wall_contacts_; }
  // Checkpoints (IsphState above). restore() throws std::invalid_argument when the particle
  // count is not this solver's.
  IsphState state() const;
  void restore(const IsphState& state);
  // A checkpoint taken now continues bit for bit: the next step keeps nothing that state() lacks
  // (the viscous step's kept coarse level, isph_phases.hpp, is rebuilt by the next step).
  bool checkpoint_ready() const { return viscous_.builds_next(options_); }
  long viscous_coarse_builds() const { return viscous_.coarse_builds(); }

 private:
  [[noreturn]] void fail(std::size_t particle, const std::string& quantity, double value) const;
  void check_state();
  // Throw common::SimulationError on a failed or non-finite solve.
  void check_projection(const PpeReport& report, const std::vector<double>& density_star) const;
  void check_viscous(const LinearSolveReport& report) const;

  Scene scene_;
  SphOptions options_;
  CubicSplineKernel kernel_;
  RheologyAdapter adapter_;
  common::rheology::RheologyKind kind_;
  double mass_;
  double reference_density_;
  PpeSourceKind source_;
  Metric metric_;  // set once (point_cloud.hpp)
  std::vector<Vec2> position_, velocity_;
  std::vector<Vec2> previous_velocity_;  // v^{n-1}, for the viscous solve's initial guess
  double previous_dt_ = 0.0;             // dt of the step that produced v^n [s]
  std::vector<double> pressure_, density_, viscosity_;
  std::vector<char> free_surface_;
  double time_ = 0.0;
  long steps_ = 0;
  double max_acceleration_ = 0.0;
  double max_viscosity_ = 0.0;
  bool left_channel_ = false;
  SolverTimers timers_;
  long inertial_number_evaluations_ = 0;
  long ppe_iterations_total_ = 0;
  long viscous_iterations_total_ = 0;
  double max_density_error_ = 0.0;
  long wall_contacts_ = 0;
  // The step's points and phases, their buffers kept from one step to the next.
  NeighbourSearch search_;
  PointCloud cloud_, cloud_star_;  // at x^n and at x*
  RheologyPhase rheology_;
  PredictorPhase predictor_;
  FreeSurfacePhase surface_;
  ProjectionPhase projection_;
  CorrectorPhase corrector_;
  ViscousPhase viscous_;
  PositionPhase positions_;
};

}  // namespace runout::sph
