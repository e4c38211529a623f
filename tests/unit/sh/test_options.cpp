// Unit tests of options.hpp: reading [savage_hutter] strictly.

#include <gtest/gtest.h>

#include "runout/common/case_document.hpp"
#include "runout/sh/options.hpp"

namespace runout::sh {
namespace {

TEST(ShOptions, CellsAreRequiredAndDefaultsFilledIn) {
  auto document = common::CaseDocument::from_string("[savage_hutter]\ncells = 250\n", "test.toml");
  const ShOptions options = read_options(document);
  EXPECT_EQ(options.cells, 250);
  EXPECT_EQ(options.flux, FluxKind::hll);
  EXPECT_EQ(options.integrator, IntegratorKind::arkode_erk_stage_prox);
  EXPECT_EQ(options.earth_pressure, EarthPressureChoice::unity);
  EXPECT_DOUBLE_EQ(options.cfl, 0.4);
  document.reject_unknown_keys();
  const std::string effective = document.effective_text();
  EXPECT_NE(effective.find("integrator"), std::string::npos);
  EXPECT_NE(effective.find("cfl"), std::string::npos);

  auto missing = common::CaseDocument::from_string("[savage_hutter]\nflux = \"hll\"\n", "m.toml");
  EXPECT_THROW(read_options(missing), common::CaseError);
}

TEST(ShOptions, RangesAndChoicesAreChecked) {
  auto few = common::CaseDocument::from_string("[savage_hutter]\ncells = 9\n", "a.toml");
  EXPECT_THROW(read_options(few), common::CaseError);
  auto bad_flux =
      common::CaseDocument::from_string("[savage_hutter]\ncells = 20\nflux = \"roe\"\n", "b.toml");
  EXPECT_THROW(read_options(bad_flux), common::CaseError);
  auto bad_cfl =
      common::CaseDocument::from_string("[savage_hutter]\ncells = 20\ncfl = 1.5\n", "c.toml");
  EXPECT_THROW(read_options(bad_cfl), common::CaseError);
  auto choices = common::CaseDocument::from_string(
      "[savage_hutter]\ncells = 20\nflux = \"rusanov\"\nintegrator = \"arkode_erk_lie_prox\"\n"
      "earth_pressure = \"savage_hutter\"\non_domain_exit = \"stop\"\n",
      "d.toml");
  const ShOptions options = read_options(choices);
  EXPECT_EQ(options.flux, FluxKind::rusanov);
  EXPECT_EQ(options.integrator, IntegratorKind::arkode_erk_lie_prox);
  EXPECT_EQ(options.earth_pressure, EarthPressureChoice::savage_hutter);
  EXPECT_EQ(options.on_domain_exit, DomainExitPolicy::stop);

  auto imex = common::CaseDocument::from_string(
      "[savage_hutter]\ncells = 20\nintegrator = \"arkode_imex_regularised\"\nimex_rtol = 1e-5\n"
      "friction_velocity_scale_m_s = 1e-4\nfriction_evaluation = \"stage_end\"\n"
      "stop_within_step = false\n",
      "e.toml");
  const ShOptions imex_options = read_options(imex);
  imex.reject_unknown_keys();
  EXPECT_EQ(imex_options.integrator, IntegratorKind::arkode_imex_regularised);
  EXPECT_DOUBLE_EQ(imex_options.imex_rtol, 1e-5);
  EXPECT_DOUBLE_EQ(imex_options.friction_velocity_scale, 1e-4);
  EXPECT_EQ(imex_options.friction_evaluation, FrictionEvaluation::stage_end);
  EXPECT_FALSE(imex_options.stop_within_step);
}

}  // namespace
}  // namespace runout::sh
