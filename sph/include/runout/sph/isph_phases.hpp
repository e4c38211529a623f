#pragma once
// The phases of one ISPH step (isph_solver.hpp lists the step; doc/numerics.md §1.1;
// doc/decisions/0028-isph-point-cloud-and-phases.md). Each phase is a small class that owns the
// buffers it fills, kept from one step to the next, and reads the run's constants from a
// StepContext. IsphSolver::step calls them in order:
//
//   RheologyPhase        at x^n: rho^n, volumes, D^n, eta^n
//   PredictorPhase       v*, x*
//   FreeSurfacePhase     at x*: rho*, volumes, the free-surface flags
//   ProjectionPhase      the PPE, p^{n+1}
//   CorrectorPhase       v^dagger = v* - dt grad p / rho
//   ViscousPhase         the implicit viscous step (semi-implicit predictor)
//   PositionPhase        x^{n+1}, shifting, periodic wrap, wall clearance
//   density_diagnostics  the interior density error of the projection

#include <cstddef>
#include <memory>
#include <vector>

#include "runout/sph/kernel.hpp"
#include "runout/sph/options.hpp"
#include "runout/sph/point_cloud.hpp"
#include "runout/sph/predictor.hpp"
#include "runout/sph/pressure_projection.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/stress.hpp"

namespace runout::sph {

// The constants of a run and the step size, as every phase reads them.
struct StepContext {
  const Scene& scene;
  const SphOptions& options;
  const CubicSplineKernel& kernel;
  const Metric& metric;
  double reference_density;  // rho_0 [kg/m^3]
  PpeSourceKind source;      // resolved_source() of the run
  double dt;                 // [s]
  double courant_speed;      // U [m/s] of the time-step rule at x^n (IsphSolver::courant_speed)
};

// The state of the particles at x^n that the phases read and update (IsphSolver's members).
struct ParticleState {
  std::vector<Vec2>& position;
  std::vector<Vec2>& velocity;
  std::vector<double>& pressure;
  std::vector<double>& density;
  std::vector<double>& viscosity;
  std::vector<char>& free_surface;
};

// Step 1 at x^n: rho^n (eq. 12; axisymmetric: ring_density), the volumes, D^n (eq. 22) and eta^n
// from the rheology with p^n and the surface pressure floor.
class RheologyPhase {
 public:
  // Returns eta_max; `evaluations` counts the inertial-number evaluations.
  double run(const StepContext& context, const PointCloud& cloud, const RheologyAdapter& adapter,
             ParticleState state, long& evaluations);

  std::vector<double> density_all;  // rho^n per summed point (ghosts: the parent's; dummies: rho_0)
  std::vector<double> volume;       // m/rho (axisymmetric: mu/rho) per summed point
  std::vector<Tensor2> correction;  // Khayyer's L_a (stress_gradient = khayyer), else empty
  std::vector<Tensor2> rate;        // D^n per particle

 private:
  std::vector<double> hoop_rate_, rheology_pressure_;
};

// Step 2, eqs. (8)–(10): v* = v^n + dt (g [+ div(tau^n)/rho]), x* = x^n + (v^n + v*) dt/2.
class PredictorPhase {
 public:
  void run(const StepContext& context, const PointCloud& cloud, const RheologyPhase& rheology,
           const ParticleState& state, double max_viscosity);

  std::vector<Vec2> velocity_star, position_star;

 private:
  std::vector<Vec2> stress_acceleration_;
  std::vector<Tensor2> stress_;
};

// Step 3 at x*: rho* (eq. 13), the volumes and the free-surface flags (eqs. 23–27, corrected).
class FreeSurfacePhase {
 public:
  void run(const StepContext& context, const PointCloud& cloud, std::vector<char>& free_surface);

  std::vector<double> density_star;  // rho* per particle
  std::vector<double> volume_star;   // per summed point (ghosts: the parent's; dummies: m/rho_0)

 private:
  std::vector<double> volume_particles_;
};

// Step 3, the PPE (eq. 18) on the cloud at x*: p^{n+1} into `pressure`.
class ProjectionPhase {
 public:
  PpeReport run(const StepContext& context, const PointCloud& cloud,
                const FreeSurfacePhase& surface, const PredictorPhase& predictor,
                const ParticleState& state);

