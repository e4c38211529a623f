#pragma once
// Earth-pressure coefficient K of the depth-averaged model (Savage & Hutter 1989, JFM 199):
//   K_act/pass = 2 sec^2(phi) [1 -/+ sqrt(1 - cos^2(phi) sec^2(delta))] - 1,   delta <= phi,
// "act" where the flow extends (du/dx > 0), "pass" where it is compressed (du/dx < 0).
// K = 1 (hydrostatic, isotropic pressure) is the choice that matches the isotropic-pressure
// continuum of the ISPH model; it is the default of the case option savage_hutter.earth_pressure.

namespace runout::common::rheology {

enum class EarthPressureKind { unity, savage_hutter };

struct EarthPressureCoefficients {
  double active = 1.0;   // K_act [-]
  double passive = 1.0;  // K_pass [-]
};

// Internal friction angle phi and bed friction angle delta in radians; requires delta <= phi.
EarthPressureCoefficients savage_hutter_earth_pressure(double internal_friction_rad,
                                                       double bed_friction_rad);

}  // namespace runout::common::rheology
