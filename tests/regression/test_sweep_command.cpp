// `cobeam sweep` end to end on a small examples/01_silica_cte (the CTE follows the swept bond CTE,
// sweep.csv matches each run's summary.json, tools/plot_sweep.py draws it, a bad value stops the
// sweep before any run), and the sweep's table mechanics through run_sweep with stand-in runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/sim/sweep.hpp"
#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cobeam_sweep_" + name);
  fs::remove_all(d);
  return d;
}

// sweep.csv as rows of cells (the test's values hold no commas or quotes).
std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

const std::string kExample = std::string(COBEAM_SOURCE_DIR) + "/examples/01_silica_cte/case.toml";
// 600 spheres and a 0.1 ms ramp held to 0.4 ms: about 2 s a run on 2 cores.
const std::string kSmall =
    " --set packing.ls.particles=600 --set dynamics.duration=4e-4 --set temperature.ramp_time=1e-4 --quiet";

TEST(SweepCommand, HomogeneousCteFollowsTheSweptBondCte) {
  const fs::path out = fresh_dir("silica");
  const auto r = shell(std::string(COBEAM_BINARY) + " sweep " + kExample +
                       " --param materials.silica.cte --values 1e-5,2e-5 --out " + out.string() + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u) << "header and two rows";
  const auto& header = rows[0];
  ASSERT_GE(header.size(), 13u);
  EXPECT_EQ(header[0], "index");
  EXPECT_EQ(header[1], "value");
  EXPECT_EQ(header.back(), "run_dir");
  const std::vector<double> values{1e-5, 2e-5};
  std::vector<double> ratio_x;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), header.size()) << "row " << k + 1;
    EXPECT_EQ(row[0], std::to_string(k + 1));
    EXPECT_EQ(row[column(header, "run_dir")], k == 0 ? "run_1_1e-5" : "run_2_2e-5");
    // A homogeneous sample expands like its bonds (docs/theory/thermal_expansion.md), so CTE /
    // bond CTE = 1. This short run is not fully relaxed: measured 0.9973 (x), 0.9983 (y),
    // 0.9984 (z) for both values; 1 % allows for that transient, as the example's own test does.
    for (const char* axis : {"x", "y", "z"}) {
      const double cte = std::stod(row[column(header, std::string("cte_") + axis + "_per_K")]);
      EXPECT_NEAR(cte / values[k], 1.0, 0.01) << axis << " at " << values[k];
      if (std::string(axis) == "x") ratio_x.push_back(cte / values[k]);
    }
    // Every numeric cell is the value at its pointer in that run's summary.json (empty if absent).
    std::ifstream in(out / row[column(header, "run_dir")] / "summary.json");
    ASSERT_TRUE(in) << "no summary.json for run " << k + 1;
    const json summary = json::parse(in);
    std::ifstream record_in(out / "sweep.json");
    const json record = json::parse(record_in);
    for (const auto& c : record["columns"]) {
      const std::string cell = row[column(header, c["name"].get<std::string>())];
      const json::json_pointer p(c["pointer"].get<std::string>());
      if (!summary.contains(p)) {
        EXPECT_EQ(cell, "") << c["name"];
      } else {
        const double want = summary.at(p).get<double>();
        EXPECT_NEAR(std::stod(cell), want, 1e-9 * std::abs(want)) << c["name"];  // 10 digits written
      }
    }
  }
  // The response is linear in the bond CTE: the same run with twice the CTE gives twice the CTE.
  // Measured relative difference 2e-6; 2e-4 is the order of the thermal strain (alpha dT), which
  // bounds the beams' geometric nonlinearity.
  EXPECT_NEAR(ratio_x[1] / ratio_x[0], 1.0, 2e-4);

  std::ifstream record_in(out / "sweep.json");
  const json record = json::parse(record_in);
  EXPECT_EQ(record["param"], "materials.silica.cte");
  EXPECT_EQ(record["values"], json({"1e-5", "2e-5"}));
  EXPECT_EQ(record["completed"], 2);
  ASSERT_EQ(record["runs"].size(), 2u);
  EXPECT_TRUE(fs::exists(out / record["runs"][1]["summary"].get<std::string>()));

  const auto py = shell(std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR + "/tools/plot_sweep.py " + out.string());
  EXPECT_EQ(py.exit_code, 0) << py.output;
  EXPECT_TRUE(fs::exists(out / "sweep.png")) << py.output;
  EXPECT_GT(fs::file_size(out / "sweep.png"), 1000u);
}

