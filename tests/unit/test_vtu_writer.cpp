// ParaView output: .vtu/.pvd files read back independently with Python (meshio for the .vtu
// content; xml.etree and struct for the raw appended layout and the .pvd), and I/O failures.
#include "cobeam/io/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cobeam/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::Mat3;
using cobeam::Vec3;
using cobeam::io::BondLine;
using cobeam::io::PointField;
using cobeam::io::PvdSeries;
using cobeam::io::write_particles_vtu;

// Exit code 3: numpy or meshio missing. Exit code 1: a mismatch (each one printed).
constexpr const char* kCheckScript = R"PY(
import json, os, struct, sys
import xml.etree.ElementTree as ET
try:
    import numpy as np
    import meshio
except ImportError as e:
    print(f"cannot import numpy/meshio ({e}): apt-get install python3-meshio python3-numpy")
    sys.exit(3)

exp = json.load(open(sys.argv[1]))
errors = []
def check(cond, msg):
    if not cond:
        errors.append(msg)
    return cond

def first_difference(got, want):
    where = np.argwhere(got != want)  # evaluated even when the check passes
    if len(where) == 0:
        return "none"
    idx = tuple(int(i) for i in where[0])
    return f"first at {idx}: got {got[idx].item()!r}, expected {want[idx].item()!r}"

VTK_TYPES = {"float64": "Float64", "uint8": "UInt8", "int32": "Int32"}

def check_mesh(path, n, vtu, m):
    want_pts = np.array(vtu["points"], dtype=np.float64).reshape(n, 3)
    if check(m.points.shape == want_pts.shape,
             f"{path}: points shape {m.points.shape}, expected {want_pts.shape}"):
        check(m.points.dtype == np.float64, f"{path}: points dtype {m.points.dtype}")
        check(np.array_equal(m.points, want_pts),
              f"{path}: coordinates differ, {first_difference(m.points, want_pts)}")

    want_blocks = [("vertex", np.arange(n).reshape(n, 1))] if n > 0 else []
    if vtu["bonds"]:
        want_blocks.append(("line", np.array(vtu["bonds"]).reshape(-1, 2)))
    got_blocks = [(c.type, np.asarray(c.data)) for c in m.cells]
    if check([b[0] for b in got_blocks] == [b[0] for b in want_blocks],
             f"{path}: cell blocks {[b[0] for b in got_blocks]}, expected {[b[0] for b in want_blocks]}"):
        for (t, got), (_, want) in zip(got_blocks, want_blocks):
            check(got.shape == want.shape and np.array_equal(got, want),
                  f"{path}: {t} cells {got.tolist()}, expected {want.tolist()}")
    check(not m.cell_data, f"{path}: unexpected cell data {list(m.cell_data)}")

    names = [f["name"] for f in vtu["fields"]]
    check(sorted(m.point_data) == sorted(names),
          f"{path}: point fields {sorted(m.point_data)}, expected {sorted(names)}")
    for f in vtu["fields"]:
        name, comps = f["name"], f["components"]
        if name not in m.point_data:
            continue
        got = np.asarray(m.point_data[name])
        want = np.array(f["values"], dtype=f["dtype"]).reshape(n, comps)
        check(got.dtype == want.dtype, f"{path}: field '{name}' dtype {got.dtype}, expected {want.dtype}")
        if check(got.size == want.size, f"{path}: field '{name}' has {got.size} values, expected {want.size}"):
            got = got.reshape(n, comps)
            check(np.array_equal(got, want),
                  f"{path}: field '{name}' values differ, {first_difference(got, want)}")

