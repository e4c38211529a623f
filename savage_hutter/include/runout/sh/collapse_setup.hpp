#pragma once
// From a CaseSpec to the profile problem of a planar column collapse (case_spec.hpp geometry):
// a reflective wall at s = 0 (the back wall), the bed s in [0, L], the initial bed-normal
// thickness h(s) = CaseSpec::initial_thickness(s) as exact cell averages (the profile is linear
// with its only jump at the gate s = d_i/cos(theta)), at rest, and a wall at s = L (a closed
// domain, so mass is conserved to round-off; reaching it ends the run, see ShOptions).
// Axisymmetric cases (theta = 0): s is the radius r, the column of radius r_i = d_i sits on the
// axis, the grid is radial (grid.hpp) and the r = 0 face carries no flux.

#include "runout/common/case_spec.hpp"
#include "runout/common/rheology/material.hpp"
#include "runout/sh/options.hpp"
#include "runout/sh/profile_solver.hpp"

namespace runout::sh {

// The deepest initial bed-normal thickness, at the gate [m].
double deepest_initial_thickness(const common::CaseSpec& spec);

// L of options.domain_length = 0 (options.hpp): d_i/cos(theta) + 1.2 x the front travel of the
// Mangeney et al. 2000 / Kerswell 2005 kinematics up to end_time (or to the stop), and at least
// 3 d_i/cos(theta) [m].
double automatic_domain_length(const common::CaseSpec& spec, const ShOptions& options,
                               common::rheology::RheologyKind rheology);

// K_act/K_pass: unity, or Savage & Hutter 1989 with internal friction atan(mu_s) and bed
// friction delta = bed_friction_deg (delta is clipped to phi if it exceeds it by < 1e-6 rad).
common::rheology::EarthPressureCoefficients earth_pressure_for(const common::CaseSpec& spec,
                                                               const ShOptions& options);

ProfileProblem collapse_problem(const common::CaseSpec& spec, const ShOptions& options,
                                common::rheology::RheologyKind rheology);

}  // namespace runout::sh
