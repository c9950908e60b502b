// cobeam's own case keys: one test per class of input error, each checking that the message names
// the key and its line; and that a valid case translates into the settings it states.
#include <gtest/gtest.h>

#include <string>

#include "cobeam/core/error.hpp"
#include "cobeam/io/case_reader.hpp"

namespace cobeam {
namespace {

// The material (and phase default) of kValid and kPeriodic.
const std::string kSilica = R"([materials.silica]
density = 2200.0
youngs_modulus_micro = 220e9
radius_ratio = 0.722
cte = 2.25e-5

[phases]
default = "silica"
)";

const std::string kValid = R"([packing]
source = "jittered"
sites_per_edge = 8

)" + kSilica + R"(
[dynamics]
duration = 1e-4

[temperature]
ramp_to = 10.0
ramp_time = 5e-5

[boundary.x_min]
type = "symmetric"
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    io::read_run_case_string(text, "case.toml", overrides);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CaseReader, ValidCaseTranslates) {
  const io::RunCase rc = io::read_run_case_string(kValid, "case.toml");
  const RunSettings& s = rc.settings;
  EXPECT_EQ(s.packing.source_name, "jittered");
  EXPECT_EQ(s.packing.common.sites_per_edge, 8);
  EXPECT_DOUBLE_EQ(s.materials.front().youngs_modulus_micro, 220e9);
  EXPECT_DOUBLE_EQ(s.materials.front().poisson_ratio_micro, 0.3);  // default
  EXPECT_FALSE(s.dt.has_value());                                  // "auto"
  EXPECT_DOUBLE_EQ(s.duration, 1e-4);
  // The uniform source's field at two times of the ramp (10 K in 5e-5 s, then held).
  const auto source = s.temperature({});
  Particles p;
  p.resize(3);
  source->apply(2.5e-5, p);
  EXPECT_DOUBLE_EQ(p.temperature.uniform_value(), 5.0);
  source->apply(1.0, p);
  EXPECT_DOUBLE_EQ(p.temperature.uniform_value(), 10.0);
  // x_min symmetric: x blocked, the in-plane rotations (about y and z) too; x_max free.
  EXPECT_EQ(s.faces[0]->blocked_translations(0), 1u);
  EXPECT_EQ(s.faces[0]->blocked_rotations(0), 6u);
  EXPECT_FALSE(s.faces[1]->constrains(0));
  // Defaults appear in the resolved case written to summary.json.
  EXPECT_EQ(rc.config.resolved()["dynamics"]["damping"]["kind"], "local");
  EXPECT_EQ(rc.config.resolved()["materials"]["silica"]["poisson_ratio_micro"], 0.3);
}

