// Entry point of the ISPH model for the driver (see solver.hpp): a column collapse of a case.

#include "runout/sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "runout/common/run_loop.hpp"
#include "runout/common/runout_metrics.hpp"
#include "runout/common/velocity_profile.hpp"
#include "runout/sph/case_scenes.hpp"
#include "runout/sph/diagnostics.hpp"
#include "runout/sph/isph_checkpoint.hpp"
#include "runout/sph/isph_solver.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/station_profiles.hpp"

namespace runout::sph {

namespace {

// The fields of a snapshot; its time and step are the run loop's.
common::Snapshot make_snapshot(const IsphSolver& solver) {
  common::Snapshot snapshot;
  const auto& x = solver.positions();
  const auto& v = solver.velocities();
  snapshot.position.reserve(2 * x.size());
  std::vector<double> velocity;
  velocity.reserve(2 * x.size());
  std::vector<double> surface(x.size()), viscosity(solver.viscosity());
  for (std::size_t a = 0; a < x.size(); ++a) {
    snapshot.position.push_back(x[a].x);
    snapshot.position.push_back(x[a].y);
    velocity.push_back(v[a].x);
    velocity.push_back(v[a].y);
    surface[a] = solver.free_surface()[a] ? 1.0 : 0.0;
  }
  snapshot.vectors.emplace_back("velocity", std::move(velocity));
  snapshot.scalars.emplace_back("pressure", solver.pressure());
  snapshot.scalars.emplace_back("free_surface", std::move(surface));
  snapshot.scalars.emplace_back("density", solver.density());
  snapshot.scalars.emplace_back("effective_viscosity", std::move(viscosity));
  return snapshot;
}

// A granular or viscous run only dissipates: E_m rising by more than `limit` x the column's
// energy scale is a numerical instability; stop with the fastest particle named.
void check_energy_growth(const IsphSolver& solver, double mechanical, double initial_mechanical,
                         double energy_scale, double limit) {
  const double rise = mechanical - initial_mechanical;
  if (!(rise > limit * energy_scale)) return;
  const auto& v = solver.velocities();
  std::size_t fastest = 0;
  for (std::size_t a = 1; a < v.size(); ++a)
    if (norm(v[a]) > norm(v[fastest])) fastest = a;
  const Vec2 x = solver.positions()[fastest];
  std::ostringstream message;
  message << "sph: unstable: the mechanical energy rose by " << rise << " (more than "
          << "sph.run.energy_growth_limit = " << limit << " x the column energy " << energy_scale
          << ") at t = " << solver.time() << " s (step " << solver.steps() << "); fastest particle "
          << fastest << " at (" << x.x << ", " << x.y << ") m with |v| = " << norm(v[fastest])
          << " m/s";
  throw common::SimulationError(message.str());
}

// The ISPH collapse for the run loop (run_loop.hpp): the column of the case on its scene.
class IsphModel final : public common::SteppedModel {
 public:
  IsphModel(const common::CaseSpec& spec, const SphOptions& options,
            common::rheology::RheologyKind rheology)
      : spec_(spec),
        options_(options),
        rheology_(rheology),
        solver_(build_case_scene(spec, options), spec.material, rheology, options),
        measures_(spec, solver_),
        bin_(options.profiles.bin > 0.0 ? options.profiles.bin : options.spacing),
        length_(channel_length_for(spec, options)),
        energy_scale_(common::column_energy_scale(spec)),
        profiles_(options.profiles.interval) {
    solver_.set_hydrostatic_pressure();
    set_initial_velocities(spec, solver_);
    const common::ModelEnergies e = energies();
    initial_mechanical_ = e.kinetic + e.potential;
    if (profiles_.due(solver_.time()))
      profiles_.record(solver_.time(), solver_.positions(), solver_.velocities());
  }

