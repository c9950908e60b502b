#pragma once
// summary.json: the one place that turns a run's typed results into the file's keys.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cobeam/io/run_results.hpp"

namespace cobeam::io {

nlohmann::json summary_json(const RunResults& results);

/// A damage run's crack analysis as damage/crack_analysis.json holds it (and summary.json's
/// damage.crack_analysis).
nlohmann::json crack_record(const DamageResult& damage);

/// Writes summary_json(results) to `path` atomically: if the file exists, the run finished.
void write_summary(const std::filesystem::path& path, const RunResults& results);

}  // namespace cobeam::io
