// Checkpoints of an ISPH run: IsphSolver::state() and restore() (isph_solver.hpp).

#include <stdexcept>
#include <string>

#include "runout/sph/isph_solver.hpp"

namespace runout::sph {

IsphState IsphSolver::state() const {
  IsphState s;
  s.position = position_;
  s.velocity = velocity_;
  s.previous_velocity = previous_velocity_;
  s.previous_dt = previous_dt_;
  s.pressure = pressure_;
  s.density = density_;
  s.viscosity = viscosity_;
  s.free_surface = free_surface_;
  s.time = time_;
  s.steps = steps_;
  s.max_acceleration = max_acceleration_;
  s.max_viscosity = max_viscosity_;
  s.left_channel = left_channel_;
  s.timers = timers_;
  s.inertial_number_evaluations = inertial_number_evaluations_;
  s.ppe_iterations_total = ppe_iterations_total_;
  s.viscous_iterations_total = viscous_iterations_total_;
  s.max_density_error = max_density_error_;
  s.wall_contacts = wall_contacts_;
  return s;
}

void IsphSolver::restore(const IsphState& s) {
  viscous_.forget();
  const std::size_t n = position_.size();
  const auto check = [&](std::size_t size, const char* field) {
    if (size != n)
      throw std::invalid_argument(std::string("sph: checkpoint field ") + field + " has " +
                                  std::to_string(size) + " values for " + std::to_string(n) +
                                  " particles");
  };
  check(s.position.size(), "position");
  check(s.velocity.size(), "velocity");
  if (!s.previous_velocity.empty()) check(s.previous_velocity.size(), "previous_velocity");
  check(s.pressure.size(), "pressure");
  check(s.density.size(), "density");
  check(s.viscosity.size(), "viscosity");
  check(s.free_surface.size(), "free_surface");
  position_ = s.position;
  velocity_ = s.velocity;
  previous_velocity_ = s.previous_velocity;
  previous_dt_ = s.previous_dt;
  pressure_ = s.pressure;
  density_ = s.density;
  viscosity_ = s.viscosity;
  free_surface_ = s.free_surface;
  time_ = s.time;
  steps_ = s.steps;
  max_acceleration_ = s.max_acceleration;
  max_viscosity_ = s.max_viscosity;
  left_channel_ = s.left_channel;
  timers_ = s.timers;
  inertial_number_evaluations_ = s.inertial_number_evaluations;
  ppe_iterations_total_ = s.ppe_iterations_total;
  viscous_iterations_total_ = s.viscous_iterations_total;
  max_density_error_ = s.max_density_error;
  wall_contacts_ = s.wall_contacts;
}

}  // namespace runout::sph
