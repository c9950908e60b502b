// tools/plot_damage.py on a small synthetic run folder (series.csv, damage/removals.csv and
// summary.json in the formats of the damage engine and damage/crack_analysis): it draws a PNG for
// either abscissa, and a folder without series.csv gives exit code 2 and a message naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;

const std::string kPython = COBEAM_PYTHON;
const std::string kPlot = kPython + " " + COBEAM_SOURCE_DIR + "/tools/plot_damage.py ";

bool has_matplotlib() { return shell(kPython + " -c 'import numpy, matplotlib'").exit_code == 0; }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_plot_damage" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A ramp to 100 K in 20 rows. Damage starts at row 8; interface_springs_broken stays zero (not drawn)
// and interface_dissipation_J is absent (an optional column).
void write_run(const fs::path& dir) {
  std::ofstream series(dir / "series.csv");
  series << "step,time_s,temperature_change_K,elastic_energy_J,kinetic_energy_J,thermal_work_J,damping_dissipation_J,"
            "removal_energy_J,breakage_energy_J,removed_particles,broken_bonds,interface_springs_damaged,"
            "interface_springs_broken,macro_strain_x\n";
  for (int i = 0; i < 20; ++i) {
    const double t = 5 * i, damage = std::max(0, i - 8);
    series << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},0,{}\n", 100 * i, 1e-5 * i, t, 1e-3 * t * t, 1e-6 * t,
                          2e-3 * t * t, 1e-4 * t, 1e-5 * damage, 2e-5 * damage, 3 * damage, 7 * damage, 2 * damage,
                          2.25e-5 * t);
  }
  fs::create_directories(dir / "damage");
  std::ofstream removals(dir / "damage" / "removals.csv");
  removals << "step,time_s,temperature_change_K,particle,phase,orphan,x_m,y_m,z_m,stress_Pa,radial_distance_m,"
              "interface_distance_diameters,polar_angle_rad,branch\n";
  for (int k = 0; k < 12; ++k) {
    const double r = 0.011 + 0.001 * (k / 3), theta = 2.0944 * (k % 3), t = 45 + 5 * (k / 3);
    removals << fmt::format("{},{},{},{},{},{},0.05,{},{},4e7,{},{},{},{}\n", 900 + 100 * (k / 3), 9e-5, t, 100 + k,
                            k == 11 ? 1 : 0, k == 10 ? 1 : 0, 0.05 + r * std::cos(theta), 0.05 + r * std::sin(theta), r,
                            (r - 0.01) / 0.001, theta > 3.1416 ? theta - 6.2832 : theta, k >= 6 ? k % 3 : -1);
  }
  std::ofstream(dir / "summary.json")
      << R"({"version": "0.1.0", "damage": {"crack_analysis": {"interface_radius": 0.01, "options": {"matrix_phase": 0}}}})"
      << "\n";
}

TEST(PlotDamage, DrawsCountsEnergiesAndRemovals) {
  if (!has_matplotlib()) GTEST_SKIP() << kPython << " lacks numpy/matplotlib";
  const fs::path dir = fresh_dir("run");
  write_run(dir);
  auto r = shell(kPlot + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "damage.png")) << r.output;
  EXPECT_GT(fs::file_size(dir / "damage.png"), 1000u);

  const fs::path out = dir / "by_temperature.png";
  r = shell(kPlot + dir.string() + " --x temperature --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out)) << r.output;
  EXPECT_GT(fs::file_size(out), 1000u);

  // Without removals or summary: the two series panels only.
  fs::remove_all(dir / "damage");
  fs::remove(dir / "summary.json");
  fs::remove(dir / "damage.png");
  r = shell(kPlot + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::file_size(dir / "damage.png"), 1000u);
}

TEST(PlotDamage, MissingSeriesIsExitCodeTwo) {
  if (!has_matplotlib()) GTEST_SKIP() << kPython << " lacks numpy/matplotlib";
  const fs::path dir = fresh_dir("no_series");
  const auto r = shell(kPlot + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "series.csv").string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "damage.png"));
}

}  // namespace