TEST(CaseReader, UnknownKeyIsNamedWithLineAndSuggestion) {
  const std::string e = error_of(replace(kValid, "duration = 1e-4", "duraton = 1e-4"));
  EXPECT_NE(e.find("case.toml:15"), std::string::npos) << e;
  EXPECT_NE(e.find("dynamics.duraton"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'duration'"), std::string::npos) << e;
}

TEST(CaseReader, WrongTypeIsNamed) {
  const std::string e = error_of(replace(kValid, "density = 2200.0", "density = \"heavy\""));
  EXPECT_NE(e.find("case.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("materials.silica.density"), std::string::npos) << e;
}

TEST(CaseReader, MissingRequiredKeyIsNamed) {
  const std::string e = error_of(replace(kValid, "cte = 2.25e-5\n", ""));
  EXPECT_NE(e.find("materials.silica.cte"), std::string::npos) << e;
}

TEST(CaseReader, OutOfRangeIsNamedWithTheRange) {
  const std::string e = error_of(replace(kValid, "radius_ratio = 0.722", "radius_ratio = -0.5"));
  EXPECT_NE(e.find("case.toml:8"), std::string::npos) << e;
  EXPECT_NE(e.find("materials.silica.radius_ratio"), std::string::npos) << e;
}

TEST(CaseReader, InconsistentCombinationsAreNamed) {
  // Both steps and duration.
  std::string e = error_of(replace(kValid, "duration = 1e-4", "duration = 1e-4\nsteps = 10"));
  EXPECT_NE(e.find("exactly one of dynamics.steps and dynamics.duration"), std::string::npos) << e;
  // A ramp with both a rate and a time.
  e = error_of(replace(kValid, "ramp_time = 5e-5", "ramp_time = 5e-5\nramp_rate = 1e5"));
  EXPECT_NE(e.find("exactly one of ramp_rate, ramp_time and ramp_per_step"), std::string::npos) << e;
  // A displacement face without its table.
  e = error_of(replace(kValid, "type = \"symmetric\"", "type = \"displacement\""));
  EXPECT_NE(e.find("boundary.x_min.displacement"), std::string::npos) << e;
  // A packing file given with a generated source.
  e = error_of(replace(kValid, "sites_per_edge = 8", "sites_per_edge = 8\nfile = \"p.txt\""));
  EXPECT_NE(e.find("packing.file"), std::string::npos) << e;
  // A phase naming an undefined material.
  e = error_of(replace(kValid, "default = \"silica\"", "default = \"alumina\""));
  EXPECT_NE(e.find("no material named 'alumina'"), std::string::npos) << e;
  EXPECT_NE(e.find("case.toml:12"), std::string::npos) << e;
  // Both a gap tolerance and a target coordination.
  e = error_of(
      replace(kValid, "sites_per_edge = 8", "sites_per_edge = 8\n[bonding]\ngap_tolerance = 0.05\ncoordination = 6.2"));
  EXPECT_NE(e.find("give bonding.gap_tolerance or bonding.coordination, not both"), std::string::npos) << e;
  // Local damping coefficient >= 1.
  e = error_of(replace(kValid, "duration = 1e-4", "duration = 1e-4\ndamping.coefficient = 1.5"));
  EXPECT_NE(e.find("dynamics.damping.coefficient"), std::string::npos) << e;
}

// A component's table knows its implementations: an unknown one is refused with a suggestion, and
// a key that only another implementation reads is refused (it would be ignored).
TEST(CaseReader, ComponentChoicesAndTheirKeys) {
  std::string e = error_of(replace(kValid, "type = \"symmetric\"", "type = \"symetric\""));
  EXPECT_NE(e.find("boundary.x_min.type"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean \"symmetric\""), std::string::npos) << e;
  e = error_of(replace(kValid, "type = \"symmetric\"", "type = \"fixed\"\nrotations = \"free\""));
  EXPECT_NE(e.find("boundary.x_min.rotations: read only by face condition 'symmetric', and boundary.x_min.type is "
                   "'fixed'"),
            std::string::npos)
      << e;
}

TEST(CaseReader, AllProblemsReportedAtOnce) {
  std::string text = replace(kValid, "radius_ratio = 0.722", "radius_ratio = -1");
  text = replace(text, "duration = 1e-4", "duraton = 1e-4");
  text = replace(text, "density = 2200.0", "density = true");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("radius_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("duraton"), std::string::npos) << e;
  EXPECT_NE(e.find("density"), std::string::npos) << e;
}

TEST(CaseReader, OverridesGoThroughTheSameValidation) {
  const io::RunCase rc = io::read_run_case_string(kValid, "case.toml", {"dynamics.dt=1e-8", "packing.seed=7"});
  ASSERT_TRUE(rc.settings.dt.has_value());
  EXPECT_DOUBLE_EQ(*rc.settings.dt, 1e-8);
  EXPECT_EQ(rc.settings.packing.common.seed, 7u);
  const std::string e = error_of(kValid, {"dynamics.safety_factor=2"});
  EXPECT_NE(e.find("--set"), std::string::npos) << e;
  EXPECT_NE(e.find("dynamics.safety_factor"), std::string::npos) << e;
}

// A periodic cell (docs/theory/periodic_cell.md): what it runs with, each refusal naming its key.
const std::string kPeriodic = R"(solver = "static"
[packing]
source = "lubachevsky_stillinger"
periodic = "xyz"
[packing.ls]
particles = 500

)" + kSilica + R"(
[temperature]
ramp_to = 10.0
ramp_time = 5e-5
)";

TEST(CaseReader, PeriodicCellTranslates) {
  const io::RunCase rc = io::read_run_case_string(kPeriodic, "case.toml");
  EXPECT_TRUE(rc.settings.packing.common.periodic[0] && rc.settings.packing.common.periodic[1] &&
              rc.settings.packing.common.periodic[2]);
  const io::RunCase x_only = io::read_run_case_string(replace(kPeriodic, "periodic = \"xyz\"", "periodic = \"x\""),
                                                      "case.toml");
  const PeriodicAxes x_axis{true, false, false};
  EXPECT_EQ(x_only.settings.packing.common.periodic, x_axis);
}

TEST(CaseReader, PeriodicCellRefusesWhatNeedsFaces) {
  const std::string explicit_solver = error_of(replace(kPeriodic, "solver = \"static\"", "solver = \"explicit\""));
  EXPECT_NE(explicit_solver.find("case.toml:1"), std::string::npos) << explicit_solver;
  EXPECT_NE(explicit_solver.find("needs solver = \"static\""), std::string::npos) << explicit_solver;
  const std::string face = error_of(kPeriodic + "[boundary.y_min]\ntype = \"symmetric\"\n");
  EXPECT_NE(face.find("boundary.y_min"), std::string::npos) << face;
  EXPECT_NE(face.find("repeats along y"), std::string::npos) << face;
  const std::string jittered = error_of(replace(kPeriodic, "lubachevsky_stillinger", "jittered"));
  EXPECT_NE(jittered.find("packing.periodic"), std::string::npos) << jittered;
}

}  // namespace
}  // namespace cobeam
