// Small versions of the examples against their stored outputs (tests/regression/golden/): the
// series, the damage CSV files and summary.json less its machine-dependent values. They pin the
// engine's behaviour while its code is reorganised.
//
// Tolerance: 1e-9 relative (series and CSV columns: of the column's largest magnitude). The
// files were written by this code on the machine and kernel version that run CI, where a refactor
// that keeps the arithmetic reproduces them to the bit; the CSV files print 10 significant digits,
// so 1e-9 admits a change of the last printed digit and nothing the physics could produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"
#include "support/volatile_keys.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kGolden = fs::path(COBEAM_SOURCE_DIR) / "tests" / "regression" / "golden";
constexpr double kTolerance = 1e-9;

struct GoldenCase {
  std::string name, case_file;
  std::vector<std::string> overrides;
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<GoldenCase> read_cases() {
  std::vector<GoldenCase> cases;
  std::ifstream in(kGolden / "cases.txt");
  for (std::string line; std::getline(in, line);) {
    if (trim(line).empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string name, file, overrides;
    std::getline(fields, name, '|');
    std::getline(fields, file, '|');
    std::getline(fields, overrides);
    GoldenCase c{trim(name), trim(file), {}};
    std::stringstream words(overrides);
    for (std::string w; words >> w;) c.overrides.push_back(w);
    cases.push_back(c);
  }
  return cases;
}

bool close(double value, double golden, double scale) {
  if (std::isnan(golden)) return std::isnan(value);
  return std::abs(value - golden) <= kTolerance * std::max(std::abs(golden), scale);
}

// Every stored value of summary.json, by JSON pointer, is in the run's with the same value.
void compare_summaries(const nlohmann::json& run, const nlohmann::json& golden) {
  const auto patterns = cobeam::test::read_volatile_keys();
  const nlohmann::json flat = run.flatten(), stored = golden.flatten();
  for (const auto& [pointer, expected] : stored.items()) {
    if (cobeam::test::is_volatile(pointer, patterns)) continue;
    ASSERT_TRUE(flat.contains(pointer)) << "summary.json has no " << pointer;
    const nlohmann::json& got = flat[pointer];
    if (expected.is_number() && got.is_number())
      EXPECT_TRUE(close(got.get<double>(), expected.get<double>(), 0.0))
          << pointer << ": " << got.dump() << ", stored " << expected.dump();
    else
      EXPECT_EQ(got, expected) << pointer;
  }
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

Table read_csv(const fs::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return t;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    // An empty cell (a spring that did not break has no break temperature) reads as NaN.
    std::vector<double> row;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string cell = line.substr(start, comma - start);  // to the end when there is no comma
      row.push_back(cell.empty() ? std::nan("") : std::strtod(cell.c_str(), nullptr));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    EXPECT_EQ(row.size(), t.header.size()) << file << ": " << line;
    row.resize(t.header.size(), std::nan(""));
    t.rows.push_back(row);
  }
  return t;
}

// The stored columns, each present in the run's file with the same values row by row.
void compare_csv(const fs::path& run_file, const fs::path& golden_file) {
  ASSERT_TRUE(fs::exists(run_file)) << run_file << " was not written";
  const Table run = read_csv(run_file), golden = read_csv(golden_file);
  ASSERT_EQ(run.rows.size(), golden.rows.size()) << run_file.filename() << ": row count";
  for (std::size_t c = 0; c < golden.header.size(); ++c) {
    const auto it = std::find(run.header.begin(), run.header.end(), golden.header[c]);
    ASSERT_NE(it, run.header.end()) << run_file.filename() << " has no column " << golden.header[c];
    const auto rc = static_cast<std::size_t>(it - run.header.begin());
    double scale = 0;
    for (const auto& row : golden.rows) scale = std::max(scale, std::abs(row[c]));
    int reported = 0;
    for (std::size_t r = 0; r < golden.rows.size() && reported < 3; ++r)
      if (!close(run.rows[r][rc], golden.rows[r][c], scale)) {
        ADD_FAILURE() << run_file.filename() << " row " << r + 1 << ", " << golden.header[c] << ": "
                      << run.rows[r][rc] << ", stored " << golden.rows[r][c];
        ++reported;
      }
  }
}

class GoldenRuns : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenRuns, ReproduceTheStoredOutputs) {
  const GoldenCase& c = GetParam();
  const fs::path out = fs::temp_directory_path() / ("cobeam_golden_" + c.name);
  fs::remove_all(out);
  std::string cmd = std::string(COBEAM_BINARY) + " run " + COBEAM_SOURCE_DIR + "/" + c.case_file + " --out " +
                    out.string() + " --quiet";
  for (const std::string& o : c.overrides) cmd += " --set '" + o + "'";
  const cobeam::test::ShellResult r = cobeam::test::shell(cmd);
  ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
  const fs::path stored = kGolden / c.name;
  compare_csv(out / "series.csv", stored / "series.csv");
  for (const char* f : {"removals.csv", "interface_springs.csv"})
    if (fs::exists(stored / f)) compare_csv(out / "damage" / f, stored / f);
  compare_summaries(nlohmann::json::parse(std::ifstream(out / "summary.json")),
                    nlohmann::json::parse(std::ifstream(stored / "summary.json")));
}

INSTANTIATE_TEST_SUITE_P(Examples, GoldenRuns, ::testing::ValuesIn(read_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& p) { return "Example" + p.param.name; });

}  // namespace
