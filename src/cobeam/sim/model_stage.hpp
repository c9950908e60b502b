#pragma once
// The run's first stage: the packing, the bonded model built from it, the phases' report and,
// with [damage.interface], the interface springs. Logs what it built.
#include <optional>
#include <vector>

#include "cobeam/damage/interface_setup.hpp"
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

struct RunModel {
  Packing packing;
  ModelBuildOptions build;
  Model model;
  BondingStats stats;
  std::vector<PhaseResult> phases;
  std::optional<InterfaceSetupReport> interface;  // with [damage.interface]
};

/// Throws UserError when no bond is made.
RunModel build_run_model(const RunSettings& settings);

}  // namespace cobeam