for vtu in exp["vtu"]:
    path = vtu["path"]
    n = len(vtu["points"])
    check(not os.path.exists(path + ".tmp"), f"{path}: temporary file left behind")
    # meshio 5 cannot read a grid without cells (not even its own output): for the empty
    # frame only the raw layout below is checked.
    m = None
    if n > 0:
        try:
            m = meshio.read(path)
        except Exception as e:
            errors.append(f"{path}: meshio.read failed: {e!r}")
            continue
    if m is not None:
        check_mesh(path, n, vtu, m)

    # The raw layout, independently of meshio (a compressed file: meshio's reading alone). The
    # XML ends where the raw block begins: parse it with the closing tags the block cuts off.
    names = [f["name"] for f in vtu["fields"]]
    data = open(path, "rb").read()
    marker = b'<AppendedData encoding="raw">'
    if not check(data.count(marker) == 1, f"{path}: {data.count(marker)} raw AppendedData blocks"):
        continue
    head, block = data.split(marker)
    start = block.index(b"_") + 1
    check(block.endswith(b"\n  </AppendedData>\n</VTKFile>\n"), f"{path}: the file does not end after the block")
    block = block[start:block.rindex(b"\n  </AppendedData>")]
    root = ET.fromstring(head + b"</VTKFile>")
    if vtu.get("compressed"):
        check(root.get("compressor") == "vtkZLibDataCompressor", f"{path}: compressor {root.get('compressor')}")
        continue
    check(root.get("compressor") is None, f"{path}: compressor {root.get('compressor')} on a raw file")
    check(root.get("type") == "UnstructuredGrid", f"{path}: VTKFile type {root.get('type')}")
    check(root.get("header_type") == "UInt64", f"{path}: header_type {root.get('header_type')}")
    check(root.get("byte_order") == "LittleEndian", f"{path}: byte_order {root.get('byte_order')}")
    piece = root.find("./UnstructuredGrid/Piece")
    check(piece.get("NumberOfPoints") == str(n), f"{path}: NumberOfPoints {piece.get('NumberOfPoints')}")
    check(piece.get("NumberOfCells") == str(n + len(vtu["bonds"])),
          f"{path}: NumberOfCells {piece.get('NumberOfCells')}")
    check(piece.find("CellData") is None, f"{path}: unexpected CellData")
    check([d.get("Name") for d in piece.findall("./PointData/DataArray")] == names,
          f"{path}: PointData order {[d.get('Name') for d in piece.findall('./PointData/DataArray')]}")
    # The arrays tile the block: each offset is where the previous array's bytes end.
    at = 0
    for da in root.iter("DataArray"):
        label = f"{path}: DataArray '{da.get('Name')}'"
        check(da.get("format") == "appended", f"{label}: format {da.get('format')}")
        check(int(da.get("offset")) == at, f"{label}: offset {da.get('offset')}, the previous array ends at {at}")
        if check(at + 8 <= len(block), f"{label}: the block ends before its 8-byte header"):
            (nbytes,) = struct.unpack("<Q", block[at:at + 8])
            at += 8 + nbytes
    check(at == len(block), f"{path}: the arrays take {at} bytes of the {len(block)}-byte block")
    for f in vtu["fields"]:
        da = piece.find(f"./PointData/DataArray[@Name='{f['name']}']")
        if not check(da is not None, f"{path}: no DataArray '{f['name']}' in the XML"):
            continue
        check(da.get("type") == VTK_TYPES[f["dtype"]], f"{path}: '{f['name']}' type {da.get('type')}")
        want_nc = None if f["components"] == 1 else str(f["components"])
        check(da.get("NumberOfComponents") == want_nc,
              f"{path}: '{f['name']}' NumberOfComponents {da.get('NumberOfComponents')}, expected {want_nc}")

pvd = exp["pvd"]
check(not os.path.exists(pvd["path"] + ".tmp"), f"{pvd['path']}: temporary file left behind")
root = ET.parse(pvd["path"]).getroot()
check(root.tag == "VTKFile" and root.get("type") == "Collection",
      f"{pvd['path']}: root <{root.tag} type={root.get('type')}>")
sets = root.findall("./Collection/DataSet")
check(len(sets) == len(pvd["frames"]), f"{pvd['path']}: {len(sets)} frames, expected {len(pvd['frames'])}")
for ds, (t, file) in zip(sets, pvd["frames"]):
    check(float(ds.get("timestep")) == t, f"{pvd['path']}: timestep {ds.get('timestep')}, expected {t!r}")
    check(ds.get("file") == file, f"{pvd['path']}: file {ds.get('file')}, expected {file}")
    check(os.path.isfile(os.path.join(os.path.dirname(pvd["path"]), ds.get("file"))),
          f"{pvd['path']}: frame file {ds.get('file')} does not exist")

if errors:
    print(f"{len(errors)} mismatch(es):")
    for e in errors:
        print("  " + e)
    sys.exit(1)
print("all checks passed")
)PY";

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

CommandResult run_command(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buf[4096];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof(buf), pipe)) > 0) result.output.append(buf, got);
  const int status = ::pclose(pipe);
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class VtuWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cobeam_vtu_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept for inspection when a check failed
  }
  fs::path dir_;
};

