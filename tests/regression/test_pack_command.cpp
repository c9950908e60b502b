// `cobeam pack` with the Lubachevsky-Stillinger source writes a packing file that `cobeam run`
// reads back (packing.source = "file"); the silica CTE on it meets the same criterion as on the
// jittered lattice (alpha_mu within 1 %, directions within 0.5 %).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"

#include "cobeam/packing/packing.hpp"

namespace {

namespace fs = std::filesystem;

using cobeam::test::run;

TEST(PackCommand, LsPackingWrittenThenRunFromFile) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_pack_command";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string example = std::string(COBEAM_SOURCE_DIR) + "/examples/01_silica_cte/case.toml";
  const fs::path file = dir / "ls.txt";
  std::string out;
  ASSERT_EQ(run(std::string(COBEAM_BINARY) + " pack " + example + " --quiet --out " + file.string() +
                    " --set packing.source=lubachevsky_stillinger --set packing.ls.particles=2000"
                    " --set packing.ls.target_fraction=0.58",
                out),
            0)
      << out;
  const cobeam::Packing p = cobeam::read_packing_text(file.string());
  EXPECT_EQ(p.size(), 2000u);
  EXPECT_NEAR(p.packing_fraction(), 0.58, 0.002);  // the generator's target tolerance

  ASSERT_EQ(run(std::string(COBEAM_BINARY) + " run " + example + " --quiet --out " + (dir / "run").string() +
                    " --set packing.source=file --set packing.file=" + file.string(),
                out),
            0)
      << out;
  std::ifstream in(dir / "run" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const double alpha = 2.25e-5;
  const double c[3] = {s["cte"]["x"], s["cte"]["y"], s["cte"]["z"]};
  for (double v : c) EXPECT_NEAR(v, alpha, 0.01 * alpha);
  EXPECT_LT((std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]})) / alpha, 0.005);
}

}  // namespace