  common::ModelTraits traits() const override {
    return {"sph",
            common::rheology::to_string(rheology_),
            static_cast<long>(solver_.positions().size()),
            "particles",
            common::Landing::isph,
            options_.run.end_when_stopped,
            false};
  }
  double stable_step() const override { return solver_.stable_time_step(); }
  void advance(double dt) override {
    if (solver_.steps() >= options_.time_step.max_steps)
      throw common::SimulationError(
          "sph: sph.time_step.max_steps = " + std::to_string(options_.time_step.max_steps) +
          " reached at t = " + std::to_string(solver_.time()) + " s");
    const StepStatistics stats = solver_.step(dt);
    max_ppe_error_ = std::max(max_ppe_error_, stats.ppe_error);
  }
  double time() const override { return solver_.time(); }
  long steps() const override { return solver_.steps(); }
  common::ModelEnergies energies() const override {
    const Energies e =
        solver_.axisymmetric()
            ? axisymmetric_energies(solver_.positions(), solver_.velocities(),
                                    solver_.ring_masses(), spec_.gravity)
            : sph::energies(solver_.positions(), solver_.velocities(), solver_.particle_mass(),
                            spec_.gravity, solver_.scene().slope_rad);
    return {e.kinetic, e.potential, e.mass};
  }
  // The thickness profile of the main body, grains and clumps ahead of it left out (diagnostics.hpp).
  common::DepthProfile deposit_profile() const override {
    const double cut = particle_front(solver_.positions(), solver_.kernel().smoothing_length());
    return thickness_profile(solver_.positions(), solver_.scene().spacing, bin_, length_, cut);
  }
  common::Snapshot snapshot() const override { return make_snapshot(solver_); }
  // The stability guard, the station samples, and the end of the channel.
  common::PostStep after_step(double time, const common::ModelEnergies& e) override {
    if (solver_.scene().periodic_length == 0.0)  // particles wrapping around a period change E_g
      check_energy_growth(solver_, e.kinetic + e.potential, initial_mechanical_, energy_scale_,
                          options_.run.energy_growth_limit);
    track_projected_density_error();
    if (profiles_.due(time)) profiles_.record(time, solver_.positions(), solver_.velocities());
    if (!solver_.front_left_channel()) return {};
    std::ostringstream message;
    message << "sph: the front reached the end of the channel (" << length_
            << " m along the bed) at t = " << time
            << " s; the run ends here (set sph.walls.channel_length_m to go on)";
    return {true, message.str()};
  }
  void finish(const common::LoopState& /*state*/, common::RunRecord& record) override {
    add_counters(record.summary);
    measures_.add_counters(solver_, record.summary.counters);
    add_station_profiles(record);
  }
  // Checkpoints: the solver's state (IsphState), the guard's reference, the counters of the
  // model, the station samples (isph_checkpoint.hpp).
  void save(common::CheckpointWriter& out) const override {
    // The run loop calls save() only when checkpoint_ready(); elsewhere the resumed run would
    // differ (a kept coarse level is not in the state, isph_solver.hpp).
    if (!solver_.checkpoint_ready())
      throw std::logic_error("sph: checkpoint requested while a viscous coarse level is kept");
    save_isph_state(out, solver_.state());
    out.number("sph.initial_mechanical", initial_mechanical_);
    out.number("sph.max_ppe_error", max_ppe_error_);
    out.number("sph.max_projected_density_error", max_projected_density_error_);
    save_profile_history(out, profiles_);
  }
  bool checkpoint_ready() const override { return solver_.checkpoint_ready(); }
  void restore(common::CheckpointReader& in) override {
    solver_.restore(restore_isph_state(in));
    initial_mechanical_ = in.number("sph.initial_mechanical");
    max_ppe_error_ = in.number("sph.max_ppe_error");
    max_projected_density_error_ = in.number("sph.max_projected_density_error");
    restore_profile_history(in, profiles_);
  }

 private:
  void add_counters(common::RunSummary& summary) const;
  void add_station_profiles(common::RunRecord& record);
  // The compression the projection left: the kernel density at the start of the last step
  // (after the projection of the one before) over rho_0, minus 1, max over the particles off
  // the free surface. Deficits (rho < rho_0) are left out: next to a free surface they are the
  // kernel's truncation, not a density error.
  void track_projected_density_error() {
    const auto& density = solver_.density();
    const auto& surface = solver_.free_surface();
    const double reference = solver_.reference_density();
    for (std::size_t a = 0; a < density.size(); ++a)
      if (!surface[a])
        max_projected_density_error_ =
            std::max(max_projected_density_error_, density[a] / reference - 1.0);
  }

