#pragma once
// The material of the Group A–D case files (cases/column_collapse/*/*.toml), for tests that build
// a CaseSpec by hand: Liang & He 2014's mu_s = 0.6009, mu_inf = 0.8391, I0 = 0.279; bulk density
// 1590 kg/m^3 inferred from the paper's energies; quartz grains 2650 kg/m^3 of 1 mm (our choice,
// justified in the case files); bed friction 31 deg (tan 31 deg = mu_s).

#include "runout/common/rheology/material.hpp"

namespace runout::problems {

inline common::rheology::Material paper_material() {
  common::rheology::Material m;
  m.bulk_density = 1590.0;
  m.mu_i.grain_density = 2650.0;
  m.mu_i.grain_diameter = 1e-3;
  m.mu_i.solid_fraction = 1590.0 / 2650.0;
  m.mu_i.mu_s = 0.6009;
  m.mu_i.mu_2 = 0.8391;
  m.mu_i.inertial_number_0 = 0.279;
  m.bed_friction_deg = 31.0;
  return m;
}

}  // namespace runout::problems
