// The phases of one ISPH step (see isph_phases.hpp).

#include "runout/sph/isph_phases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runout/sph/axisymmetric.hpp"
#include "runout/sph/density.hpp"
#include "runout/sph/free_surface.hpp"
#include "runout/sph/isph_solver.hpp"
#include "runout/sph/pair_kernel.hpp"
#include "runout/sph/shifting.hpp"

namespace runout::sph {

double RheologyPhase::run(const StepContext& context, const PointCloud& cloud,
                          const RheologyAdapter& adapter, ParticleState state, long& evaluations) {
  const std::size_t nf = cloud.particle_count, nr = cloud.summed_count();
  const CubicSplineKernel& kernel = context.kernel;
  const bool axisymmetric = context.metric.axisymmetric;
  state.density =
      axisymmetric
          ? ring_density(cloud.position, cloud.neighbours, nf, nr, cloud.ring_mass, kernel)
          : kernel_density(cloud.position, cloud.neighbours, nf, nr, context.metric.mass, kernel);
  cloud.continue_field(state.density, context.reference_density, density_all);
  // Volumes of the planar operators: m/rho; axisymmetric: the area A_b = mu_b/rho_b with the
  // planar mass mu_b = m_b / r_b (axisymmetric.hpp).
  volume.resize(nr);
  for (std::size_t b = 0; b < nr; ++b) volume[b] = cloud.planar_mass[b] / density_all[b];
  if (context.options.predictor.stress_gradient == StressGradientKind::khayyer)
    correction = kernel_correction(cloud.position, cloud.neighbours, nf, nr, volume, kernel);
  else correction.clear();
  // The strain rate feeds the viscosity of a granular law and the explicit predictor's stress; a
  // Newtonian run with the implicit viscous step needs neither (its eta is a constant).
  const bool explicit_stress = context.options.predictor.scheme == PredictorKind::explicit_stress;
  if (adapter.uses_shear_rate() || explicit_stress) {
    rate = strain_rate(cloud.position, cloud.velocity, cloud.neighbours, nf, nr, volume, kernel,
                       correction);
    if (axisymmetric) hoop_rate_ = hoop_strain_rate(state.position, state.velocity);
  } else {
    rate.assign(nf, Tensor2{});
    if (axisymmetric) hoop_rate_.assign(nf, 0.0);
  }
  // Pressure handed to the rheology: a free-surface particle carries p = 0 at its centre in the
  // PPE, but its centre lies half a spacing below the surface it represents, so its confining
  // pressure is rho_0 |g| dx/2; with P = 0 the surface layer and thin fronts would be frictionless.
  // deviation from Liang & He 2014 (no treatment given); SphOptions::free_surface.rheology_pressure_layers
  // (doc/decisions/0006-surface-pressure-half-layer.md).
  rheology_pressure_.assign(state.pressure.begin(), state.pressure.end());
  const double surface_pressure = context.options.free_surface.rheology_pressure_layers *
                                  context.reference_density * norm(context.scene.gravity) *
                                  context.scene.spacing;
  for (std::size_t a = 0; a < nf; ++a)
    rheology_pressure_[a] =
        std::max(rheology_pressure_[a], state.free_surface[a] ? surface_pressure : 0.0);
  state.viscosity = effective_viscosities(rate, rheology_pressure_, adapter, &evaluations,
                                          axisymmetric ? &hoop_rate_ : nullptr);
  double max_viscosity = 0.0;
  for (double eta : state.viscosity) max_viscosity = std::max(max_viscosity, eta);
  return max_viscosity;
}

void PredictorPhase::run(const StepContext& context, const PointCloud& cloud,
                         const RheologyPhase& rheology, const ParticleState& state,
                         double max_viscosity) {
  const std::size_t nf = cloud.particle_count;
  const double dt = context.dt;
  stress_acceleration_.assign(nf, Vec2{});
  if (context.options.predictor.scheme == PredictorKind::explicit_stress && max_viscosity > 0.0) {
    stress_.resize(nf);
    for (std::size_t a = 0; a < nf; ++a) stress_[a] = (2.0 * state.viscosity[a]) * rheology.rate[a];
    stress_acceleration_ = stress_acceleration(
        cloud.position, cloud.neighbours, nf, cloud.summed_count(), context.metric.mass,
        rheology.density_all, stress_, context.kernel, rheology.correction);
  }
  velocity_star.resize(nf);
  position_star.resize(nf);
  const Vec2 gravity = context.scene.gravity;
  const long nl = static_cast<long>(nf);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    velocity_star[a] = state.velocity[a] + dt * (gravity + stress_acceleration_[a]);
    position_star[a] = state.position[a] + (0.5 * dt) * (state.velocity[a] + velocity_star[a]);
  }
}