TEST_F(VtuWriterTest, FilesReadBackExactlyWithMeshio) {
  constexpr std::size_t n = 5;
  std::vector<Vec3> positions;
  std::vector<double> radius;
  std::vector<Vec3> velocity;
  std::vector<double> stress_flat;
  std::vector<Mat3> stress_mat;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    positions.emplace_back(x / 3.0 + 0.1, -2.5e-3 * x, 1e10 + 0.7 * x);
    radius.push_back(1e-3 * (x + 1.0) / 7.0);
    velocity.emplace_back(x, -1.0 / (x + 1.0), std::numbers::pi * x);
    Mat3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double v = 10.0 * x + 3.0 * r + c + 1.0 / 7.0;  // not symmetric: tests row-major
        m(r, c) = -v;
        stress_flat.push_back(v);
      }
    stress_mat.push_back(m);
  }
  positions[4] = Vec3(1e-300, -0.0, -std::numeric_limits<double>::max());
  radius[2] = std::numeric_limits<double>::denorm_min();
  const std::vector<std::uint8_t> phase = {0, 1, 127, 128, 255};
  const std::vector<std::int32_t> ids = {std::numeric_limits<std::int32_t>::min(), -1, 0, 1,
                                         std::numeric_limits<std::int32_t>::max()};
  const std::vector<BondLine> bonds = {{0, 1}, {1, 2}, {4, 3}};

  const std::vector<PointField> fields = {
      PointField::scalar("radius", radius),
      PointField::vector("velocity", velocity),
      PointField::tensor("stress", stress_flat),
      PointField::tensor("stress_mat", stress_mat),
      PointField::uint8("phase", phase),
      PointField::int32("rank&<id>", ids),
  };

  // Expected values for the Python side; nlohmann::json prints doubles so they round-trip.
  nlohmann::json fields_json = nlohmann::json::array();
  auto add_field = [&](const std::string& name, const std::string& dtype, int components,
                       nlohmann::json values) {
    fields_json.push_back(
        {{"name", name}, {"dtype", dtype}, {"components", components}, {"values", values}});
  };
  add_field("radius", "float64", 1, radius);
  nlohmann::json vel = nlohmann::json::array();
  for (const Vec3& v : velocity) vel.push_back({v.x(), v.y(), v.z()});
  add_field("velocity", "float64", 3, vel);
  add_field("stress", "float64", 9, stress_flat);
  nlohmann::json neg = nlohmann::json::array();
  for (double v : stress_flat) neg.push_back(-v);
  add_field("stress_mat", "float64", 9, neg);
  add_field("phase", "uint8", 1, phase);
  add_field("rank&<id>", "int32", 1, ids);
  nlohmann::json points = nlohmann::json::array();
  for (const Vec3& p : positions) points.push_back({p.x(), p.y(), p.z()});
  nlohmann::json bonds_json = nlohmann::json::array();
  for (const BondLine& b : bonds) bonds_json.push_back({b[0], b[1]});

  const fs::path frames = dir_ / "frames";
  fs::create_directories(frames);
  const std::string fields_vtu = (frames / "particles_000000.vtu").string();
  const std::string bonds_vtu = (frames / "particles_000001.vtu").string();
  const std::string empty_vtu = (frames / "empty.vtu").string();
  {
    std::ofstream stale(fields_vtu);  // an existing file is replaced
    stale << "stale";
  }
  cobeam::io::VtuOptions raw;
  raw.compress = false;
  ASSERT_NO_THROW(write_particles_vtu(fields_vtu, positions, fields, {}, raw));
  ASSERT_NO_THROW(write_particles_vtu(bonds_vtu, positions, {PointField::scalar("radius", radius)},
                                      bonds, raw));
  ASSERT_NO_THROW(write_particles_vtu(empty_vtu, {}, {}, {}, raw));
  // The default, zlib-compressed: the same values read back by meshio. 70 000 particles make the
  // arrays span several 64 KiB blocks, and the compressed blocks' split among threads is tested too.
  const std::string compressed_vtu = (frames / "compressed.vtu").string();
  const std::string large_vtu = (frames / "large.vtu").string();
  ASSERT_NO_THROW(write_particles_vtu(compressed_vtu, positions, fields, bonds));
  std::vector<Vec3> many(70000);
  std::vector<double> many_values(70000);
  for (std::size_t k = 0; k < many.size(); ++k) {
    const double x = static_cast<double>(k);
    many[k] = Vec3(std::sin(x), x * 1e-3, -x);
    many_values[k] = std::cos(x) * 1e-3;
  }
  ASSERT_NO_THROW(write_particles_vtu(large_vtu, many, {PointField::scalar("value", many_values)}));
  nlohmann::json many_points = nlohmann::json::array();
  for (const Vec3& p : many) many_points.push_back({p.x(), p.y(), p.z()});

  const std::string pvd_path = (dir_ / "particles.pvd").string();
  PvdSeries series(pvd_path);
  EXPECT_TRUE(fs::exists(pvd_path));  // valid (empty) series before the first frame
  series.add_frame(0.0, "frames/particles_000000.vtu");
  series.add_frame(1.0 / 3.0, "frames/particles_000001.vtu");
  EXPECT_EQ(series.frame_count(), 2u);

  nlohmann::json expected = {
      {"vtu",
       {{{"path", fields_vtu}, {"points", points}, {"fields", fields_json}, {"bonds", nlohmann::json::array()}},
        {{"path", bonds_vtu},
         {"points", points},
         {"fields", {fields_json[0]}},
         {"bonds", bonds_json}},
        {{"path", empty_vtu},
         {"points", nlohmann::json::array()},
         {"fields", nlohmann::json::array()},
         {"bonds", nlohmann::json::array()}},
        {{"path", compressed_vtu}, {"points", points}, {"fields", fields_json}, {"bonds", bonds_json},
         {"compressed", true}},
        {{"path", large_vtu},
         {"points", many_points},
         {"fields", {{{"name", "value"}, {"dtype", "float64"}, {"components", 1}, {"values", many_values}}}},
         {"bonds", nlohmann::json::array()},
         {"compressed", true}}}},
      {"pvd",
       {{"path", pvd_path},
        {"frames",
         {{0.0, "frames/particles_000000.vtu"}, {1.0 / 3.0, "frames/particles_000001.vtu"}}}}}};
  const fs::path json_path = dir_ / "expected.json";
  const fs::path script_path = dir_ / "check_vtu.py";
  std::ofstream(json_path) << expected.dump();
  std::ofstream(script_path) << kCheckScript;

  const CommandResult r = run_command(shell_quote(COBEAM_PYTHON) + " " +
                                      shell_quote(script_path.string()) + " " +
                                      shell_quote(json_path.string()));
  ASSERT_NE(r.exit_code, 3) << COBEAM_PYTHON
                            << " cannot import meshio; install it with `apt-get install "
                               "python3-meshio` (Debian's python3, not a pyenv one)\n"
                            << r.output;
  ASSERT_NE(r.exit_code, 127) << "cannot run " << COBEAM_PYTHON
                              << "; install Debian's python3 and `apt-get install python3-meshio`\n"
                              << r.output;
  EXPECT_EQ(r.exit_code, 0) << "the Python read-back check failed (files kept in " << dir_
                            << "):\n"
                            << r.output;
}

