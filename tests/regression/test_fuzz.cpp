// Seeded fuzzing of the inputs, as a careless or unlucky user would give them: the example cases
// with one or two keys set to a mutated value (every key the schema declares, so a new key is
// fuzzed too: extremes, NaN, infinities, wrong types, wrong lengths, unknown choices), and text
// and binary packing files with flipped bytes, cut lines and huge counts. Every run must end in
// exit code 0 or 2 (never an internal error, a signal or a hang), and a run that fails must leave
// no summary.json. Runs are kept short with small particle counts and --max-steps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cobeam/io/case_reader.hpp"
#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::config::Entry;
using cobeam::config::Kind;
using cobeam::test::shell;

const std::string kBinary = COBEAM_BINARY;
const fs::path kExamples = fs::path(COBEAM_SOURCE_DIR) / "examples";
// Small and short: every fuzzed run is a fraction of a second unless its mutation says otherwise.
const std::string kSmall =
    " --quiet --threads 1 --max-steps 30 --set packing.ls.particles=120 --set packing.fb.particles=120"
    " --set packing.sites_per_edge=4 --set calibration.max_steps=200";

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A value of the wrong size, type or sign for an entry of this kind, or an extreme of the right one.
std::string mutated_value(const Entry& e, std::mt19937_64& rng) {
  static const std::vector<std::string> numbers = {
      "0", "-1", "1", "1e300", "-1e300", "1e-300", "nan", "inf", "-inf", "2e13", "0.5", "1e6", "-0.0", "7"};
  static const std::vector<std::string> wrong = {"\"\"", "\"x\"", "true", "[]", "[1, 2]", "{}", "\"auto\"",
                                                 "9223372036854775807", "[[1, 2], [0, 1]]"};
  auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  const int r = static_cast<int>(rng() % 10);
  if (r < 2) return pick(wrong);
  // A plausible change of the default (half, double, ten times), which mostly runs: the paths
  // past the validation get their share.
  if (r < 5 && e.default_val) {
    const double factor = std::vector<double>{0.5, 2.0, 10.0, 0.1}[rng() % 4];
    if (const auto* d = std::get_if<double>(&*e.default_val)) return fmt::format("{:.6g}", *d * factor);
    if (const auto* i = std::get_if<std::int64_t>(&*e.default_val))
      return std::to_string(std::max<std::int64_t>(1, static_cast<std::int64_t>(static_cast<double>(*i) * factor)));
  }
  switch (e.kind) {
    case Kind::real:
    case Kind::real_or_auto:
      return pick(numbers);
    case Kind::integer:
      return pick({"0", "-1", "1", "2", "100000000", "4611686018427387904", "3", "1.5"});
    case Kind::boolean:
      return pick({"true", "false", "1"});
    case Kind::string:
    case Kind::choice: {
      if (!e.choices.empty() && r < 7) return "\"" + e.choices[rng() % e.choices.size()] + "\"";
      return pick({"\"nonsense\"", "\"\"", "\"/nonexistent/file\"", "\"../../etc/passwd\""});
    }
    case Kind::real_array:
      return pick({"[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]", "[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]", "[1.0, 2.0]",
                   "[0.0, 0.0, 0.0, 1e-9, 1e300, 1.0]", "[nan, 0.0, 0.0, 1.0, 1.0, 1.0]", "[-1.0, 0.5, 0.5]"});
    case Kind::real_table:
      return pick({"[[0.0, 0.0], [1e-4, 10.0]]", "[[0.0, 0.0], [0.0, 1.0]]", "[[1.0]]", "[[0.0, 1e300]]",
                   "[[1e-4, 5.0], [0.0, 0.0]]"});
    case Kind::table:
      return pick(wrong);
  }
  return "0";
}

// The entry's path with its wildcards filled: a material of the case (or a new one), inclusion 0.
std::string concrete_path(const std::string& pattern, const std::vector<std::string>& materials,
                          std::mt19937_64& rng) {
  std::string p = pattern;
  for (std::size_t at; (at = p.find(".*")) != std::string::npos;)
    p.replace(at, 2, "." + (rng() % 4 == 0 || materials.empty() ? std::string("fuzz") : materials[rng() % materials.size()]));
  for (std::size_t at; (at = p.find(".[]")) != std::string::npos;) p.replace(at, 3, ".0");
  return p;
}