void FreeSurfacePhase::run(const StepContext& context, const PointCloud& cloud,
                           std::vector<char>& free_surface) {
  const std::size_t nf = cloud.particle_count, nr = cloud.summed_count();
  const double rho0 = context.reference_density;
  const SphOptions& options = context.options;
  density_star =
      context.metric.axisymmetric
          ? ring_density(cloud.position, cloud.neighbours, nf, nr, cloud.ring_mass, context.kernel)
          : kernel_density(cloud.position, cloud.neighbours, nf, nr, context.metric.mass,
                           context.kernel);
  // Volumes per point: particles mu/rho* (planar: m/rho*), ghosts their parent's, dummies
  // m/rho_0 (axisymmetric: rho dx^2 r / (rho_0 r), the same).
  volume_particles_.resize(nf);
  for (std::size_t a = 0; a < nf; ++a)
    volume_particles_[a] = cloud.planar_mass[a] / density_star[a];
  cloud.continue_field(volume_particles_, context.metric.mass / rho0, volume_star);
  FreeSurfaceParameters parameters;
  parameters.threshold = options.free_surface.threshold;
  parameters.cone_cos = std::cos(options.free_surface.cone_deg * M_PI / 180.0);
  free_surface = detect_free_surface(cloud.position, cloud.neighbours, nf, nr, volume_star,
                                     context.kernel, parameters);
  // A compressed particle is not on a free surface, whatever its neighbourhood looks like: at a
  // thin front the geometric test flags particles squeezed onto each other or onto the bed, and
  // p = 0 would leave them clumped. They keep a PPE row (doc/numerics.md §1.9: misclassification;
  // doc/decisions/0005-free-surface-max-compression.md).
  if (options.free_surface.max_compression > 0.0)
    for (std::size_t a = 0; a < nf; ++a)
      if (free_surface[a] && density_star[a] > (1.0 + options.free_surface.max_compression) * rho0)
        free_surface[a] = 0;
  // A dilute particle (fragment, splash, cavity roof) is free surface (SphOptions::free_surface.
  // min_density_ratio; Koshizuka & Oka 1996's number-density test).
  if (options.free_surface.min_density_ratio > 0.0)
    for (std::size_t a = 0; a < nf; ++a)
      if (density_star[a] < options.free_surface.min_density_ratio * rho0) free_surface[a] = 1;
}

PpeReport ProjectionPhase::run(const StepContext& context, const PointCloud& cloud,
                               const FreeSurfacePhase& surface, const PredictorPhase& predictor,
                               const ParticleState& state) {
  const SphOptions& options = context.options;
  const std::size_t nf = cloud.particle_count;
  const double dt = context.dt;
  const bool hydrostatic = options.ppe.wall_neumann == WallNeumannKind::hydrostatic;
  // With the own-mirror offset the Neumann condition carries the gravity flux through the walls:
  // the compression of the gravity predictor against the dummies leaves the source
  // (PpeParameters::own_mirror_offset).
  const bool remove_compression = options.ppe.own_mirror_offset && hydrostatic &&
                                  context.source != PpeSourceKind::divergence_free;
  if (remove_compression) {
    wall_gravity_compression(cloud, context.metric, (0.5 * dt * dt) * context.scene.gravity,
                             context.kernel, compression_);
    source_density_.assign(surface.density_star.begin(), surface.density_star.end());
    for (std::size_t a = 0; a < nf; ++a) source_density_[a] -= compression_[a];
  }
  if (context.source == PpeSourceKind::divergence_free)
    velocity_divergence(context, cloud, surface, predictor);
  PpeParameters parameters;
  parameters.source = context.source;
  parameters.relaxation =
      mixed_relaxation_fraction(options.ppe.mixed_relaxation_rate, context.courant_speed, dt,
                                context.kernel.smoothing_length());
  parameters.reference_density = context.reference_density;
  parameters.gravity = context.scene.gravity;
  parameters.hydrostatic_mirrors = hydrostatic;
  parameters.own_mirror_offset = options.ppe.own_mirror_offset;
  const double h = context.kernel.smoothing_length();
  parameters.epsilon2 = options.ppe.epsilon2_over_h2 * h * h;
  parameters.dt = dt;
  parameters.rtol = options.ppe.rtol;
  parameters.max_iterations = options.ppe.max_iterations;
  const PpeFields fields{surface.density_star,
                         remove_compression ? source_density_ : surface.density_star, state.density,
                         divergence_, state.free_surface};
  return solve_pressure_poisson(cloud, context.metric, context.kernel, fields, parameters,
                                state.pressure, workspace_);
}

