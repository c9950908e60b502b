// Runs stopped after a step (--stop-at-step, or SIGINT) and resumed, each part on another thread
// count, against the same run uninterrupted: every file of the run folder must be the same bytes
// (series.csv, the VTU frames and the PVD, the slices, the damage files) and summary.json the same
// values apart from its timing and host keys. Bit for bit is the right tolerance: a checkpoint
// holds the state after a step exactly, and the kernels give the same bits for any thread count.
// Also: checkpoints that are corrupt, truncated, of another case, or of a finished run are
// refused with exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/quench_case.hpp"
#include "support/shell.hpp"
#include "support/volatile_keys.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;
using cobeam::test::ShellResult;

const std::string kBinary = COBEAM_BINARY;
const fs::path kExamples = fs::path(COBEAM_SOURCE_DIR) / "examples";

// Small versions of the damage examples: DDZM springs with the ledger (06), RDEF removals with
// the ledger (05); frames every 500 steps and a slice.
const std::string kSmall =
    " --set packing.ls.particles=3000 --set dynamics.steps=1500 --set temperature.ramp_per_step=0.05"
    " --set output.series_every=20 --set output.vtu_every=500 --set 'output.slice.normal=\"x\"' --quiet";

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cobeam_resume_" + name);
  fs::remove_all(d);
  return d;
}

ShellResult run(const std::string& args) { return shell(kBinary + " " + args); }

// Every file below `full` but summary.json and checkpoint/ is in `resumed` with the same bytes,
// and summary.json has the same values but the volatile ones.
void expect_same_run(const fs::path& full, const fs::path& resumed) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(full)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), full);
    if (rel == "summary.json" || rel == "run.log" || *rel.begin() == "checkpoint") continue;  // timings, times
    ASSERT_TRUE(fs::exists(resumed / rel)) << rel << " missing after resume";
    EXPECT_TRUE(slurp(e.path()) == slurp(resumed / rel)) << rel << " differs after resume";
    ++files;
  }
  EXPECT_GE(files, 8u);
  const auto patterns = cobeam::test::read_volatile_keys();
  const nlohmann::json a = nlohmann::json::parse(slurp(full / "summary.json")).flatten();
  const nlohmann::json b = nlohmann::json::parse(slurp(resumed / "summary.json")).flatten();
  for (const auto& [pointer, value] : a.items()) {
    if (!cobeam::test::is_volatile(pointer, patterns)) {
      EXPECT_EQ(b.value(pointer, nlohmann::json()), value) << pointer;
    }
  }
  EXPECT_EQ(a.size(), b.size());
  EXPECT_FALSE(fs::exists(resumed / "checkpoint" / "state.bin")) << "a finished run keeps no checkpoint";
}

struct ResumeCase {
  std::string name, example;
  std::vector<int> stops;  // steps after which the run is stopped, in order
  std::string case_text;   // instead of an example: this case, with kOwnCase's options
};

// Heat conduction (its field and time are the source's own checkpoint state): a quench by
// convection with RDEF on (tests/support/quench_case.hpp).
const std::string kConduction = cobeam::test::quench_case() + cobeam::test::quench_removals();
const std::string kOwnCase = " --set output.series_every=20 --set output.vtu_every=500 --quiet";

void PrintTo(const ResumeCase& c, std::ostream* os) { *os << c.name; }

class Resume : public ::testing::TestWithParam<ResumeCase> {};

