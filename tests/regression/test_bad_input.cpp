// Bad input as a new user gives it: each must end in exit code 2 with a message that names the key
// or option and what was expected, before the run folder is touched. Each of these ended
// otherwise before (exit 3 or 0, an overflowed step count, gigabytes allocated, a wrong figure).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;
using cobeam::test::ShellResult;

const std::string kBinary = COBEAM_BINARY;
const std::string kSilica = std::string(COBEAM_SOURCE_DIR) + "/examples/01_silica_cte/case.toml";

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cobeam_bad_input_" + name);
  fs::remove_all(d);
  return d;
}

// `cobeam run` of the small silica case with one more --set: exit 2, the message, no folder.
void expect_refused(const std::string& set, const std::string& message) {
  const fs::path out = fresh("run");
  const ShellResult r = shell(kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                              " --set packing.ls.particles=300 --set '" + set + "'");
  EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << set << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << set << ": the run folder was created";
}

TEST(BadInput, ValuesNoSolidHasAreRefusedByTheSchema) {
  expect_refused("materials.silica.density=1e150", "materials.silica.density: expected a number in [0.01, 1000000]");
  expect_refused("materials.silica.density=1e-100", "materials.silica.density: expected a number in");
  expect_refused("materials.silica.youngs_modulus_micro=1e-200", "youngs_modulus_micro: expected a number in [1, ");
  expect_refused("materials.silica.youngs_modulus_micro=1e200", "youngs_modulus_micro: expected a number in [1, ");
  expect_refused("materials.silica.cte=1e300", "materials.silica.cte: expected a number in [-0.001, 0.001]");
  expect_refused("packing.box=[0.0, 0.0, 0.0, 1e-300, 1e-300, 1e-300]", "packing.box: each edge must be between");
  expect_refused("temperature.ramp_to=1e9", "temperature.ramp_to: expected a number in [-10000, 10000]");
}

TEST(BadInput, AStepCountThatOverflowsIsRefusedBeforeTheFolderIsMade) {
  expect_refused("dynamics.duration=2e13", "more than the 1e+12 a run may plan");
  expect_refused("dynamics.duration=1e300", "more than the 1e+12 a run may plan");
}

TEST(BadInput, ARunTooLargeForTheMachineIsRefusedBeforeItAllocates) {
  // 4 sites^3 ... 400 sites per edge: about 1.8e8 particles, some 250 GiB.
  const fs::path out = fresh("large");
  const ShellResult r = shell(kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                              " --set 'packing.source=\"lattice\"' --set packing.sites_per_edge=400");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a run of that size needs about"), std::string::npos) << r.output;
  const ShellResult fb = shell(kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                               " --set 'packing.source=\"force_biased\"' --set packing.fb.particles=100000000");
  EXPECT_EQ(fb.exit_code, 2) << fb.output;
  EXPECT_NE(fb.output.find("would have about 1e+08 particles"), std::string::npos) << fb.output;
}

TEST(BadInput, AnArrayElementSetOnTheCommandLineIsReportedThere) {
  expect_refused("packing.box.3=nan", "command line --set: packing.box: element 4 of 6: expected a finite number");
}

TEST(BadInput, AHugeNumberIsShownByItsEnds) {
  const std::string huge = "1" + std::string(300, '0');
  const fs::path out = fresh("huge");
  const ShellResult r = shell(kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                              " --set materials.silica.density=" + huge);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("(301 characters; write it with an exponent"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 600u) << r.output;
}

TEST(BadInput, AFailedRerunLeavesTheEarlierResultsAsTheyWere) {
  const fs::path out = fresh("rerun");
  const std::string run = kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                          " --set packing.ls.particles=300";
  ASSERT_EQ(shell(run).exit_code, 0);
  const auto written = fs::last_write_time(out / "summary.json");
  const ShellResult r = shell(run + " --set dynamics.duration=1e300");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), written);
  EXPECT_TRUE(fs::exists(out / "series.csv"));
}

// A packing file with these lines.
fs::path packing_file(const std::string& name, const std::string& text) {
  const fs::path f = fs::temp_directory_path() / ("cobeam_bad_input_" + name + ".txt");
  std::ofstream(f) << text;
  return f;
}

TEST(BadInput, TwoSpheresWithOneCentreAreAnInputError) {
  const fs::path f = packing_file("twins", "# box 0 0 0 1 1 1\n0.5 0.5 0.5 0.1\n0.5 0.5 0.5 0.1\n0.7 0.5 0.5 0.1\n");
  const ShellResult info = shell(kBinary + " info " + f.string());
  EXPECT_EQ(info.exit_code, 2) << info.output;
  EXPECT_NE(info.output.find("particles 0 and 1 of the packing (counted from 0) have the same centre"),
            std::string::npos)
      << info.output;
  const fs::path out = fresh("twins");
  const ShellResult run = shell(kBinary + " run " + kSilica + " --quiet --out " + out.string() +
                                " --set 'packing.source=\"file\"' --set 'packing.file=\"" + f.string() + "\"'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("have the same centre"), std::string::npos) << run.output;
}

TEST(BadInput, ASparsePackingNeedsNoGiantGridAndHasNoBulkFraction) {
  // A 10 m box and two 1 mm spheres: the cell grid once took 3 GB; the bulk fraction was 752.
  const fs::path f = packing_file("sparse", "# box 0 0 0 10 10 10\n0.5 0.5 0.5 0.001\n0.6 0.6 0.6 0.001\n");
  const ShellResult r = shell(kBinary + " info " + f.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);  // the largest resident set of the waited-for processes
  EXPECT_LT(children.ru_maxrss, 200000) << "kB, " << r.output;  // far below the 3 GB of before
  EXPECT_NE(r.output.find("the bulk's is not measured: 2 centres lie deeper"), std::string::npos) << r.output;
}

TEST(BadInput, InfoOptionsMustBeFiniteNumbersInRange) {
  const fs::path f = packing_file("info", "# box 0 0 0 1 1 1\n0.3 0.5 0.5 0.1\n0.5 0.5 0.5 0.1\n0.7 0.5 0.5 0.1\n");
  for (const std::string option : {"--gap-tolerance nan", "--gap-tolerance -1", "--gap-tolerance ''",
                                   "--gap-tolerance inf", "--coordination 0", "--coordination -1",
                                   "--coordination nan", "--coordination inf"}) {
    const ShellResult r = shell(kBinary + " info " + f.string() + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << r.output;
    EXPECT_NE(r.output.find(option.substr(0, option.find(' '))), std::string::npos) << r.output;
  }
}

TEST(BadInput, AWriteToAFullDiskIsAnError) {
  const ShellResult r =
      shell(kBinary + " pack " + kSilica + " --quiet --out /dev/full --set packing.ls.particles=300");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error while writing packing file '/dev/full'"), std::string::npos) << r.output;
}

}  // namespace