 private:
  void velocity_divergence(const StepContext& context, const PointCloud& cloud,
                           const FreeSurfacePhase& surface, const PredictorPhase& predictor);

  std::vector<double> compression_, source_density_, divergence_;
  PpeWorkspace workspace_;
};

// Step 4, eq. (15): v^dagger = v* - dt (grad p / rho) on the cloud at x*.
class CorrectorPhase {
 public:
  void run(const StepContext& context, const PointCloud& cloud, const FreeSurfacePhase& surface,
           const PredictorPhase& predictor, const std::vector<double>& pressure);

  std::vector<Vec2> velocity_new;  // v^dagger, then (ViscousPhase) v^{n+1}

 private:
  void mirrored_difference(const StepContext& context, const PointCloud& cloud,
                           const FreeSurfacePhase& surface, const PredictorPhase& predictor,
                           const std::vector<double>& pressure);
  void symmetric(const StepContext& context, const PointCloud& cloud,
                 const FreeSurfacePhase& surface, const std::vector<double>& pressure);

  std::vector<double> pressure_all_, density_all_, volume_all_, wall_pressure_, planar_mass_all_;
  std::vector<Tensor2> gradient_correction_;
  std::vector<Vec2> pressure_acceleration_;
};

// Step 5 (predictor "semi_implicit"): v^{n+1} = (I - dt L_eta^n)^-1 v^dagger on the cloud at x^n
// (frozen eta^n), started from v^n + (dt / dt_prev)(v^n - v^{n-1}) (predictor.hpp).
// The coupled preconditioner's coarse level is built on the first of every
// `sph.viscous.coarse_reuse_steps` consecutive viscous steps and kept for the others
// (doc/decisions/0036-viscous-coarse-level-kept-over-steps.md).
class ViscousPhase {
 public:
  LinearSolveReport run(const StepContext& context, const PointCloud& cloud,
                        const RheologyPhase& rheology, const ParticleState& state,
                        const std::vector<Vec2>& previous_velocity, double previous_dt,
                        std::vector<Vec2>& velocity);
  // The next run() builds its coarse level: nothing is kept that a restored run would lack.
  bool builds_next(const SphOptions& options) const {
    return !kept_coarse_ || kept_for_ >= options.viscous.coarse_reuse_steps;
  }
  // Drops the kept coarse level (a step without a viscous solve, a restored state).
  void forget() {
    kept_coarse_.reset();
    kept_for_ = 0;
  }
  // Coarse levels built by this object (a test diagnostic: not checkpointed, not in the summary).
  long coarse_builds() const { return coarse_builds_; }

 private:
  std::vector<Vec2> guess_;
  std::shared_ptr<const CoupledCoarseLevel> kept_coarse_;
  long kept_for_ = 0;       // viscous steps that have used kept_coarse_
  long coarse_builds_ = 0;  // coarse levels built
};

// Step 6, eq. (20): x^{n+1} = x^n + (v^n + v^{n+1}) dt/2, v <- v^{n+1}; particle shifting
// (shifting.hpp) on the points of the cloud at x* carried along; the periodic wrap; the
// wall-clearance safeguard. Returns the largest |dv|/dt.
class PositionPhase {
 public:
  double run(const StepContext& context, const PointCloud& cloud_star,
             const std::vector<Vec2>& velocity_new, bool viscous, ParticleState state);
  // Safeguard, not in the paper: a particle closer to a wall plane than a quarter spacing is put
  // back to that distance and loses its velocity towards the wall (see isph_phases.cpp).
  // Returns the number of contacts.
  static long enforce_wall_clearance(const Scene& scene, std::vector<Vec2>& position,
                                     std::vector<Vec2>& velocity);

 private:
  void shift(const StepContext& context, const PointCloud& cloud_star, bool viscous,
             ParticleState& state);

  std::vector<Vec2> shifted_, point_velocity_;
};

// The density error of the projection over the interior (non-surface) particles:
// fills the free-surface count and the max and mean |rho*/rho_0 - 1| of `stats`.
struct StepStatistics;
void density_diagnostics(const std::vector<double>& density_star,
                         const std::vector<char>& free_surface, double reference_density,
                         StepStatistics& stats);

}  // namespace runout::sph
