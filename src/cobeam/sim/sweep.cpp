#include "cobeam/sim/sweep.hpp"

#include <chrono>
#include <fstream>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// The fixed columns before the analytic ones, and after them.
const std::vector<SweepColumn>& leading_columns() {
  static const std::vector<SweepColumn> columns{
      {"cte_x_per_K", "/cte/x"},
      {"cte_y_per_K", "/cte/y"},
      {"cte_z_per_K", "/cte/z"},
      {"cte_axial_per_K", "/cte_axial"},
      {"cte_transverse_per_K", "/cte_transverse"},
      {"cte_axial_relative", "/cte_axial_relative"},
      {"cte_transverse_relative", "/cte_transverse_relative"},
  };
  return columns;
}

const std::vector<SweepColumn>& trailing_columns() {
  static const std::vector<SweepColumn> columns{
      {"wall_time_s", "/wall_seconds"},
      {"steps", "/steps"},
      {"contrast", "/analytic/contrast"},
  };
  return columns;
}

// RFC 6901: '~' and '/' inside a key are escaped.
std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

void collect_numbers(const json& node, const std::string& name, const std::string& pointer,
                     std::vector<SweepColumn>& out) {
  if (node.is_number()) {
    out.push_back({name, pointer});
  } else if (node.is_object()) {
    for (const auto& [key, child] : node.items())
      collect_numbers(child, name + "." + key, pointer + "/" + pointer_token(key), out);
  } else if (node.is_array()) {
    for (std::size_t k = 0; k < node.size(); ++k)
      collect_numbers(node[k], fmt::format("{}.{}", name, k), fmt::format("{}/{}", pointer, k), out);
  }
}

// A CSV cell: numbers as in series.csv (10 significant digits), null as an empty cell.
std::string number_cell(const json& v) {
  if (v.is_null()) return {};
  if (v.is_number_integer()) return v.dump();
  return fmt::format("{:.10g}", v.get<double>());
}

// Text cells are quoted when they would otherwise break the row (a value such as [1,2]).
std::string text_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos && trim(s) == s) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string seconds_text(double s) {
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

// sweep.csv, opened when the first run has fixed the columns; every row is flushed.
class SweepTable {
 public:
  SweepTable(const fs::path& path, const std::vector<SweepColumn>& columns) : path_(path), out_(path) {
    if (!out_) throw UserError(fmt::format("cannot write '{}'", path.string()));
    out_ << "index,value";
    for (const SweepColumn& c : columns) out_ << ',' << c.name;
    out_ << ",run_dir\n";
    out_.flush();
  }

  void row(std::size_t index, const std::string& value, const std::vector<json>& results, const std::string& run_dir) {
    out_ << index << ',' << text_cell(value);
    for (const json& v : results) out_ << ',' << number_cell(v);
    out_ << ',' << text_cell(run_dir) << '\n';
    out_.flush();
    if (!out_) throw UserError(fmt::format("error while writing '{}'", path_.string()));
  }

 private:
  fs::path path_;
  std::ofstream out_;
};

std::string with_value(const std::string& param, const std::string& value) { return param + "=" + value; }

void check_settings(const SweepSettings& s) {
  if (trim(s.param).empty()) throw UserError("sweep: --param is empty");
  if (s.param.find('=') != std::string::npos)
    throw UserError(
        fmt::format("sweep: --param '{}' must be a key path only (the values come from --values)", s.param));
  if (s.values.empty()) throw UserError("sweep: --values is empty");
}

// Every value is read and validated before the first run, so a typo in the last value does not
// surface hours into a sweep. All failures are reported together.
void validate_values(const SweepSettings& s, const SweepHooks& hooks) {
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    std::vector<std::string> overrides = s.overrides;
    overrides.push_back(with_value(s.param, s.values[k]));
    try {
      hooks.validate(overrides);
    } catch (const UserError& e) {
      problems.push_back(fmt::format("value {} of {}, '{}' (--set {}): {}", k + 1, s.values.size(), s.values[k],
                                     overrides.back(), e.what()));
    }
  }
  if (problems.empty()) return;
  std::string message =
      fmt::format("sweep of {}: {} of {} values invalid, nothing was run", s.param, problems.size(), s.values.size());
  for (const std::string& p : problems) message += "\n" + p;
  throw UserError(message);
}

void remove_stale(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
  if (ec) throw UserError(fmt::format("cannot remove the earlier '{}': {}", path.string(), ec.message()));
}

}  // namespace

std::vector<std::string> split_sweep_values(std::string_view list) {
  std::vector<std::string> values;
  int depth = 0;
  char quote = 0;
  std::size_t start = 0;
  auto take = [&](std::size_t end) {
    const std::string_view item = trim(list.substr(start, end - start));
    if (item.empty()) throw UserError(fmt::format("sweep: empty value in --values '{}'", list));
    values.emplace_back(item);
    start = end + 1;
  };
  for (std::size_t k = 0; k < list.size(); ++k) {
    const char c = list[k];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      take(k);
    }
  }
  if (quote || depth != 0) throw UserError(fmt::format("sweep: unbalanced quotes or brackets in --values '{}'", list));
  take(list.size());
  return values;
}

