// One ISPH run on a Scene (see isph_solver.hpp).

#include "runout/sph/isph_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "runout/common/run_control.hpp"
#include "runout/sph/density.hpp"

namespace runout::sph {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double grid_viscosity(double density, double h, double g) { return density * h * std::sqrt(g * h); }

}  // namespace

PpeSourceKind resolved_source(PpeSourceKind requested, common::rheology::RheologyKind kind) {
  if (requested != PpeSourceKind::automatic) return requested;
  return kind == common::rheology::RheologyKind::newtonian ? PpeSourceKind::density_invariant
                                                           : PpeSourceKind::mixed;
}

namespace {

// The options the axisymmetric form does not implement, refused with the key that selects them.
void check_axisymmetric_options(const SphOptions& options) {
  const OptionChoice unsupported = unsupported_axisymmetric_option(options);
  if (!unsupported.key.empty())
    throw common::SimulationError("sph: [sph] " + unsupported.key + " = " + unsupported.value +
                                  " is not implemented for geometry = \"axisymmetric\"");
}

}  // namespace

IsphSolver::IsphSolver(Scene scene, const common::rheology::Material& material,
                       common::rheology::RheologyKind kind, const SphOptions& options)
    : scene_(std::move(scene)),
      options_(options),
      kernel_(options.h_over_dx * scene_.spacing),
      adapter_(material, kind,
               options.viscous.viscosity_ratio_cap *
                   grid_viscosity(scene_.bulk_density, options.h_over_dx * scene_.spacing,
                                  norm(scene_.gravity))),
      kind_(kind),
      mass_(scene_.particle_mass()),
      reference_density_(lattice_reference_density(kernel_, scene_.spacing, mass_)),
      source_(resolved_source(options.ppe.source, kind)),
      metric_(Metric::of(scene_.axisymmetric, mass_, scene_.fluid, scene_.wall)) {
  position_ = scene_.fluid;
  const std::size_t n = position_.size();
  if (scene_.axisymmetric) check_axisymmetric_options(options_);
  velocity_.assign(n, Vec2{});
  pressure_.assign(n, 0.0);
  density_.assign(n, reference_density_);
  viscosity_.assign(n, 0.0);
  free_surface_.assign(n, 0);
  max_acceleration_ = norm(scene_.gravity);
}

void IsphSolver::set_hydrostatic_pressure() {
  // Column top per lattice column of width dx (the initial state is a lattice).
  std::map<long, double> top;
  for (const Vec2& p : position_) {
    const long column = static_cast<long>(std::floor(p.x / scene_.spacing));
    auto it = top.find(column);
    if (it == top.end()) top[column] = p.y;
    else it->second = std::max(it->second, p.y);
  }
  const double g_normal = std::abs(scene_.gravity.y);
  for (std::size_t a = 0; a < position_.size(); ++a) {
    const long column = static_cast<long>(std::floor(position_[a].x / scene_.spacing));
    const double surface = top[column] + 0.5 * scene_.spacing;
    pressure_[a] = reference_density_ * g_normal * std::max(0.0, surface - position_[a].y);
  }
}

double IsphSolver::courant_speed() const {
  double speed = std::sqrt(norm(scene_.gravity) * scene_.height_scale);
  for (const Vec2& v : velocity_) speed = std::max(speed, norm(v));
  return speed;
}

double IsphSolver::stable_time_step(std::string* limit) const {
  const double h = kernel_.smoothing_length();
  double dt = options_.time_step.cfl * h / courant_speed();
  std::string active = "cfl";
  const double acceleration = std::max(max_acceleration_, 1e-12);
  const double dt_force = options_.time_step.force_factor * std::sqrt(h / acceleration);
  if (dt_force < dt) {
    dt = dt_force;
    active = "force";
  }
  if (options_.predictor.scheme == PredictorKind::explicit_stress) {
    // eta_eff decreases with |gamma_dot|, so its value at |gamma_dot| = 0 (the regularisation's
    // floor or cap) bounds it for any shear rate the step may produce.
    double eta_max = max_viscosity_;
    for (double p : pressure_) eta_max = std::max(eta_max, adapter_.viscosity(0.0, p));
    const double dt_viscous =
        eta_max > 0.0 ? options_.time_step.viscous_factor * reference_density_ * h * h / eta_max
                      : dt;
    if (dt_viscous < dt) {
      dt = dt_viscous;
      active = "viscous";
    }
  }
  if (options_.time_step.max > 0.0 && options_.time_step.max < dt) {
    dt = options_.time_step.max;
    active = "cap";
  }
  if (limit) *limit = active;
  return dt;
}

void IsphSolver::fail(std::size_t particle, const std::string& quantity, double value) const {
  std::ostringstream message;
  message << "sph: particle " << particle << " (x = " << position_[particle].x
          << " m, y = " << position_[particle].y << " m): " << quantity << " = " << value
          << " at t = " << time_ << " s (step " << steps_ << ")";
  throw common::SimulationError(message.str());
}

void IsphSolver::check_state() {
  const Scene& s = scene_;
  for (std::size_t a = 0; a < position_.size(); ++a) {
    const Vec2 p = position_[a], v = velocity_[a];
    if (!std::isfinite(p.x)) fail(a, "x", p.x);
    if (!std::isfinite(p.y)) fail(a, "y", p.y);
    if (!std::isfinite(v.x)) fail(a, "u", v.x);
    if (!std::isfinite(v.y)) fail(a, "v", v.y);
    if (!std::isfinite(pressure_[a])) fail(a, "pressure", pressure_[a]);
    if (p.x < s.x_min || p.x > s.x_max) fail(a, "x outside the domain", p.x);
    if (p.y < s.y_min || p.y > s.y_max) fail(a, "y outside the domain", p.y);
    if (p.x > s.channel_end) left_channel_ = true;
  }
}

