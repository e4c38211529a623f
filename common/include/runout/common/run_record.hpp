#pragma once
// What one run of one model with one rheology reports: the time series and the summary row that
// goes into OUT/summary.json and the cross-model runout table. Filled by the solvers through the
// shared metrics (runout_metrics.hpp), so both models are measured the same way.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace runout::common {

// One row of time_series.csv. Energies per unit width [J/m] (planar) or total [J] (axisymmetric),
// datum at the bed foot of the back wall (the initial column bottom, Liang & He 2014 eqs. 28–30).
struct TimeSeriesRow {
  double time = 0.0;              // [s]
  double front_position = 0.0;    // s_f along the bed from the back wall [m]
  double kinetic_energy = 0.0;    // E_k, eq. (28)
  double potential_energy = 0.0;  // E_g, eq. (29)
  double mechanical_energy = 0.0; // E_m = E_k + E_g, eq. (30)
  double mass = 0.0;              // [kg/m] or [kg]
};

// A deposit profile along the bed: bed-normal thickness [m] at bed coordinates s [m] (or radius).
struct DepthProfile {
  std::vector<double> position;
  std::vector<double> thickness;
};

struct RunSummary {
  std::string case_name;
  std::string model;               // "sph" | "savage_hutter"
  std::string rheology;            // "coulomb" | "mu_i" | "newtonian"
  double runout = 0.0;             // delta_d [m]: front travel beyond the initial column edge, along the bed
  double final_spread = 0.0;       // d_inf = delta_d + d_i / cos(theta) [m]
  double final_height = 0.0;       // h_inf at the back wall (on the axis) [m]
  bool stopped = false;
  std::optional<double> stop_time; // [s], empty if it never stopped
  double b = 0.0;                  // Liang & He 2014 eq. (31): (d_inf/d_i)/(h_inf/d_inf)
  long resolution = 0;             // cells or particles
  std::string resolution_unit;     // "cells" | "particles"
  long steps = 0;
  double wall_time = 0.0;          // [s]
  double mass_error = 0.0;         // |M(T)/M(0) - 1|
  double end_time = 0.0;           // simulated time reached [s]
  std::map<std::string, double> counters;  // solver-specific figures (rhs evaluations, PPE iterations, ...)
};

struct RunRecord {
  RunSummary summary;
  std::vector<TimeSeriesRow> time_series;
  DepthProfile final_profile;
};

}  // namespace runout::common
