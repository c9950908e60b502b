// output.lammps_dump: every dump of a small heating-crack run (example 05, particles removed) read
// with numpy against the VTU frame of the same number read with meshio, which holds the exact
// doubles: one dump per frame, the header's time step and box, every particle with id + 1,
// phase + 1 as its type, its position, radius, displacement, alive flag and stress.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCheck = R"(
import json, os, sys
import meshio, numpy as np
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
vtus = sorted(os.listdir(run + "/vtu"))
dumps = sorted(os.listdir(run + "/dump"))
assert [d.replace(".dump", "") for d in dumps] == [v.replace(".vtu", "") for v in vtus], (dumps, vtus)
assert len(dumps) >= 3
def close(got, want, rel, label):
    scale = np.max(np.abs(want)) if np.size(want) else 0
    err = np.max(np.abs(got - want)) if np.size(want) else 0
    assert err <= rel * max(scale, 1e-300), f"{label}: error {err} of {scale}"
removed_seen = 0
for d, v in zip(dumps, vtus):
    lines = open(f"{run}/dump/{d}").read().split("\n")
    assert lines[0] == "ITEM: TIME" and lines[2] == "ITEM: TIMESTEP" and lines[4] == "ITEM: NUMBER OF ATOMS"
    n = int(lines[5])
    assert lines[6] == "ITEM: BOX BOUNDS ff ff ff"
    box = np.array([[float(x) for x in lines[k].split()] for k in (7, 8, 9)])
    assert np.allclose(box, [[0, 0.1]] * 3, rtol=0, atol=1e-15), box
    names = lines[10].split()[2:]
    a = np.loadtxt(lines[11:11 + n], ndmin=2)
    assert a.shape == (n, len(names)), a.shape
    col = {name: a[:, k] for k, name in enumerate(names)}
    m = meshio.read(f"{run}/vtu/{v}")
    p = m.point_data
    assert n == len(m.points) == s["counts"]["particles"], (n, len(m.points))
    assert (col["id"] == p["id"] + 1).all()
    assert (col["type"] == p["phase"] + 1).all() and (col["phase"] == p["phase"]).all()
    assert (col["alive"] == p["alive"]).all()
    removed_seen = max(removed_seen, int((col["alive"] == 0).sum()))
    xyz = np.column_stack([col["x"], col["y"], col["z"]])
    close(xyz, m.points, 1e-9, "position")  # 10 significant digits
    close(col["radius"], p["radius"], 1e-6, "radius")  # 6 significant digits
    close(np.column_stack([col["ux"], col["uy"], col["uz"]]), p["displacement"], 1e-5, "displacement")
    stress = p["stress"].reshape(n, 3, 3)
    for name, (i, j) in {"stress_xx": (0, 0), "stress_yy": (1, 1), "stress_zz": (2, 2), "stress_yz": (1, 2),
                         "stress_xz": (0, 2), "stress_xy": (0, 1)}.items():
        close(col[name], stress[:, i, j], 1e-5, name)
    close(col["stress_first_invariant"], p["stress_first_invariant"], 1e-5, "tr")
assert removed_seen == s["damage"]["removed_particles"], (removed_seen, s["damage"]["removed_particles"])
assert removed_seen > 0, "the case must remove particles for the alive column to be tested"
print("dumps", len(dumps), "removed", removed_seen)
)";

TEST(LammpsDump, DumpsAreTheVtuFramesInLammpsColumns) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_lammps_dump";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto run = cobeam::test::shell(fmt::format(
      "{} run {}/examples/05_heating_cracks/case.toml --out {} --quiet --set packing.ls.particles=1500 "
      "--set temperature.ramp_per_step=0.05 --set dynamics.steps=1400 --set output.vtu_every=500 "
      "--set output.lammps_dump=true",
      COBEAM_BINARY, COBEAM_SOURCE_DIR, (dir / "run").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto check = cobeam::test::python_check(dir, kCheck, dir / "run");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
