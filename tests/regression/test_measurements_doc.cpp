// docs/theory/measurements.md names every summary.json key and series.csv column that runs write
// (tools/check_measurements_doc.py): small runs of the damage examples (springs and the ledger
// with a slice; RDEF removals) and of the composite by the static solver, whose outputs between
// them have every group of keys. Fails when a key or column is added without its line there.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;

TEST(MeasurementsDoc, NamesEveryKeyAndColumn) {
  const std::string src = COBEAM_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / "cobeam_measurements_doc";
  fs::remove_all(dir);
  const std::string small = " --quiet --set packing.ls.particles=1500";
  const std::string runs[][2] = {
      {"06_cooling_debonding",
       " --set dynamics.steps=600 --set temperature.ramp_per_step=0.1 --set 'output.slice.normal=\"x\"'"},
      {"05_heating_cracks", " --set dynamics.steps=600 --set temperature.ramp_per_step=0.2"},
      {"04_composite_stress", " --set 'solver=\"static\"'"}};
  std::string folders;
  for (const auto& [example, sets] : runs) {
    const fs::path out = dir / example;
    const auto r = shell(fmt::format("{} run {}/examples/{}/case.toml --out {}{}{}", COBEAM_BINARY, src, example,
                                     out.string(), small, sets));
    ASSERT_EQ(r.exit_code, 0) << example << "\n" << r.output;
    folders += fmt::format(" {}", out.string());
  }
  const auto check = shell(fmt::format("{} {}/tools/check_measurements_doc.py {}/docs/theory/measurements.md{}",
                                       COBEAM_PYTHON, src, src, folders));
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