void IsphSolver::check_projection(const PpeReport& report,
                                  const std::vector<double>& density_star) const {
  if (report.non_finite_row >= 0) {
    std::size_t particle = 0;
    for (std::size_t a = 0, k = 0; a < position_.size(); ++a)
      if (!free_surface_[a] && static_cast<long>(k++) == report.non_finite_row) particle = a;
    fail(particle,
         "PPE right-hand side or pressure (rho* = " + std::to_string(density_star[particle]) + ")",
         pressure_[particle]);
  }
  if (!report.success) {
    std::ostringstream message;
    message << "sph: pressure Poisson solve failed at t = " << time_ << " s (step " << steps_
            << "): " << report.iterations << " Krylov iterations, relative residual "
            << report.error << " > sph.ppe.rtol = " << options_.ppe.rtol << " (" << report.unknowns
            << " unknowns)";
    throw common::SimulationError(message.str());
  }
}

void IsphSolver::check_viscous(const LinearSolveReport& report) const {
  if (report.success) return;
  std::ostringstream message;
  message << "sph: implicit viscous solve failed at t = " << time_ << " s (step " << steps_
          << "): " << report.iterations << " iterations, relative residual " << report.error
          << " (eta_max = " << max_viscosity_ << " Pa s)";
  throw common::SimulationError(message.str());
}

// The step of isph_solver.hpp as its phases (isph_phases.hpp), on the point clouds at x^n and
// x* (point_cloud.hpp).
StepStatistics IsphSolver::step(double dt) {
  StepStatistics stats;
  const double speed = courant_speed();  // U [m/s]: the mixed source relaxes at U / h
  const StepContext context{scene_,  options_, kernel_, metric_, reference_density_,
                            source_, dt,       speed};
  const ParticleState state{position_, velocity_, pressure_, density_, viscosity_, free_surface_};

  // 1. At x^n: the cloud, rho^n, D^n, eta^n.
  auto start = Clock::now();
  build_point_cloud(cloud_, position_, scene_, metric_, kernel_, CloudOptions{}, search_);
  cloud_.set_velocity(velocity_);
  timers_.neighbours += seconds_since(start);
  start = Clock::now();
  max_viscosity_ = rheology_.run(context, cloud_, adapter_, state, inertial_number_evaluations_);

  // 2. Predictor, eqs. (8)–(10).
  predictor_.run(context, cloud_, rheology_, state, max_viscosity_);
  timers_.predictor += seconds_since(start);

  // 3. At x*: the cloud with the PPE mirrors (axisymmetric: the axis is a mirror plane), rho*,
  // the free surface, the PPE.
  start = Clock::now();
  CloudOptions star;
  star.mirrors = true;
  star.wall_neighbours = options_.ppe.pressure_gradient == PressureGradientKind::symmetric;
  build_point_cloud(cloud_star_, predictor_.position_star, scene_, metric_, kernel_, star, search_);
  timers_.neighbours += seconds_since(start);
  start = Clock::now();
  surface_.run(context, cloud_star_, free_surface_);
  timers_.corrector += seconds_since(start);
  const PpeReport report = projection_.run(context, cloud_star_, surface_, predictor_, state);
  timers_.ppe_assembly += report.assembly_seconds;
  timers_.ppe_solve += report.solve_seconds;
  check_projection(report, surface_.density_star);
  stats.ppe_iterations = report.iterations;
  stats.ppe_error = report.error;
  stats.ppe_unknowns = report.unknowns;
  ppe_iterations_total_ += report.iterations;

  // 4. Corrector, eq. (15) and (19).
  start = Clock::now();
  corrector_.run(context, cloud_star_, surface_, predictor_, pressure_);
  timers_.corrector += seconds_since(start);

  // 5. Implicit viscous step (semi-implicit predictor), on the cloud at x^n (frozen eta^n).
  if (options_.predictor.scheme == PredictorKind::semi_implicit && max_viscosity_ > 0.0) {
    start = Clock::now();
    const LinearSolveReport viscous =
        viscous_.run(context, cloud_, rheology_, state, previous_velocity_, previous_dt_,
                     corrector_.velocity_new);
    timers_.viscous += seconds_since(start);
    check_viscous(viscous);
    stats.viscous_iterations = viscous.iterations;
    viscous_iterations_total_ += viscous.iterations;
  } else {
    viscous_.forget();  // a coarse level is kept only over consecutive viscous steps
  }

  // 6. Positions, eq. (20), shifting, the wall-clearance safeguard.
  previous_velocity_ = velocity_;
  previous_dt_ = dt;
  const double max_acceleration =
      positions_.run(context, cloud_star_, corrector_.velocity_new, max_viscosity_ > 0.0, state);
  max_acceleration_ = std::max(max_acceleration, 1e-3 * norm(scene_.gravity));
  wall_contacts_ += PositionPhase::enforce_wall_clearance(scene_, position_, velocity_);

  // Diagnostics of the projection: density error of the interior.
  density_diagnostics(surface_.density_star, free_surface_, reference_density_, stats);
  max_density_error_ = std::max(max_density_error_, stats.density_error_max);

  time_ += dt;
  ++steps_;
  check_state();
  return stats;
}

}  // namespace runout::sph