void ProjectionPhase::velocity_divergence(const StepContext& context, const PointCloud& cloud,
                                          const FreeSurfacePhase& surface,
                                          const PredictorPhase& predictor) {
  // div(v*)_a = (1/rho_a) sum_b m (v*_b - v*_a) . grad_a W_ab over particles and dummies (v = 0).
  const std::size_t nf = cloud.particle_count, nr = cloud.summed_count();
  const NeighbourList& list = cloud.neighbours;
  const std::vector<Vec2>& points = cloud.position;
  const std::vector<Vec2>& v = predictor.velocity_star;
  divergence_.assign(nf, 0.0);
  const long nl = static_cast<long>(nf);
  const PairKernel pair(list, points, context.kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    double sum = 0.0;
    for (std::size_t k = list.begin(a); k < list.end(a); ++k) {
      const std::size_t b = list.indices[k];
      if (b >= nr) continue;
      const Vec2 vb = b < nf ? v[b] : Vec2{};
      sum += dot(vb - v[a], pair.gradient(k, a, b));
    }
    divergence_[a] = context.metric.mass * sum / surface.density_star[a];
  }
}

void CorrectorPhase::run(const StepContext& context, const PointCloud& cloud,
                         const FreeSurfacePhase& surface, const PredictorPhase& predictor,
                         const std::vector<double>& pressure) {
  if (context.options.ppe.pressure_gradient == PressureGradientKind::mirrored_difference)
    mirrored_difference(context, cloud, surface, predictor, pressure);
  else symmetric(context, cloud, surface, pressure);
  const std::size_t nf = cloud.particle_count;
  velocity_new.resize(nf);
  for (std::size_t a = 0; a < nf; ++a)
    velocity_new[a] = predictor.velocity_star[a] + context.dt * pressure_acceleration_[a];
}

void CorrectorPhase::mirrored_difference(const StepContext& context, const PointCloud& cloud,
                                         const FreeSurfacePhase& surface,
                                         const PredictorPhase& predictor,
                                         const std::vector<double>& pressure) {
  // Mirrors carry the values the PPE's Neumann condition assumed (pressure_projection.hpp);
  // ghosts and dummies are left out of this form (zeros below are never read).
  const std::size_t nf = cloud.particle_count, nr = cloud.summed_count();
  const bool hydrostatic = context.options.ppe.wall_neumann == WallNeumannKind::hydrostatic;
  pressure_all_.assign(pressure.begin(), pressure.end());
  pressure_all_.resize(nr, 0.0);
  density_all_.assign(surface.density_star.begin(), surface.density_star.end());
  density_all_.resize(nr, context.reference_density);
  volume_all_.assign(surface.volume_star.begin(), surface.volume_star.end());
  const IndexRange mirrors = cloud.mirrors();
  for (std::size_t k = 0; k < mirrors.size(); ++k) {
    const std::size_t b = cloud.mirror_parent[k];
    double mirror_pressure = pressure[b];
    if (hydrostatic)
      mirror_pressure +=
          context.reference_density *
          dot(context.scene.gravity, cloud.position[mirrors.begin + k] - cloud.mirror_shift_of(k) -
                                         predictor.position_star[b]);
    pressure_all_.push_back(mirror_pressure);
    density_all_.push_back(surface.density_star[b]);
    volume_all_.push_back(surface.volume_star[b]);
  }
  gradient_correction_ = mirrored_gradient_correction(cloud.position, cloud.neighbours, nf, nr,
                                                      volume_all_, context.kernel);
  pressure_acceleration_ = mirrored_pressure_acceleration(cloud.position, cloud.neighbours, nf, nr,
                                                          volume_all_, density_all_, pressure_all_,
                                                          gradient_correction_, context.kernel);
}