TEST_P(Resume, StoppedAndResumedGivesTheSameBytesAsUninterrupted) {
  const ResumeCase& c = GetParam();
  std::string case_file = (kExamples / c.example / "case.toml").string();
  std::string options = kSmall;
  if (!c.case_text.empty()) {
    const fs::path folder = fresh(c.name + "_case");
    fs::create_directories(folder);
    case_file = (folder / "case.toml").string();
    std::ofstream(case_file) << c.case_text;
    options = kOwnCase;
  }
  const fs::path full = fresh(c.name + "_full"), parts = fresh(c.name + "_parts");
  ShellResult r = run("run " + case_file + " --out " + full.string() + " --threads 2" + options);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("run " + case_file + " --out " + parts.string() + " --threads 1 --stop-at-step " +
          std::to_string(c.stops[0]) + options);
  ASSERT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("cobeam resume " + parts.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(parts / "summary.json")) << "a stopped run has no results yet";
  for (std::size_t k = 1; k <= c.stops.size(); ++k) {
    const bool last = k == c.stops.size();
    const std::string threads = k % 2 ? " --threads 2" : " --threads 1";
    r = run("resume " + parts.string() + threads + " --quiet" +
            (last ? std::string() : " --stop-at-step " + std::to_string(c.stops[k])));
    ASSERT_EQ(r.exit_code, last ? 0 : 4) << r.output;
  }
  expect_same_run(full, parts);
  // run.log: the terminal's lines at the info level though the runs were --quiet, time-stamped,
  // with every checkpoint, stop and resumption.
  const std::string log = slurp(parts / "run.log");
  for (const int stop : c.stops) {
    EXPECT_NE(log.find("checkpoint after step " + std::to_string(stop) + " "), std::string::npos) << stop;
    EXPECT_NE(log.find("resuming after step " + std::to_string(stop) + " of"), std::string::npos) << stop;
  }
  EXPECT_NE(log.find("stopped: stopped after step"), std::string::npos);
  EXPECT_NE(log.find("time step: "), std::string::npos);
  EXPECT_EQ(log.compare(0, 2, "20"), 0) << "a line starts with its date: " << log.substr(0, 40);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, Resume,
    ::testing::Values(
        // The first step, a series step, a frame step with its slice, an unobserved step, the last
        // step but one.
        ResumeCase{"springs", "06_cooling_debonding", {1, 20, 500, 733, 1499}, ""},
        // After the first removals (about step 1100 at this size), so the checkpoint carries them.
        ResumeCase{"removals", "05_heating_cracks", {1201}, ""},
        // A conducting field, stopped at a series step and at an unobserved one.
        ResumeCase{"conduction", "", {400, 777}, kConduction}),
    [](const ::testing::TestParamInfo<ResumeCase>& p) { return p.param.name; });

