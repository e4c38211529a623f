// The [sph] table and its sub-tables (sph/options.hpp): required spacing, defaults, choices,
// cross-key checks, and the old flat keys refused with their new place.

#include <gtest/gtest.h>

#include <string>

#include "runout/common/case_document.hpp"
#include "runout/sph/options.hpp"

using runout::common::CaseDocument;
using runout::common::CaseError;
using namespace runout::sph;

TEST(SphOptions, ReadsKeysAndDefaults) {
  auto document = CaseDocument::from_string(
      "[sph]\nspacing_m = 2e-3\n[sph.predictor]\nscheme = \"explicit\"\nstress_gradient = "
      "\"khayyer\"\n"
      "[sph.ppe]\nsource = \"density_invariant\"\n[sph.shifting]\nenabled = true\n",
      "test.toml");
  const SphOptions o = read_options(document);
  EXPECT_EQ(o.spacing, 2e-3);
  EXPECT_EQ(o.predictor.scheme, PredictorKind::explicit_stress);
  EXPECT_EQ(o.predictor.stress_gradient, StressGradientKind::khayyer);
  EXPECT_EQ(o.ppe.source, PpeSourceKind::density_invariant);
  EXPECT_TRUE(o.shifting.enabled);
  EXPECT_EQ(o.h_over_dx, 1.3);  // documented default (doc/numerics.md §1.3)
  EXPECT_EQ(o.ppe.wall_neumann, WallNeumannKind::hydrostatic);
  EXPECT_EQ(o.ppe.pressure_gradient, PressureGradientKind::symmetric);
  EXPECT_TRUE(o.run.end_when_stopped);
  // doc/decisions/0037-viscous-multiplicative-coarse-correction.md
  EXPECT_EQ(o.viscous.coarse_correction, CoarseCorrection::multiplicative);
  document.reject_unknown_keys();  // every key above was read
}

TEST(SphOptions, ReadsWaterKeys) {
  auto document = CaseDocument::from_string(
      "[sph]\nspacing_m = 2e-3\n[sph.ppe]\nsource = \"divergence_free\"\n"
      "pressure_gradient = \"mirrored_difference\"\n[sph.run]\nend_when_stopped = false\n",
      "water.toml");
  const SphOptions o = read_options(document);
  EXPECT_EQ(o.ppe.source, PpeSourceKind::divergence_free);
  EXPECT_EQ(o.ppe.pressure_gradient, PressureGradientKind::mirrored_difference);
  EXPECT_FALSE(o.run.end_when_stopped);
  document.reject_unknown_keys();
}

TEST(SphOptions, DottedOverridesReachTheSubTables) {
  auto document = CaseDocument::from_string("[sph]\nspacing_m = 2e-3\n", "set.toml");
  document.apply_override("sph.ppe.source=mixed");
  document.apply_override("sph.time_step.cfl=0.05");
  document.apply_override("sph.viscous.coarse_correction=additive");
  const SphOptions o = read_options(document);
  EXPECT_EQ(o.ppe.source, PpeSourceKind::mixed);
  EXPECT_EQ(o.time_step.cfl, 0.05);
  EXPECT_EQ(o.viscous.coarse_correction, CoarseCorrection::additive);
  document.reject_unknown_keys();
}

// The mixed source's fraction per step became a rate (doc/decisions/0030): the old key, whose
// value would now mean something else, is refused with the new one in the message.
TEST(SphOptions, TheMixedRelaxationIsARate) {
  auto document = CaseDocument::from_string(
      "[sph]\nspacing_m = 1e-3\n[sph.ppe]\nmixed_relaxation = 0.1\n", "old.toml");
  try {
    read_options(document);
    ADD_FAILURE() << "mixed_relaxation was accepted";
  } catch (const CaseError& error) {
    EXPECT_NE(std::string(error.what()).find("sph.ppe.mixed_relaxation_rate"), std::string::npos)
        << error.what();
  }
  auto rate = CaseDocument::from_string("[sph]\nspacing_m = 1e-3\n", "set.toml");
  EXPECT_DOUBLE_EQ(read_options(rate).ppe.mixed_relaxation_rate, 1.0);
  rate.apply_override("sph.ppe.mixed_relaxation_rate=0.5");
  EXPECT_DOUBLE_EQ(read_options(rate).ppe.mixed_relaxation_rate, 0.5);
}

TEST(SphOptions, RejectsADensityRatioOfOne) {
  auto document = CaseDocument::from_string(
      "[sph]\nspacing_m = 0.0225\n[sph.free_surface]\nmin_density_ratio = 0.8\n", "tank.toml");
  const SphOptions o = read_options(document);
  EXPECT_DOUBLE_EQ(o.free_surface.min_density_ratio, 0.8);
  document.reject_unknown_keys();
  auto plain = CaseDocument::from_string("[sph]\nspacing_m = 1e-3\n", "d.toml");
  const SphOptions defaults = read_options(plain);
  EXPECT_EQ(defaults.free_surface.min_density_ratio, 0.0);  // off
  // rho* < 1 x rho_0 would put every particle of a lattice at rest on the free surface.
  auto one = CaseDocument::from_string(
      "[sph]\nspacing_m = 1e-3\n[sph.free_surface]\nmin_density_ratio = 1.0\n", "e.toml");
  EXPECT_THROW(read_options(one), CaseError);
}

TEST(SphOptions, RejectsMissingSpacingBadChoiceAndThinWalls) {
  auto missing = CaseDocument::from_string("[sph]\nh_over_dx = 1.3\n", "a.toml");
  EXPECT_THROW(read_options(missing), CaseError);
  auto choice = CaseDocument::from_string(
      "[sph]\nspacing_m = 1e-3\n[sph.predictor]\nscheme = \"implicit\"\n", "b.toml");
  EXPECT_THROW(read_options(choice), CaseError);
  // 2 layers cover 2 dx < 2h = 2.6 dx: the kernel support would stick out of the wall.
  auto thin =
      CaseDocument::from_string("[sph]\nspacing_m = 1e-3\n[sph.walls]\nlayers = 2\n", "c.toml");
  EXPECT_THROW(read_options(thin), CaseError);
}

// An old case file's flat key is refused with a message naming the file, the key and its new
// place.
TEST(SphOptions, AnOldFlatKeyNamesWhereItMoved) {
  const std::pair<const char*, const char*> moved[] = {
      {"ppe_source = \"mixed\"", "sph.ppe.source"},
      {"shifting = false", "sph.shifting.enabled"},
      {"predictor = \"explicit\"", "sph.predictor.scheme"},
      {"closed_channel = true", "case.end_wall_m"},
      {"profile_interval_s = 0.0", "sph.profiles.interval_s"}};
  for (const auto& [line, place] : moved) {
    auto document = CaseDocument::from_string(
        std::string("[sph]\nspacing_m = 1e-3\n") + line + "\n", "old.toml");
    try {
      read_options(document);
      ADD_FAILURE() << line << " was accepted";
    } catch (const CaseError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("old.toml"), std::string::npos) << message;
      EXPECT_NE(message.find(std::string("sph.") +
                             std::string(line).substr(0, std::string(line).find(' '))),
                std::string::npos)
          << message;
      EXPECT_NE(message.find(place), std::string::npos) << message;
    }
  }
}