  const common::CaseSpec& spec_;
  const SphOptions& options_;
  common::rheology::RheologyKind rheology_;
  IsphSolver solver_;
  SceneMeasures measures_;
  double bin_, length_, energy_scale_;
  double initial_mechanical_ = 0.0;
  double max_ppe_error_ = 0.0;
  double max_projected_density_error_ = 0.0;
  // Particle states for the station velocity profiles (Fig. 5), computed once d_inf is known.
  ProfileHistory profiles_;
};

void IsphModel::add_counters(common::RunSummary& summary) const {
  const long steps = solver_.steps();
  const SolverTimers& timers = solver_.timers();
  auto& c = summary.counters;
  c["ppe_iterations_total"] = static_cast<double>(solver_.ppe_iterations_total());
  c["ppe_iterations_mean"] =
      steps ? static_cast<double>(solver_.ppe_iterations_total()) / static_cast<double>(steps)
            : 0.0;
  c["ppe_max_relative_residual"] = max_ppe_error_;
  c["viscous_iterations_total"] = static_cast<double>(solver_.viscous_iterations_total());
  c["inertial_number_evaluations"] = static_cast<double>(solver_.inertial_number_evaluations());
  c["neighbour_seconds"] = timers.neighbours;
  c["predictor_seconds"] = timers.predictor;
  c["ppe_assembly_seconds"] = timers.ppe_assembly;
  c["ppe_solve_seconds"] = timers.ppe_solve;
  c["corrector_seconds"] = timers.corrector;
  c["viscous_seconds"] = timers.viscous;
  c["particle_front_m"] = particle_front(solver_.positions(), solver_.kernel().smoothing_length());
  c["max_density_error"] = solver_.max_density_error();
  c["max_projected_density_error"] = max_projected_density_error_;
  c["wall_contacts"] = static_cast<double>(solver_.wall_contacts());
  c["reference_density"] = solver_.reference_density();
  c["front_left_channel"] = solver_.front_left_channel() ? 1.0 : 0.0;
  c["channel_length_m"] = length_;
  c["particle_steps_per_second"] = summary.wall_time > 0.0
                                       ? static_cast<double>(summary.resolution) *
                                             static_cast<double>(summary.steps) / summary.wall_time
                                       : 0.0;
  // Axisymmetric: the body's volume 2 pi sum_a dx^2 r_a = 2 pi sum_a m_a / rho (ring masses per
  // radian), comparable with the case's pi r_i^2 h_i [m^3]; planar: N dx^2 [m^2].
  const Scene& scene = solver_.scene();
  double particle_volume = static_cast<double>(summary.resolution) * scene.spacing * scene.spacing;
  if (solver_.axisymmetric()) {
    particle_volume = 0.0;
    for (double m : solver_.ring_masses()) particle_volume += 2.0 * M_PI * m / scene.bulk_density;
  }
  c["initial_volume_particles_m2"] = particle_volume;
  c["initial_volume_case_m2"] = spec_.initial_volume();
}

// Station velocity profiles and static/flowing interface (station_profiles.hpp).
void IsphModel::add_station_profiles(common::RunRecord& record) {
  if (!profiles_.enabled()) return;
  if (profiles_.last_time() < solver_.time())
    profiles_.record(solver_.time(), solver_.positions(), solver_.velocities());
  const double station =
      options_.profiles.station > 0.0
          ? options_.profiles.station
          : paper_profile_station(spec_.gate_position_along_bed(), record.summary.final_spread);
  const double half_width =
      options_.profiles.half_width > 0.0 ? options_.profiles.half_width : solver_.scene().spacing;
  const double threshold =
      options_.profiles.speed_threshold > 0.0
          ? options_.profiles.speed_threshold
          : common::default_static_speed_threshold(spec_.gravity, spec_.column.height);
  profiles_.fill(station, half_width, threshold, bin_, record);
  auto& c = record.summary.counters;
  c["profile_station_m"] = station;
  c["profile_half_width_m"] = half_width;
  c["profile_speed_threshold_m_s"] = threshold;
  c["profile_samples"] = static_cast<double>(profiles_.size());
}

}  // namespace

std::string enabled_features(const common::CaseSpec& spec, const SphOptions& options,
                             common::rheology::RheologyKind rheology) {
  std::ostringstream out;
  const bool axisymmetric = spec.geometry == common::Geometry::axisymmetric;
  if (axisymmetric)
    out << "sph: axisymmetric ISPH in (r, z): ring masses, axis ghosts with signed radius, hoop "
           "terms, r-weighted PPE (BiCGSTAB + two-level aggregation); "
           "energies and mass of the whole body\n";
  else
    out << "sph: planar ISPH (Liang & He 2014), slope-aligned coordinates, slope " << spec.slope_deg
        << " deg\n";
  out << "sph: rheology " << common::rheology::to_string(rheology) << ", regularisation "
      << common::rheology::to_string(spec.material.regularisation.kind) << "\n"
      << "sph: cubic spline kernel, h/dx = " << options.h_over_dx << ", dx = " << options.spacing
      << " m\n"
      << "sph: predictor " << to_string(options.predictor.scheme) << ", stress gradient "
      << to_string(options.predictor.stress_gradient);
  if (options.predictor.scheme == PredictorKind::semi_implicit) {
    out << "; implicit viscous step, rtol " << options.viscous.rtol;
    const long reuse = options.viscous.coarse_reuse_steps;
    if (options.viscous.stress == ViscousStressForm::deviatoric)
      out << ", coupled coarse level rebuilt every "
          << (reuse == 1 ? std::string("step") : std::to_string(reuse) + " steps") << ", "
          << (options.viscous.coarse_correction == CoarseCorrection::multiplicative
                  ? "multiplicative between Jacobi sweeps"
                  : "additive");
  }
  out << "\n"
      << "sph: PPE eq. (18), source " << to_string(resolved_source(options.ppe.source, rheology))
      << (axisymmetric ? ", BiCGSTAB + two-level aggregation" : ", CG + two-level aggregation")
      << ", rtol " << options.ppe.rtol << ", mirrored walls (Neumann "
      << to_string(options.ppe.wall_neumann) << "), pressure gradient "
      << to_string(options.ppe.pressure_gradient)
      << (options.ppe.pressure_gradient == PressureGradientKind::symmetric
              ? " (Adami wall pressure)"
              : " (PPE mirrors)")
      << "\n"
      << "sph: surface pressure in the rheology " << options.free_surface.rheology_pressure_layers
      << " layers, shifting " << (options.shifting.enabled ? "lind2012" : "off") << "\n"
      << "sph: free surface two-step (eqs. 24-27 corrected), c_1 = "
      << options.free_surface.threshold << ", cone " << options.free_surface.cone_deg << " deg\n"
      << "sph: walls " << options.walls.layers << " dummy layers, no slip; "
      << (axisymmetric ? "axis r = 0 by ghosts"
                       : "vertical back wall (tilted by the slope in bed coordinates)")
      << "\n"
      << "sph: channel length " << channel_length_for(spec, options) << " m\n"
      << "sph: stability guard: E_m may not rise by more than " << options.run.energy_growth_limit
      << " x the column energy\n";
  if (options.profiles.interval > 0.0)
    out << "sph: station velocity profiles (Fig. 5) every " << options.profiles.interval << " s at "
        << (options.profiles.station > 0.0 ? std::to_string(options.profiles.station) + " m"
                                           : std::string("d_i + (d_inf - d_i)/3"))
        << ", static below "
        << (options.profiles.speed_threshold > 0.0
                ? options.profiles.speed_threshold
                : common::default_static_speed_threshold(spec.gravity, spec.column.height))
        << " m/s\n";
  return out.str();
}

common::RunRecord simulate(const common::CaseSpec& spec, const SphOptions& options,
                           common::rheology::RheologyKind rheology,
                           const common::RunControl& control) {
  IsphModel model(spec, options, rheology);
  return common::run_loop(model, spec, control);
}

}  // namespace runout::sph
