#pragma once
// `cobeam sweep`: one case run once per value of one key, each into its own run folder, and the
// results gathered in sweep.csv (a row per finished run, flushed at once) and sweep.json. This file
// owns the loop, the folder names and the table; how one run is read and simulated is passed in by
// the caller (app/cobeam.cpp), so the sweep never reaches into the simulation.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace cobeam {

struct SweepSettings {
  std::string case_file;               // recorded in sweep.json
  std::string param;                   // the case key swept, e.g. materials.silica.cte
  std::vector<std::string> values;     // TOML values as given on the command line
  std::vector<std::string> overrides;  // the user's --set, applied before param=value
  std::filesystem::path out_dir;       // holds sweep.csv, sweep.json and the run folders
  std::string param_unit;              // the key's SI unit from the schema ("" for none): labels figures
};

struct SweepHooks {
  /// Reads and validates the case with these overrides; throws UserError when it is invalid.
  std::function<void(const std::vector<std::string>& overrides)> validate;
  /// Runs the case with these overrides into the folder; returns what summary.json holds.
  std::function<nlohmann::json(const std::vector<std::string>& overrides, const std::filesystem::path& run_dir)> run;
};

/// Splits "v1,v2,..." at the commas that are not inside brackets, braces or quotes (so an array
/// value such as [1,2] stays whole), trimming blanks. Throws UserError for an empty list or item.
std::vector<std::string> split_sweep_values(std::string_view list);

/// "run_<index>_<value>", the index 1-based and zero-padded to the width of `count`, the value with
/// every character outside [A-Za-z0-9.+-] replaced by '_' so it is a safe folder name.
std::string sweep_run_folder(std::size_t index, std::size_t count, std::string_view value);

/// One numeric column of sweep.csv: its name (with its unit, as in series.csv) and the JSON
/// pointer into the run's summary.json it is read from.
struct SweepColumn {
  std::string name;
  std::string pointer;
};

/// The numeric columns, between `index, value` and `run_dir`: the CTEs, every number under
/// /analytic of this (the first) summary as analytic.<path joined by '.'>, the wall time, the steps
/// and the contrast.
std::vector<SweepColumn> sweep_columns(const nlohmann::json& first_summary);

/// The value of each column in a summary; null where the summary does not have it.
std::vector<nlohmann::json> sweep_results(const nlohmann::json& summary, const std::vector<SweepColumn>& columns);

/// Validates every value first (all failures reported in one UserError naming each value, before
/// anything is written), then runs them in order. Returns what sweep.json holds. A run that fails
/// stops the sweep with an error naming the run; the finished rows stay in sweep.csv.
nlohmann::json run_sweep(const SweepSettings& settings, const SweepHooks& hooks);

}  // namespace cobeam