void CorrectorPhase::symmetric(const StepContext& context, const PointCloud& cloud,
                               const FreeSurfacePhase& surface,
                               const std::vector<double>& pressure) {
  // Particles and ghosts (the parent's p, rho*), then the dummies with the Adami pressure.
  const std::size_t nr = cloud.summed_count();
  const IndexRange ghosts = cloud.ghosts();
  pressure_all_.assign(pressure.begin(), pressure.end());
  density_all_.assign(surface.density_star.begin(), surface.density_star.end());
  for (std::size_t parent : cloud.ghost_parent) {
    pressure_all_.push_back(pressure[parent]);
    density_all_.push_back(surface.density_star[parent]);
  }
  wall_pressure_ =
      wall_pressure(cloud.position, cloud.wall_neighbours, ghosts.end, cloud.wall_count,
                    pressure_all_, density_all_, context.scene.gravity, context.kernel);
  pressure_all_.insert(pressure_all_.end(), wall_pressure_.begin(), wall_pressure_.end());
  density_all_.resize(nr, context.reference_density);
  // The dummies take the lattice mass rho dx^2 (equal to m_w / r_w up to rounding).
  planar_mass_all_.assign(cloud.planar_mass.begin(),
                          cloud.planar_mass.begin() + static_cast<long>(ghosts.end));
  planar_mass_all_.resize(nr, context.metric.mass);
  pressure_acceleration(cloud, context.metric, planar_mass_all_, density_all_, pressure_all_,
                        context.kernel, pressure_acceleration_);
}

LinearSolveReport ViscousPhase::run(const StepContext& context, const PointCloud& cloud,
                                    const RheologyPhase& rheology, const ParticleState& state,
                                    const std::vector<Vec2>& previous_velocity, double previous_dt,
                                    std::vector<Vec2>& velocity) {
  const std::size_t nf = cloud.particle_count;
  const double dt = context.dt;
  // Initial guess: v^n extrapolated linearly over the step from v^{n-1},
  // v^n + (dt / dt_prev)(v^n - v^{n-1}) (predictor.hpp).
  guess_.assign(state.velocity.begin(), state.velocity.end());
  if (previous_velocity.size() == nf && previous_dt > 0.0) {
    const double ratio = dt / previous_dt;
    for (std::size_t a = 0; a < nf; ++a)
      guess_[a] = state.velocity[a] + ratio * (state.velocity[a] - previous_velocity[a]);
  }
  const SphOptions& options = context.options;
  const double h = context.kernel.smoothing_length();
  if (builds_next(options)) forget();
  const LinearSolveReport report = ghosted_viscous_step(
      cloud.position, cloud.neighbours, cloud.ghost_layout(context.metric.axisymmetric),
      cloud.summed_count(), cloud.planar_mass, rheology.density_all, state.viscosity,
      context.kernel, options.ppe.epsilon2_over_h2 * h * h, dt, options.viscous.rtol,
      options.ppe.max_iterations, velocity, &guess_, options.viscous.stress, &kept_coarse_,
      options.viscous.coarse_correction);
  if (report.coarse_built) {
    ++coarse_builds_;
    kept_for_ = 0;
  }
  if (kept_coarse_) ++kept_for_;
  return report;
}

double PositionPhase::run(const StepContext& context, const PointCloud& cloud_star,
                          const std::vector<Vec2>& velocity_new, bool viscous,
                          ParticleState state) {
  const std::size_t nf = state.position.size();
  const double dt = context.dt;
  const double length = context.scene.periodic_length;
  const bool shifting = context.options.shifting.enabled;
  double max_acceleration = 0.0;
  for (std::size_t a = 0; a < nf; ++a) {
    max_acceleration = std::max(max_acceleration, norm(velocity_new[a] - state.velocity[a]) / dt);
    state.position[a] = state.position[a] + (0.5 * dt) * (state.velocity[a] + velocity_new[a]);
    state.velocity[a] = velocity_new[a];
    // Back into [0, L), unless shifting follows: it places the periodic images of x* at their
    // parents' new positions plus the offsets they had at x*, so the parents must not yet have
    // been wrapped (it wraps them itself, below).
    if (length > 0.0 && !shifting)
      state.position[a].x -= length * std::floor(state.position[a].x / length);
  }
  if (shifting) shift(context, cloud_star, viscous, state);
  return max_acceleration;
}

