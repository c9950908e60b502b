#pragma once
// `cobeam calibrate`: builds the case's packing, calibrates every material that states macro
// targets, and writes calibration.json (the packing's hash and statistics, and per material the
// micro parameters found, the check tensile tests, the search history and the reachable nu range).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/io/case_reader.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

/// The packing's hash and statistics (particles, bonds, coordination, packing fraction, mean radius,
/// gap tolerance) as calibration.json and tensile.json record them.
nlohmann::json packing_record(const Packing& packing, Material material, const ModelBuildOptions& build);

nlohmann::json run_calibration(const io::CalibrationSettings& settings, const std::string& out_dir,
                               const nlohmann::json& resolved_case);

/// For materials.NAME.calibration = "auto": the run's materials with the micro parameters of those
/// that ask for it, reused from the calibration file when it was made on this packing with these
/// targets and these nu_mu, otherwise calibrated now (and the file written). `record` says which,
/// for summary.json.
std::vector<Material> resolve_auto_calibration(const RunSettings& settings, const nlohmann::json& resolved_case,
                                               nlohmann::json& record);

}  // namespace cobeam
