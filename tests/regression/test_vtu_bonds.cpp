// output.bonds: the last VTU frame of a small debonding run (example 06) read with meshio. Its line
// cells must be the model's bonds, and their CellData must agree with what summary.json counts
// independently (the interface springs, broken and damaged) and with itself: a broken bond carries
// no force and has damage 1, the normal force is a component of the force, the particles' vertex
// cells read cell_kind 0.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCheck = R"(
import json, sys
import meshio, numpy as np
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
frames = sorted((run + "/vtu/" + f) for f in __import__("os").listdir(run + "/vtu"))
m = meshio.read(frames[-1])
types = [c.type for c in m.cells]
assert types == ["vertex", "line"], types
lines = m.cells[1].data
kind, broken = m.cell_data["cell_kind"][1], m.cell_data["bond_broken"][1]
force, normal, damage = (m.cell_data[k][1] for k in ("bond_force", "bond_normal_force", "bond_damage"))
assert set(m.cell_data["cell_kind"][0]) == {0}, "vertex cells"
assert len(lines) == s["counts"]["bonds"], (len(lines), s["counts"]["bonds"])
assert (lines[:, 0] < lines[:, 1]).all(), "bonds i < j"
springs = kind == 2
assert springs.sum() == s["damage"]["interface"]["springs"], (springs.sum(), s["damage"]["interface"]["springs"])
assert (springs & (broken == 1)).sum() == s["damage"]["interface_springs_broken"]
assert (springs & (broken == 0) & (damage > 0)).sum() == s["damage"]["interface_springs_damaged"]
assert set(np.unique(kind)) <= {1, 2}
assert (force[broken == 1] == 0).all() and (damage[broken == 1] == 1).all()
assert ((damage >= 0) & (damage <= 1)).all()
assert (np.abs(normal) <= force * (1 + 1e-12)).all()
assert (force[broken == 0] > 0).any()
print("bonds", len(lines), "springs", springs.sum(), "broken", int(broken.sum()))
)";

TEST(VtuBonds, LineCellsAreTheBondsWithTheirState) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_vtu_bonds";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto run = cobeam::test::shell(fmt::format(
      "{} run {}/examples/06_cooling_debonding/case.toml --out {} --quiet --set packing.ls.particles=1500 "
      "--set dynamics.steps=600 --set temperature.ramp_per_step=0.1 --set output.bonds=true",
      COBEAM_BINARY, COBEAM_SOURCE_DIR, (dir / "run").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto check = cobeam::test::python_check(dir, kCheck, dir / "run");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