std::vector<std::string> material_names(const std::string& case_text) {
  std::vector<std::string> names;
  const std::regex table(R"(\[materials\.([A-Za-z0-9_]+)\])");
  for (auto it = std::sregex_iterator(case_text.begin(), case_text.end(), table); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

struct Outcome {
  int exit_code;
  std::string command, output;
};

// Runs `args` with a time limit; the folder's summary.json is removed first and checked after.
Outcome run_limited(const std::string& args, const fs::path& out) {
  fs::remove_all(out);
  const std::string command = "timeout -s KILL 60 " + kBinary + " " + args;
  const cobeam::test::ShellResult r = shell(command);
  return {r.exit_code, command, r.output};
}

void expect_clean_exit(const Outcome& o, const fs::path& out, int& refused) {
  EXPECT_TRUE(o.exit_code == 0 || o.exit_code == 2) << "exit " << o.exit_code << ": " << o.command << "\n"
                                                    << o.output.substr(0, 2000);
  if (o.exit_code != 0) {
    ++refused;
    if (std::getenv("COBEAM_FUZZ_VERBOSE")) std::printf("refused: %s\n  %s\n", o.command.c_str(), o.output.substr(0, 300).c_str());
    EXPECT_FALSE(fs::exists(out / "summary.json")) << "a failed run left summary.json: " << o.command;
  }
}

class FuzzCases : public ::testing::TestWithParam<int> {};

TEST_P(FuzzCases, EveryMutationEndsInExitZeroOrTwo) {
  const std::vector<std::string> examples = {"01_silica_cte", "04_composite_stress", "05_heating_cracks",
                                             "06_cooling_debonding"};
  const auto& entries = cobeam::io::run_case_schema().entries();
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  const fs::path out = fs::temp_directory_path() / ("cobeam_fuzz_" + std::to_string(GetParam()));
  int refused = 0;
  constexpr int kRuns = 80;
  for (int k = 0; k < kRuns; ++k) {
    const std::string example = examples[rng() % examples.size()];
    const fs::path case_file = kExamples / example / "case.toml";
    const std::vector<std::string> materials = material_names(slurp(case_file));
    std::string sets;
    const int keys = 1 + static_cast<int>(rng() % 2);
    for (int m = 0; m < keys; ++m) {
      const Entry& e = entries[rng() % entries.size()];
      sets += " --set '" + concrete_path(e.path, materials, rng) + "=" + mutated_value(e, rng) + "'";
    }
    const std::string solver = rng() % 4 == 0 ? " --set 'solver=\"static\"'" : "";
    expect_clean_exit(run_limited("run " + case_file.string() + " --out " + out.string() + kSmall + solver + sets, out),
                      out, refused);
  }
  // Most mutations are refused, but not all: a fuzzer that only ever sees errors tests one path.
  EXPECT_GT(refused, kRuns / 8);
  EXPECT_LT(refused, kRuns) << "every mutated run was refused";
  std::printf("fuzz seed %d: %d runs, %d refused with exit 2\n", GetParam(), kRuns, refused);
}

INSTANTIATE_TEST_SUITE_P(Seeds, FuzzCases, ::testing::Values(1, 2, 3, 4));

// A text or binary packing file, mutated: a flipped byte, a cut, a line doubled or dropped, a
// number replaced.
std::string mutated_packing(std::string bytes, bool binary, std::mt19937_64& rng) {
  const int r = static_cast<int>(rng() % 6);
  if (r == 0 && !bytes.empty()) bytes[rng() % bytes.size()] ^= static_cast<char>(1u << (rng() % 8));
  if (r == 1) bytes.resize(rng() % (bytes.size() + 1));
  if (r == 2 && binary && bytes.size() >= 24) {  // the count field
    const std::uint64_t count = rng() % 2 ? (std::uint64_t{1} << 62) : rng() % 1000;
    std::memcpy(bytes.data() + 16, &count, 8);
  }
  if ((r == 3 || r == 4) && !binary) {
    std::vector<std::string> lines;
    std::stringstream s(bytes);
    for (std::string l; std::getline(s, l);) lines.push_back(l);
    if (lines.size() > 4) {
      const std::size_t at = 3 + rng() % (lines.size() - 3);
      if (r == 3) lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]);  // a sphere twice
      else lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at));
    }
    bytes.clear();
    for (const auto& l : lines) bytes += l + "\n";
  }
  if (r == 5 && !binary) {
    const std::vector<std::string> numbers = {"nan", "-1", "1e300", "0", "x", "1e-300", ""};
    const std::size_t at = bytes.find(' ', bytes.size() / 2);
    if (at != std::string::npos) bytes.insert(at + 1, numbers[rng() % numbers.size()] + " ");
  }
  return bytes;
}

TEST(FuzzPackings, EveryMutatedPackingFileEndsInExitZeroOrTwo) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_fuzz_packings";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string silica = (kExamples / "01_silica_cte" / "case.toml").string();
  int refused = 0;
  for (const std::string ext : {".txt", ".cbp"}) {
    const fs::path good = dir / ("good" + ext);
    ASSERT_EQ(shell(kBinary + " pack " + silica + " --quiet --set packing.ls.particles=150 --out " + good.string())
                  .exit_code,
              0);
    const std::string bytes = slurp(good);
    std::mt19937_64 rng(ext == ".txt" ? 11 : 12);
    for (int k = 0; k < 40; ++k) {
      const fs::path file = dir / ("mutated" + ext);
      std::ofstream(file, std::ios::binary) << mutated_packing(bytes, ext == ".cbp", rng);
      const fs::path out = dir / "run";
      expect_clean_exit(run_limited("info " + file.string(), out), out, refused);
      expect_clean_exit(run_limited("run " + silica + " --out " + out.string() + kSmall +
                                        " --set 'packing.source=\"file\"' --set 'packing.file=\"" + file.string() +
                                        "\"'",
                                    out),
                        out, refused);
    }
  }
  EXPECT_GT(refused, 10);
  std::printf("fuzzed packings: 160 commands, %d refused with exit 2\n", refused);
}

}  // namespace