TEST(SweepCommand, BadValueExitsWithCode2BeforeAnyRun) {
  const fs::path out = fresh_dir("bad");
  const auto r = shell(std::string(COBEAM_BINARY) + " sweep " + kExample +
                       " --param materials.silica.cte --values 1e-5,abc --out " + out.string() + kSmall);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'abc'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("materials.silica.cte"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written before every value is valid";
}

TEST(SweepCommand, PlotSweepNamesAMissingOrMalformedTable) {
  const fs::path dir = fresh_dir("plot_errors");
  fs::create_directories(dir);
  const std::string plot = std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR + "/tools/plot_sweep.py ";
  auto r = shell(plot + dir.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("sweep.csv"), std::string::npos) << r.output;
  std::ofstream(dir / "sweep.csv") << "index,value,cte_x_per_K,run_dir\n1,1e-5,1e-5,run_1\n2,2e-5,oops,run_2\n";
  r = shell(plot + dir.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("sweep.csv:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("oops"), std::string::npos) << r.output;
}

// Example 03's committed table with its FE cross-check drawn beside it; a FE table without the
// expected columns is named.
TEST(SweepCommand, PlotSweepDrawsTheFeCrossCheck) {
  const fs::path dir = fresh_dir("plot_fem");
  fs::create_directories(dir);
  const fs::path example = fs::path(COBEAM_SOURCE_DIR) / "examples" / "03_composite_cte_sweep";
  fs::copy_file(example / "sweep_100k.csv", dir / "sweep.csv");
  const std::string plot = std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR + "/tools/plot_sweep.py " +
                           dir.string() + " --fem ";
  auto r = shell(plot + (example / "fem_sweep.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::exists(dir / "sweep.png") ? fs::file_size(dir / "sweep.png") : 0u, 1000u) << r.output;
  std::ofstream(dir / "bad_fem.csv") << "contrast,axial\n1,1\n";
  r = shell(plot + (dir / "bad_fem.csv").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("fem_axial_relative"), std::string::npos) << r.output;
}

TEST(SweepValues, SplitAtTopLevelCommasOnly) {
  using cobeam::split_sweep_values;
  EXPECT_EQ(split_sweep_values("1e-5, 2e-5"), (std::vector<std::string>{"1e-5", "2e-5"}));
  EXPECT_EQ(split_sweep_values("[1, 2],\"a,b\",3"), (std::vector<std::string>{"[1, 2]", "\"a,b\"", "3"}));
  EXPECT_THROW(split_sweep_values("1,,2"), cobeam::UserError);
  EXPECT_THROW(split_sweep_values(""), cobeam::UserError);
  EXPECT_THROW(split_sweep_values("[1,2"), cobeam::UserError);
}

TEST(SweepValues, RunFoldersAreSafeAndSortable) {
  using cobeam::sweep_run_folder;
  EXPECT_EQ(sweep_run_folder(3, 13, "1e-5"), "run_03_1e-5");
  EXPECT_EQ(sweep_run_folder(1, 2, "../x y"), "run_1_.._x_y");
  EXPECT_EQ(sweep_run_folder(1, 2, "\"lattice\""), "run_1__lattice_");
  EXPECT_EQ(sweep_run_folder(10, 100, ".."), "run_010___");
}

// The sweep's progress lines are noise here; the level is restored for the tests that follow.
struct QuietLog {
  cobeam::log::Level before = cobeam::log::level();
  QuietLog() { cobeam::log::set_level(cobeam::log::Level::quiet); }
  ~QuietLog() { cobeam::log::set_level(before); }
};

// Stand-in runs: the table mechanics without simulating.
struct FakeRuns {
  int runs = 0;
  int fail_at = -1;  // 0-based run that throws
  cobeam::SweepHooks hooks() {
    cobeam::SweepHooks h;
    h.validate = [](const std::vector<std::string>& o) {
      if (o.back().ends_with("=bad")) throw cobeam::UserError("not a number");
    };
    h.run = [this](const std::vector<std::string>& o, const fs::path& dir) {
      if (runs++ == fail_at) throw cobeam::UserError("time step too large");
      fs::create_directories(dir);
      const double v = std::stod(o.back().substr(o.back().find('=') + 1));
      json s = {{"cte", {{"x", v}, {"y", 2 * v}}}, {"steps", 7}, {"wall_seconds", 0.5}};
      // Only the first run has analytic.b.c: the header, fixed by the first run, keeps it.
      s["analytic"] = {{"contrast", v}, {"flag", true}};
      if (runs == 1) s["analytic"]["b"] = {{"c", 3.5}};
      return s;
    };
    return h;
  }
};

TEST(SweepTable, ColumnsFixedByTheFirstRunAndEmptyCellsForAbsentKeys) {
  const QuietLog quiet;
  const fs::path out = fresh_dir("table");
  FakeRuns fake;
  const json record = cobeam::run_sweep({"case.toml", "k", {"1", "2"}, {"a.b=1"}, out, "1/K"}, fake.hooks());
  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  const auto& h = rows[0];
  EXPECT_EQ(h, (std::vector<std::string>{"index", "value", "cte_x_per_K", "cte_y_per_K", "cte_z_per_K",
                                         "cte_axial_per_K", "cte_transverse_per_K", "cte_axial_relative",
                                         "cte_transverse_relative", "analytic.b.c", "analytic.contrast", "wall_time_s",
                                         "steps", "contrast", "run_dir"}));
  EXPECT_EQ(rows[1][column(h, "cte_y_per_K")], "2");
  EXPECT_EQ(rows[1][column(h, "cte_z_per_K")], "");
  EXPECT_EQ(rows[1][column(h, "analytic.b.c")], "3.5");
  EXPECT_EQ(rows[2][column(h, "analytic.b.c")], "");
  EXPECT_EQ(rows[2][column(h, "contrast")], "2");
  EXPECT_EQ(rows[2][column(h, "steps")], "7");
  EXPECT_EQ(record["runs"][1]["results"]["cte_x_per_K"], 2.0);
  EXPECT_TRUE(record["runs"][1]["results"]["cte_z_per_K"].is_null());
  EXPECT_EQ(record["param_unit"], "1/K");
}

TEST(SweepTable, AFailedRunStopsTheSweepAndKeepsTheFinishedRows) {
  const QuietLog quiet;
  const fs::path out = fresh_dir("stopped");
  FakeRuns fake;
  fake.fail_at = 1;
  try {
    cobeam::run_sweep({"case.toml", "k", {"1", "2", "3"}, {}, out, ""}, fake.hooks());
    FAIL() << "the second run failed; run_sweep must throw";
  } catch (const cobeam::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep run 2/3 (k = 2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time step too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_csv(out / "sweep.csv").size(), 2u) << "header and the first run";
  std::ifstream in(out / "sweep.json");
  EXPECT_EQ(json::parse(in)["completed"], 1);
}

TEST(SweepTable, EveryBadValueIsReportedBeforeAnything) {
  const QuietLog quiet;
  const fs::path out = fresh_dir("validate");
  FakeRuns fake;
  try {
    cobeam::run_sweep({"case.toml", "k", {"bad", "1", "bad"}, {}, out, ""}, fake.hooks());
    FAIL() << "two values are invalid";
  } catch (const cobeam::UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 of 3 values invalid"), std::string::npos) << m;
    EXPECT_NE(m.find("value 1 of 3, 'bad'"), std::string::npos) << m;
    EXPECT_NE(m.find("value 3 of 3, 'bad'"), std::string::npos) << m;
  }
  EXPECT_EQ(fake.runs, 0);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