TEST_F(VtuWriterTest, UnwritablePathsThrowUserErrorNamingThePath) {
  const std::vector<Vec3> positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const std::string missing = (dir_ / "no_such_dir" / "frame.vtu").string();
  try {
    write_particles_vtu(missing, positions, {});
    ADD_FAILURE() << "writing into a missing directory did not throw";
  } catch (const cobeam::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }

  // The .tmp file can be written but the rename over a directory fails: no .tmp is left.
  const fs::path is_dir = dir_ / "is_a_directory.vtu";
  fs::create_directories(is_dir);
  EXPECT_THROW(write_particles_vtu(is_dir.string(), positions, {}), cobeam::UserError);
  EXPECT_FALSE(fs::exists(is_dir.string() + ".tmp"));

  const std::string missing_pvd = (dir_ / "no_such_dir" / "particles.pvd").string();
  try {
    PvdSeries series(missing_pvd);
    ADD_FAILURE() << "a .pvd in a missing directory did not throw";
  } catch (const cobeam::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(missing_pvd), std::string::npos) << e.what();
  }

  // A failed rewrite throws and does not keep the frame.
  const fs::path sub = dir_ / "sub";
  fs::create_directories(sub);
  PvdSeries series((sub / "particles.pvd").string());
  series.add_frame(0.5, "a.vtu");
  fs::remove_all(sub);
  EXPECT_THROW(series.add_frame(1.0, "b.vtu"), cobeam::UserError);
  EXPECT_EQ(series.frame_count(), 1u);
}

TEST_F(VtuWriterTest, InconsistentArgumentsAreInternalErrors) {
  const std::vector<Vec3> positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const std::vector<double> three = {1, 2, 3};
  const std::vector<double> eighteen(18, 1.0);
  const std::string path = (dir_ / "bad.vtu").string();
  EXPECT_THROW(write_particles_vtu(path, positions, {PointField::scalar("r", three)}),
               cobeam::InternalError);
  const std::vector<double> four(4, 1.0);
  EXPECT_THROW(write_particles_vtu(path, positions, {PointField::flat("r", 2, four)}),
               cobeam::InternalError);  // 2 components is not allowed
  EXPECT_THROW(write_particles_vtu(path, positions,
                                   {PointField::tensor("s", eighteen), PointField::tensor("s", eighteen)}),
               cobeam::InternalError);
  const std::vector<BondLine> bad_bond = {{0, 2}};
  EXPECT_THROW(write_particles_vtu(path, positions, {}, bad_bond), cobeam::InternalError);
  EXPECT_THROW(PvdSeries(path + ".pvd").add_frame(std::nan(""), "x.vtu"), cobeam::InternalError);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

}  // namespace
