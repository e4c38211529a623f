// The [sph] table of a case file (see options.hpp).

#include "runout/sph/options.hpp"

#include <cmath>

namespace runout::sph {

std::string to_string(PredictorKind kind) {
  return kind == PredictorKind::semi_implicit ? "semi_implicit" : "explicit";
}
std::string to_string(StressGradientKind kind) {
  return kind == StressGradientKind::symmetric ? "symmetric" : "khayyer";
}

std::string to_string(PpeSourceKind kind) {
  switch (kind) {
    case PpeSourceKind::automatic:
      return "auto";
    case PpeSourceKind::density_invariant:
      return "density_invariant";
    case PpeSourceKind::mixed:
      return "mixed";
    case PpeSourceKind::compression_only:
      return "compression_only";
    case PpeSourceKind::divergence_free:
      return "divergence_free";
  }
  return "unknown";
}
std::string to_string(WallNeumannKind kind) {
  return kind == WallNeumannKind::hydrostatic ? "hydrostatic" : "zero";
}

std::string to_string(PressureGradientKind kind) {
  return kind == PressureGradientKind::symmetric ? "symmetric" : "mirrored_difference";
}

std::string to_string(ShiftingSurfaceKind kind) {
  return kind == ShiftingSurfaceKind::tangential ? "tangential" : "fixed";
}

std::string to_string(ViscousStressForm form) {
  return form == ViscousStressForm::deviatoric ? "deviatoric" : "laplacian";
}

namespace {

using common::Range;
using common::Section;

// The flat [sph] keys before the sub-tables (issue 10), and where each one is now.
struct MovedKey {
  const char* old_key;
  const char* new_key;
};
constexpr MovedKey moved_keys[] = {
    {"ppe_rtol", "sph.ppe.rtol"},
    {"ppe_max_iterations", "sph.ppe.max_iterations"},
    {"ppe_source", "sph.ppe.source"},
    {"ppe_mixed_relaxation", "sph.ppe.mixed_relaxation_rate"},
    {"wall_neumann", "sph.ppe.wall_neumann"},
    {"pressure_gradient", "sph.ppe.pressure_gradient"},
    {"ppe_own_mirror_offset", "sph.ppe.own_mirror_offset"},
    {"ppe_epsilon2_over_h2", "sph.ppe.epsilon2_over_h2"},
    {"predictor", "sph.predictor.scheme"},
    {"stress_gradient", "sph.predictor.stress_gradient"},
    {"viscous_stress", "sph.viscous.stress"},
    {"viscous_rtol", "sph.viscous.rtol"},
    {"viscosity_ratio_cap", "sph.viscous.viscosity_ratio_cap"},
    {"cfl", "sph.time_step.cfl"},
    {"force_factor", "sph.time_step.force_factor"},
    {"viscous_factor", "sph.time_step.viscous_factor"},
    {"max_time_step_s", "sph.time_step.max_s"},
    {"max_steps", "sph.time_step.max_steps"},
    {"free_surface_threshold", "sph.free_surface.threshold"},
    {"free_surface_max_compression", "sph.free_surface.max_compression"},
    {"free_surface_min_density_ratio", "sph.free_surface.min_density_ratio"},
    {"free_surface_cone_deg", "sph.free_surface.cone_deg"},
    {"surface_pressure_layers", "sph.free_surface.rheology_pressure_layers"},
    {"shifting", "sph.shifting.enabled"},
    {"shifting_coefficient", "sph.shifting.coefficient"},
    {"shifting_surface", "sph.shifting.surface"},
    {"shifting_velocity_correction", "sph.shifting.velocity_correction"},
    {"wall_layers", "sph.walls.layers"},
    {"channel_length_m", "sph.walls.channel_length_m"},
    {"closed_channel", "case.end_wall_m (the position of the end wall along the bed [m])"},
    {"perturbation_seed", "sph.run.perturbation_seed"},
    {"end_when_stopped", "sph.run.end_when_stopped"},
    {"energy_growth_limit", "sph.run.energy_growth_limit"},
    {"profile_bin_m", "sph.profiles.bin_m"},
    {"profile_interval_s", "sph.profiles.interval_s"},
    {"profile_station_m", "sph.profiles.station_m"},
    {"profile_half_width_m", "sph.profiles.half_width_m"},
    {"profile_speed_threshold_m_s", "sph.profiles.speed_threshold_m_s"},
};

// An old flat key is an error that names its new place (cases/README.md, "[sph]").
void reject_moved_keys(const Section& s) {
  for (const MovedKey& moved : moved_keys) {
    // "predictor" and "shifting" are also the names of sub-tables ([sph.predictor]).
    if (s.has_value(moved.old_key))
      s.fail(moved.old_key,
             std::string("the key ") + moved.new_key +
                 " (the [sph] options are grouped into sub-tables, cases/README.md)",
             "the flat key of the old layout");
  }
}

template <typename Kind>
Kind pick(const std::string& value, std::initializer_list<std::pair<const char*, Kind>> kinds) {
  for (const auto& [name, kind] : kinds)
    if (value == name) return kind;
  return kinds.begin()->second;
}

SphOptions::Ppe read_ppe(common::CaseDocument& document) {
  Section s = document.section("sph.ppe");
  SphOptions::Ppe o;
  o.rtol = s.number("rtol", o.rtol, Range{0.0, 1e-2, false, true}, "-");
  o.max_iterations = s.integer("max_iterations", o.max_iterations, 1, 100000000);
  o.source = pick<PpeSourceKind>(
      s.choice("source", to_string(o.source),
               {"auto", "density_invariant", "mixed", "compression_only", "divergence_free"}),
      {{"auto", PpeSourceKind::automatic},
       {"density_invariant", PpeSourceKind::density_invariant},
       {"mixed", PpeSourceKind::mixed},
       {"compression_only", PpeSourceKind::compression_only},
       {"divergence_free", PpeSourceKind::divergence_free}});
  // A fraction per step until doc/decisions/0030: its value would mean something else now.
  if (s.has_value("mixed_relaxation"))
    s.fail("mixed_relaxation",
           "the key sph.ppe.mixed_relaxation_rate (relaxations per crossing time h/U, "
           "doc/decisions/0030-mixed-relaxation-per-unit-time.md)",
           "the fraction per step of the old source");
  o.mixed_relaxation_rate =
      s.number("mixed_relaxation_rate", o.mixed_relaxation_rate, Range::positive(), "-");
  o.wall_neumann = s.choice("wall_neumann", "hydrostatic", {"hydrostatic", "zero"}) == "zero"
                       ? WallNeumannKind::zero
                       : WallNeumannKind::hydrostatic;
  o.pressure_gradient = s.choice("pressure_gradient", "symmetric",
                                 {"symmetric", "mirrored_difference"}) == "mirrored_difference"
                            ? PressureGradientKind::mirrored_difference
                            : PressureGradientKind::symmetric;
  o.own_mirror_offset = s.boolean("own_mirror_offset", o.own_mirror_offset);
  o.epsilon2_over_h2 = s.number("epsilon2_over_h2", o.epsilon2_over_h2, Range::open(0.0, 1.0), "-");
  return o;
}

void read_predictor_and_viscous(common::CaseDocument& document, SphOptions& o) {
  Section p = document.section("sph.predictor");
  o.predictor.scheme =
      p.choice("scheme", "semi_implicit", {"semi_implicit", "explicit"}) == "explicit"
          ? PredictorKind::explicit_stress
          : PredictorKind::semi_implicit;
  o.predictor.stress_gradient =
      p.choice("stress_gradient", "symmetric", {"symmetric", "khayyer"}) == "khayyer"
          ? StressGradientKind::khayyer
          : StressGradientKind::symmetric;
  Section v = document.section("sph.viscous");
  o.viscous.stress = v.choice("stress", "deviatoric", {"deviatoric", "laplacian"}) == "laplacian"
                         ? ViscousStressForm::laplacian
                         : ViscousStressForm::deviatoric;
  o.viscous.rtol = v.number("rtol", o.viscous.rtol, Range{0.0, 1e-2, false, true}, "-");
  o.viscous.coarse_reuse_steps =
      v.integer("coarse_reuse_steps", o.viscous.coarse_reuse_steps, 1, 16);
  o.viscous.coarse_correction =
      v.choice("coarse_correction", "multiplicative", {"multiplicative", "additive"}) == "additive"
          ? CoarseCorrection::additive
          : CoarseCorrection::multiplicative;
  o.viscous.viscosity_ratio_cap =
      v.number("viscosity_ratio_cap", o.viscous.viscosity_ratio_cap, Range::positive(), "-");
}

SphOptions::TimeStep read_time_step(common::CaseDocument& document) {
  Section s = document.section("sph.time_step");
  SphOptions::TimeStep o;
  o.cfl = s.number("cfl", o.cfl, Range{0.0, 0.5, false, true}, "-");
  o.force_factor = s.number("force_factor", o.force_factor, Range{0.0, 1.0, false, true}, "-");
  o.viscous_factor =
      s.number("viscous_factor", o.viscous_factor, Range{0.0, 0.5, false, true}, "-");
  o.max = s.number("max_s", o.max, Range::non_negative(), "s");
  o.max_steps = s.integer("max_steps", o.max_steps, 1, 1000000000L);
  return o;
}

SphOptions::FreeSurface read_free_surface(common::CaseDocument& document) {
  Section s = document.section("sph.free_surface");
  SphOptions::FreeSurface o;
  o.threshold = s.number("threshold", o.threshold, Range::open(0.0, 2.0), "-");
  o.max_compression = s.number("max_compression", o.max_compression, Range::non_negative(), "-");
  o.min_density_ratio =
      s.number("min_density_ratio", o.min_density_ratio, Range{0.0, 1.0, true, false}, "-");
  o.cone_deg = s.number("cone_deg", o.cone_deg, Range::open(0.0, 90.0), "deg");
  o.rheology_pressure_layers = s.number("rheology_pressure_layers", o.rheology_pressure_layers,
                                        Range::closed(0.0, 2.0), "-");
  return o;
}

SphOptions::Shifting read_shifting(common::CaseDocument& document) {
  Section s = document.section("sph.shifting");
  SphOptions::Shifting o;
  o.enabled = s.boolean("enabled", o.enabled);
  o.coefficient = s.number("coefficient", o.coefficient, Range{0.0, 10.0, false, true}, "-");
  o.surface = s.choice("surface", "tangential", {"tangential", "fixed"}) == "fixed"
                  ? ShiftingSurfaceKind::fixed
                  : ShiftingSurfaceKind::tangential;
  o.velocity_correction = s.boolean("velocity_correction", o.velocity_correction);
  return o;
}

SphOptions::Walls read_walls(common::CaseDocument& document, double h_over_dx) {
  Section s = document.section("sph.walls");
  SphOptions::Walls o;
  o.layers = static_cast<int>(s.integer("layers", o.layers, 1, 20));
  if (o.layers < 2.0 * h_over_dx)
    s.fail("layers",
           "at least 2 h/dx = " + std::to_string(2.0 * h_over_dx) +
               " layers (the kernel support, doc/numerics.md §1.8)",
           std::to_string(o.layers));
  o.channel_length = s.number("channel_length_m", o.channel_length, Range::non_negative(), "m");
  return o;
}

void read_run_and_profiles(common::CaseDocument& document, SphOptions& o) {
  Section r = document.section("sph.run");
  o.run.perturbation_seed = r.integer("perturbation_seed", o.run.perturbation_seed, 0, 1000000000L);
  o.run.end_when_stopped = r.boolean("end_when_stopped", o.run.end_when_stopped);
  o.run.energy_growth_limit =
      r.number("energy_growth_limit", o.run.energy_growth_limit, Range::positive(), "-");
  Section p = document.section("sph.profiles");
  SphOptions::Profiles& f = o.profiles;
  f.bin = p.number("bin_m", f.bin, Range::non_negative(), "m");
  f.interval = p.number("interval_s", f.interval, Range::non_negative(), "s");
  f.station = p.number("station_m", f.station, Range::non_negative(), "m");
  f.half_width = p.number("half_width_m", f.half_width, Range::non_negative(), "m");
  f.speed_threshold =
      p.number("speed_threshold_m_s", f.speed_threshold, Range::non_negative(), "m/s");
}

}  // namespace

SphOptions read_options(common::CaseDocument& document) {
  Section s = document.section("sph");
  reject_moved_keys(s);
  SphOptions o;
  o.spacing = s.required_number("spacing_m", Range::positive(), "m");
  o.h_over_dx = s.number("h_over_dx", o.h_over_dx, Range::closed(1.0, 2.0), "-");
  o.ppe = read_ppe(document);
  read_predictor_and_viscous(document, o);
  o.time_step = read_time_step(document);
  o.free_surface = read_free_surface(document);
  o.shifting = read_shifting(document);
  o.walls = read_walls(document, o.h_over_dx);
  read_run_and_profiles(document, o);
  return o;
}

OptionChoice unsupported_axisymmetric_option(const SphOptions& options) {
  if (options.predictor.scheme == PredictorKind::explicit_stress)
    return {"predictor.scheme", "\"explicit\""};
  if (options.ppe.source == PpeSourceKind::divergence_free)
    return {"ppe.source", "\"divergence_free\""};
  return {};
}

}  // namespace runout::sph