std::string sweep_run_folder(std::size_t index, std::size_t count, std::string_view value) {
  const std::size_t width = fmt::format("{}", count).size();
  std::string safe;
  for (char c : value) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-';
    safe += keep ? c : '_';
  }
  // "." and ".." alone would name the parent folders.
  if (safe.find_first_not_of('.') == std::string::npos) safe = std::string(safe.size(), '_');
  return fmt::format("run_{:0{}}_{}", index, width, safe);
}

std::vector<SweepColumn> sweep_columns(const json& first_summary) {
  std::vector<SweepColumn> columns = leading_columns();
  if (first_summary.contains("analytic")) collect_numbers(first_summary["analytic"], "analytic", "/analytic", columns);
  for (const SweepColumn& c : trailing_columns()) columns.push_back(c);
  return columns;
}

std::vector<json> sweep_results(const json& summary, const std::vector<SweepColumn>& columns) {
  std::vector<json> values;
  values.reserve(columns.size());
  for (const SweepColumn& c : columns) {
    const json::json_pointer p(c.pointer);
    values.push_back(summary.contains(p) && summary.at(p).is_number() ? summary.at(p) : json());
  }
  return values;
}

json run_sweep(const SweepSettings& s, const SweepHooks& hooks) {
  check_settings(s);
  for (const std::string& o : s.overrides)
    if (trim(std::string_view(o).substr(0, o.find('='))) == s.param)
      log::warn("sweep: --set {} is replaced by each swept value of {}", o, s.param);
  validate_values(s, hooks);

  std::error_code ec;
  fs::create_directories(s.out_dir, ec);
  if (ec) throw UserError(fmt::format("cannot create output folder '{}': {}", s.out_dir.string(), ec.message()));
  // A stale table from an earlier sweep in the same folder must not pass for this one's.
  remove_stale(s.out_dir / "sweep.csv");
  remove_stale(s.out_dir / "sweep.json");

  const std::size_t n = s.values.size();
  json record;
  record["version"] = COBEAM_VERSION;
  record["case"] = s.case_file;
  record["param"] = s.param;
  record["param_unit"] = s.param_unit;
  record["values"] = s.values;
  record["overrides"] = s.overrides;
  record["total"] = n;
  record["completed"] = 0;
  record["runs"] = json::array();

  std::vector<SweepColumn> columns;
  std::optional<SweepTable> table;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  for (std::size_t k = 0; k < n; ++k) {
    const std::string& value = s.values[k];
    const std::string folder = sweep_run_folder(k + 1, n, value);
    const fs::path run_dir = s.out_dir / folder;
    const double before = elapsed();
    const std::string eta =
        k == 0 ? std::string("-") : seconds_text(before / static_cast<double>(k) * static_cast<double>(n - k));
    log::info("sweep: run {}/{}, {} = {} (elapsed {}, ETA {}) -> {}", k + 1, n, s.param, value, seconds_text(before),
              eta, run_dir.string());
    // summary.json marks a finished run: one left from an earlier sweep must go first.
    remove_stale(run_dir / "summary.json");

    std::vector<std::string> overrides = s.overrides;
    overrides.push_back(with_value(s.param, value));
    json summary;
    const std::string context =
        fmt::format("sweep run {}/{} ({} = {}) failed; {} kept the {} run{} before it", k + 1, n, s.param, value,
                    (s.out_dir / "sweep.csv").string(), k, k == 1 ? "" : "s");
    try {
      summary = hooks.run(overrides, run_dir);
    } catch (const UserError& e) {
      throw UserError(context + ": " + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error(context + ": " + e.what());
    }

    if (k == 0) {
      columns = sweep_columns(summary);
      record["columns"] = json::array();
      for (const SweepColumn& c : columns) record["columns"].push_back({{"name", c.name}, {"pointer", c.pointer}});
      table.emplace(s.out_dir / "sweep.csv", columns);
    } else if (summary.contains("analytic")) {
      // The header is fixed by the first run; say so rather than drop numbers silently.
      for (const SweepColumn& c : sweep_columns(summary)) {
        bool known = false;
        for (const SweepColumn& d : columns) known = known || d.pointer == c.pointer;
        if (!known)
          log::warn("sweep: run {} has {} that the first run did not have; it is not in sweep.csv", k + 1, c.name);
      }
    }
    const std::vector<json> results = sweep_results(summary, columns);
    table->row(k + 1, value, results, folder);

    json run;
    run["index"] = k + 1;
    run["value"] = value;
    run["run_dir"] = folder;
    run["summary"] = folder + "/summary.json";
    run["wall_seconds"] = elapsed() - before;
    json numbers = json::object();
    for (std::size_t c = 0; c < columns.size(); ++c) numbers[columns[c].name] = results[c];
    run["results"] = numbers;
    record["runs"].push_back(run);
    record["completed"] = k + 1;
    write_json_atomically(s.out_dir / "sweep.json", record);
  }
  log::info("sweep: {} runs of {} in {}", n, s.param, seconds_text(elapsed()));
  return record;
}

}  // namespace cobeam
