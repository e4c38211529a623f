#pragma once
// The incompressible SPH model (Liang & He 2014) of a column collapse: entry point of the driver.

#include <string>

#include "runout/common/case_spec.hpp"
#include "runout/common/rheology/material.hpp"
#include "runout/common/run_control.hpp"
#include "runout/common/run_record.hpp"
#include "runout/sph/options.hpp"

namespace runout::sph {

common::RunRecord simulate(const common::CaseSpec& spec, const SphOptions& options,
                           common::rheology::RheologyKind rheology,
                           const common::RunControl& control);

std::string enabled_features(const common::CaseSpec& spec, const SphOptions& options,
                             common::rheology::RheologyKind rheology);

}  // namespace runout::sph