// Checkpoints every 7 steps and every 6 ms of wall clock (the step before each is a step(true)
// instead of a kicked-ahead one) must not change a bit of the results.
TEST(ResumeCheckpoints, WritingThemChangesNothing) {
  const std::string case_file = (kExamples / "06_cooling_debonding" / "case.toml").string();
  const fs::path plain = fresh("plain"), often = fresh("often");
  ASSERT_EQ(run("run " + case_file + " --out " + plain.string() + kSmall).exit_code, 0);
  const ShellResult r = run("run " + case_file + " --out " + often.string() + kSmall +
                            " --set output.checkpoint_every=7 --set output.checkpoint_minutes=1e-4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = slurp(often / "run.log");
  EXPECT_NE(log.find("checkpoint after step 1400 "), std::string::npos);
  // The resolved cases differ in the two keys; the rest must be the same.
  const auto patterns = cobeam::test::read_volatile_keys();
  nlohmann::json a = nlohmann::json::parse(slurp(plain / "summary.json")).flatten();
  nlohmann::json b = nlohmann::json::parse(slurp(often / "summary.json")).flatten();
  for (auto* j : {&a, &b}) {
    j->erase("/case/output/checkpoint_every");
    j->erase("/case/output/checkpoint_minutes");
  }
  for (const auto& [pointer, value] : a.items()) {
    if (!cobeam::test::is_volatile(pointer, patterns)) {
      EXPECT_EQ(b.value(pointer, nlohmann::json()), value) << pointer;
    }
  }
  for (const char* f : {"series.csv", "particles.pvd", "vtu/particles_000003.vtu", "slices/slice_000002.csv",
                        "damage/interface_springs.csv", "damage/removals.csv"})
    EXPECT_TRUE(slurp(plain / f) == slurp(often / f)) << f;
}

// A real SIGINT in the middle of the loop: the run finishes its step, writes a checkpoint, exits 4.
TEST(ResumeSignal, CtrlCWritesACheckpointAndTheResumedRunMatches) {
  const std::string case_file = (kExamples / "06_cooling_debonding" / "case.toml").string();
  const std::string sets =
      " --set packing.ls.particles=3000 --set dynamics.steps=6000 --set temperature.ramp_per_step=0.0125"
      " --set output.series_every=20 --quiet";
  const fs::path full = fresh("signal_full"), parts = fresh("signal_parts");
  ASSERT_EQ(run("run " + case_file + " --out " + full.string() + " --threads 2" + sets).exit_code, 0);
  // Wait for the loop (a few series rows), then Ctrl-C.
  const std::string script = kBinary + " run " + case_file + " --out " + parts.string() + " --threads 2" + sets +
                             " & pid=$!; while [ $(cat " + (parts / "series.csv").string() +
                             " 2>/dev/null | wc -l) -lt 4 ]; do sleep 0.05; done; kill -INT $pid; wait $pid;"
                             " echo exit=$?";
  const ShellResult r = shell("bash -c '" + script + "'");
  ASSERT_NE(r.output.find("exit=4"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(parts / "checkpoint" / "state.bin")) << r.output;
  const ShellResult resumed = run("resume " + parts.string() + " --threads 1 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_run(full, parts);
}

// A stopped run of the small example 06 in its own folder, with its own copy of the case.
struct StoppedRun {
  fs::path dir, case_file;
};

StoppedRun stopped_run(const std::string& name) {
  StoppedRun s{fresh(name), fresh(name + "_case") / "case.toml"};
  fs::create_directories(s.case_file.parent_path());
  fs::copy_file(kExamples / "06_cooling_debonding" / "case.toml", s.case_file);
  const ShellResult r =
      run("run " + s.case_file.string() + " --out " + s.dir.string() + " --stop-at-step 300" + kSmall);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  return s;
}

TEST(ResumeRefuses, ACorruptOrTruncatedCheckpoint) {
  const StoppedRun s = stopped_run("corrupt");
  const fs::path state = s.dir / "checkpoint" / "state.bin";
  std::string bytes = slurp(state);
  ASSERT_GT(bytes.size(), 1000u);
  const std::string good = bytes;
  bytes[bytes.size() / 2] ^= 0x10;
  std::ofstream(state, std::ios::binary) << bytes;
  ShellResult r = run("resume " + s.dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("corrupt or truncated"), std::string::npos) << r.output;
  std::ofstream(state, std::ios::binary) << good.substr(0, good.size() - 100);
  r = run("resume " + s.dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("corrupt or truncated"), std::string::npos) << r.output;
  std::ofstream(state, std::ios::binary) << good.substr(0, 5);
  r = run("resume " + s.dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a cobeam checkpoint"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(s.dir / "summary.json"));
}

TEST(ResumeRefuses, ACheckpointOfAnotherCase) {
  const StoppedRun s = stopped_run("other_case");
  std::string text = slurp(s.case_file);
  text += "\n# edited after the run started\n";
  std::ofstream(s.case_file) << text;  // a comment changes nothing: the resolved case is the same
  ShellResult r = run("resume " + s.dir.string() + " --stop-at-step 400 --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const auto at = text.find("seed");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = text.find('\n', at);
  text = text.substr(0, end) + "1" + text.substr(end);  // another seed: another packing
  std::ofstream(s.case_file) << text;
  r = run("resume " + s.dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("belongs to another case"), std::string::npos) << r.output;
}

TEST(ResumeRefuses, AFinishedRunAndAFolderWithoutCheckpoint) {
  const StoppedRun s = stopped_run("finished");
  ASSERT_EQ(run("resume " + s.dir.string() + " --quiet").exit_code, 0);
  ShellResult r = run("resume " + s.dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has finished"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(s.dir / "summary.json"));
  r = run("resume " + fresh("nothing").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a run folder that can be resumed"), std::string::npos) << r.output;
}

}  // namespace
