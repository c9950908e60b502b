#pragma once
// A damage run's results at its end: the counts and first events, the crack analysis about the
// fibre axis, and the files of the run folder's damage/ (removals.csv, crack_analysis.json and,
// with interface springs, interface_springs.csv).
#include <filesystem>

#include "cobeam/damage/damage_process.hpp"
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

DamageResult finish_damage(const DamageProcess& damage, const Model& model, const RunSettings& settings,
                           const std::filesystem::path& out);

}  // namespace cobeam