void PositionPhase::shift(const StepContext& context, const PointCloud& cloud_star, bool viscous,
                          ParticleState& state) {
  // Points as the neighbours of x* index them: particles at x^{n+1}, the ghosts of x* moved with
  // their parents, the dummies (shifting.hpp).
  cloud_star.carried_to(state.position, state.velocity, shifted_, point_velocity_);
  const SphOptions& options = context.options;
  ShiftingParameters shifting;
  shifting.correct_velocity = options.shifting.velocity_correction;
  // The velocity is carried along where the support is full (shifting.hpp): at a surface or a
  // fragment the gradient is noise (an inviscid spray; the top of a tall axisymmetric column
  // next to the axis, doc/decisions/0025). A viscous or granular run holds to its no-slip
  // walls, so its dummies count with v = 0; an inviscid one slips, and they do not count.
  shifting.no_slip_walls = viscous;
  shifting.interior_threshold = options.free_surface.threshold;
  shifting.coefficient = options.shifting.coefficient;
  shifting.surface_tangential = options.shifting.surface == ShiftingSurfaceKind::tangential;
  const std::size_t nf = cloud_star.particle_count;
  shift_particles(shifted_, state.velocity, point_velocity_, cloud_star.neighbours, nf,
                  cloud_star.ghosts().end, cloud_star.summed_count(), state.free_surface,
                  context.scene.spacing, context.dt, context.kernel, shifting);
  std::copy(shifted_.begin(), shifted_.begin() + static_cast<long>(nf), state.position.begin());
  const double length = context.scene.periodic_length;
  if (length > 0.0)
    for (std::size_t a = 0; a < nf; ++a)
      state.position[a].x -= length * std::floor(state.position[a].x / length);
}

long PositionPhase::enforce_wall_clearance(const Scene& scene, std::vector<Vec2>& position,
                                           std::vector<Vec2>& velocity) {
  // Safeguard, not in the paper: a particle closer to a wall plane than a quarter spacing (the
  // first lattice row sits at half a spacing) is put back to that distance and loses its velocity
  // towards the wall. Thin free-surface layers (p = 0) are held by the wall pressure alone, which
  // the cubic-spline gradient (vanishing at r -> 0) cannot always do. Counted in "wall_contacts".
  const WallPlanes& w = scene.planes;
  const double clearance = 0.25 * scene.spacing;
  long contacts = 0;
  for (std::size_t a = 0; a < position.size(); ++a) {
    Vec2& x = position[a];
    Vec2& v = velocity[a];
    if (w.has_bed && x.y < clearance && x.x >= w.bed_x_min && x.x <= w.bed_x_max) {
      x.y = clearance;
      v.y = std::max(v.y, 0.0);
      ++contacts;
    }
    if (w.has_left && w.left_tilt == 0.0 && x.x < w.left_x + clearance && x.y > 0.0) {
      x.x = w.left_x + clearance;
      v.x = std::max(v.x, 0.0);
      ++contacts;
    } else if (w.has_left && w.left_tilt != 0.0 && x.y > 0.0) {
      const double distance = w.left_distance(x);
      if (distance < clearance) {
        const Vec2 normal = w.left_normal();
        x += (clearance - distance) * normal;
        const double inward = dot(v, normal);
        if (inward < 0.0) v -= inward * normal;
        ++contacts;
      }
    }
    if (w.has_right && x.x > w.right_x - clearance && x.y > 0.0) {
      x.x = w.right_x - clearance;
      v.x = std::min(v.x, 0.0);
      ++contacts;
    }
  }
  return contacts;
}

void density_diagnostics(const std::vector<double>& density_star,
                         const std::vector<char>& free_surface, double reference_density,
                         StepStatistics& stats) {
  double error_sum = 0.0, error_max = 0.0;
  std::size_t interior = 0;
  for (std::size_t a = 0; a < density_star.size(); ++a) {
    if (free_surface[a]) {
      ++stats.free_surface_count;
      continue;
    }
    const double e = std::abs(density_star[a] / reference_density - 1.0);
    error_sum += e;
    error_max = std::max(error_max, e);
    ++interior;
  }
  stats.density_error_max = error_max;
  stats.density_error_mean = interior ? error_sum / static_cast<double>(interior) : 0.0;
}

}  // namespace runout::sph
