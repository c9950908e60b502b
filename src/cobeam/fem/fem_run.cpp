#include "cobeam/fem/fem_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/fem/fem_case.hpp"
#include "cobeam/fem/fem_files.hpp"

namespace cobeam::fem {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

// Runs `command` in `dir`, its output to `log`; a missing program or a failure is a UserError.
void run_tool(const std::string& program, const std::string& command, const fs::path& dir, const std::string& log) {
  if (std::system(fmt::format("command -v {} > /dev/null 2>&1", program).c_str()) != 0)
    throw UserError(fmt::format("cobeam fem needs {} (Debian: apt-get install {}; scripts/install-deps.sh installs it)",
                                program, program == "ccx" ? "calculix-ccx" : program));
  const std::string line = fmt::format("cd '{}' && {} > {} 2>&1", dir.string(), command, log);
  if (std::system(line.c_str()) != 0)
    throw UserError(fmt::format("{} failed: see {}", program, (dir / log).string()));
}

// The nodes on each face of the box (within 1e-9 of its edge).
std::array<std::vector<long>, 6> face_nodes(const Mesh& mesh, const Box& box) {
  std::array<std::vector<long>, 6> faces;
  const double tol = 1e-9 * box.size().maxCoeff();
  for (std::size_t k = 0; k < mesh.node_id.size(); ++k)
    for (int f = 0; f < 6; ++f) {
      const int axis = f / 2;
      const double plane = f % 2 ? box.hi[axis] : box.lo[axis];
      if (std::abs(mesh.node_position[k][axis] - plane) <= tol) faces[f].push_back(mesh.node_id[k]);
    }
  return faces;
}

// The mean normal displacement of each face over its area: on each element face lying in the
// plane, the integral of the quadratic interpolation (the mid-edge nodes carry a third of the
// triangle's area each; the vertices, of a linear element, a third each).
std::array<double, 6> face_displacement(const Mesh& mesh, const Results& r, const Box& box) {
  static constexpr int faces[4][3] = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}};
  // The mid-edge node of the vertices (a, b) in C3D10's order: 01, 12, 20, 03, 13, 23.
  auto mid = [](int a, int b) {
    static constexpr int edge[4][4] = {{-1, 4, 6, 7}, {4, -1, 5, 8}, {6, 5, -1, 9}, {7, 8, 9, -1}};
    return edge[a][b];
  };
  std::array<double, 6> sum{}, area{};
  const double tol = 1e-9 * box.size().maxCoeff();
  for (const Mesh::Element& e : mesh.elements)
    for (const auto& tri : faces) {
      const Vec3 a = mesh.position(e.nodes[tri[0]]);
      const Vec3 b = mesh.position(e.nodes[tri[1]]);
      const Vec3 c = mesh.position(e.nodes[tri[2]]);
      for (int f = 0; f < 6; ++f) {
        const int axis = f / 2;
        const double plane = f % 2 ? box.hi[axis] : box.lo[axis];
        if (std::abs(a[axis] - plane) > tol || std::abs(b[axis] - plane) > tol || std::abs(c[axis] - plane) > tol)
          continue;
        const double A = 0.5 * (b - a).cross(c - a).norm();
        double u = 0;
        if (e.node_count == 10)
          for (int k = 0; k < 3; ++k) u += r.displacement.at(e.nodes[mid(tri[k], tri[(k + 1) % 3])])[axis] / 3;
        else
          for (int k = 0; k < 3; ++k) u += r.displacement.at(e.nodes[tri[k]])[axis] / 3;
        sum[f] += A * u;
        area[f] += A;
      }
    }
  std::array<double, 6> out{};
  for (int f = 0; f < 6; ++f) out[f] = area[f] > 0 ? sum[f] / area[f] : 0.0;
  return out;
}

// The displacement at barycentric coordinates `b` of an element: quadratic (C3D10, vertices
// L (2L - 1), mid-edge nodes 4 L_a L_b in the order 01, 12, 20, 03, 13, 23) or linear.
Vec3 displacement_at(const Mesh::Element& e, const Results& r, const std::array<double, 4>& b) {
  auto u = [&](int k) { return r.displacement.at(e.nodes[k]); };
  Vec3 out = Vec3::Zero();
  if (e.node_count != 10) {
    for (int k = 0; k < 4; ++k) out += b[k] * u(k);
    return out;
  }
  static constexpr int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
  for (int k = 0; k < 4; ++k) out += b[k] * (2 * b[k] - 1) * u(k);
  for (int k = 0; k < 6; ++k) out += 4 * b[edge[k][0]] * b[edge[k][1]] * u(4 + k);
  return out;
}

// The mean displacement along `axis` over the plane x_axis = p, exact for the element's
// interpolation: each tetrahedron the plane cuts gives a triangle or a quadrilateral (its corners
// on the cut edges, in barycentric coordinates), split into triangles, each integrated by its edge
// midpoints (exact for a quadratic).
double plane_mean_displacement(const Mesh& mesh, const Results& r, int axis, double p) {
  using Bary = std::array<double, 4>;
  double sum = 0, area = 0;
  for (const Mesh::Element& e : mesh.elements) {
    std::array<Vec3, 4> v;
    std::array<double, 4> side;
    for (int k = 0; k < 4; ++k) v[k] = mesh.position(e.nodes[k]), side[k] = v[k][axis] - p;
    std::vector<Bary> corners;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if ((side[a] < 0) != (side[b] < 0)) {
          const double t = side[a] / (side[a] - side[b]);
          Bary bary{};
          bary[a] = 1 - t, bary[b] = t;
          corners.push_back(bary);
        }
    if (corners.size() < 3) continue;
    auto at = [&](const Bary& b) { return b[0] * v[0] + b[1] * v[1] + b[2] * v[2] + b[3] * v[3]; };
    if (corners.size() == 4) {  // a quadrilateral: order its corners around their centre
      Vec3 centre = Vec3::Zero();
      for (const Bary& c : corners) centre += at(c) / 4;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      std::sort(corners.begin(), corners.end(), [&](const Bary& c1, const Bary& c2) {
        const Vec3 d1 = at(c1) - centre, d2 = at(c2) - centre;
        return std::atan2(d1[w], d1[u]) < std::atan2(d2[w], d2[u]);
      });
    }
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
      const std::array<Bary, 3> tri{corners[0], corners[k], corners[k + 1]};
      const double A = 0.5 * (at(tri[1]) - at(tri[0])).cross(at(tri[2]) - at(tri[0])).norm();
      double mean = 0;
      for (int m = 0; m < 3; ++m) {
        Bary mid;
        for (int q = 0; q < 4; ++q) mid[q] = 0.5 * (tri[m][q] + tri[(m + 1) % 3][q]);
        mean += displacement_at(e, r, mid)[axis] / 3;
      }
      sum += A * mean;
      area += A;
    }
  }
  COBEAM_VERIFY(area > 0, "the plane x_" << axis << " = " << p << " cuts no element of the mesh");
  return sum / area;
}

// The CTE per axis as a DEM run measures it: the mean displacement on the mean centre planes of
// its face layers, (L - l) / 2 inside each face (l the DEM's gauge length: a packing's layers are
// alike at both ends), over the gauge length.
Vec3 gauge_cte(const Mesh& mesh, const Results& r, const Case& c, const Vec3& gauge) {
  Vec3 cte;
  for (int a = 0; a < 3; ++a) {
    const double inset = 0.5 * (c.box.size()[a] - gauge[a]);
    const double u_lo = plane_mean_displacement(mesh, r, a, c.box.lo[a] + inset);
    const double u_hi = plane_mean_displacement(mesh, r, a, c.box.hi[a] - inset);
    cte[a] = (u_hi - u_lo) / (gauge[a] * c.temperature_change);
  }
  return cte;
}

// The share of a tetrahedron (its vertices) inside the sphere: 1 when every vertex is in it (a
// sphere is convex), else the share of the 84 points of its barycentric lattice of order 6 that are.
double share_inside(const std::array<Vec3, 4>& v, const Vec3& at, double radius) {
  int in_vertices = 0;
  for (const Vec3& x : v) in_vertices += (x - at).norm() <= radius;
  if (in_vertices == 4) return 1.0;
  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& x : v) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  if (((at.array() - radius) > hi.array()).any() || ((at.array() + radius) < lo.array()).any()) return 0.0;
  constexpr int n = 6;
  int inside = 0, total = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      for (int k = 0; i + j + k <= n; ++k) {
        const int l = n - i - j - k;
        const Vec3 x = (i * v[0] + j * v[1] + k * v[2] + l * v[3]) / n;
        inside += (x - at).norm() <= radius;
        ++total;
      }
  return static_cast<double>(inside) / total;
}

// The volume-weighted mean stress over the sphere of `radius` about `at`: each element's mean
// stress weighted by its volume inside the sphere (share_inside), so that the sphere's edge does
// not jump by whole elements from one mesh to the next.
json probe_json(const Mesh& mesh, const Results& r, const Vec3& at, double radius) {
  Mat3 sum = Mat3::Zero();
  double volume = 0;
  std::size_t count = 0;
  for (const Mesh::Element& e : mesh.elements) {
    std::array<Vec3, 4> corners;
    for (int k = 0; k < 4; ++k) corners[k] = mesh.position(e.nodes[k]);
    const double share = share_inside(corners, at, radius);
    if (share == 0) continue;
    const double v = share * r.volume.at(e.id);
    sum += v * r.stress.at(e.id);
    volume += v;
    ++count;
  }
  json j = {{"position", {at.x(), at.y(), at.z()}}, {"radius", radius}, {"elements", count}};
  if (count == 0) return j;
  const Mat3 s = sum / volume;
  j["trace"] = s.trace();
  j["mean_stress"] = s.trace() / 3;
  j["tensor"] = {{"xx", s(0, 0)}, {"yy", s(1, 1)}, {"zz", s(2, 2)}, {"xy", s(0, 1)}, {"xz", s(0, 2)}, {"yz", s(1, 2)}};
  return j;
}

// The mean particle diameter of the case's packing, for the probes' radii: from the LS keys
// (particles, target fraction) as d = (6 phi V / (pi N))^(1/3), else one twentieth of the box.
double estimated_diameter(const json& resolved, const Box& box) {
  const json& ls = resolved["packing"].value("ls", json::object());
  if (resolved["packing"].value("source", std::string()) == "lubachevsky_stillinger" && ls.contains("particles"))
    return std::cbrt(6 * ls.value("target_fraction", 0.6) * box.volume() / (M_PI * ls["particles"].get<double>()));
  return box.size().minCoeff() / 20;
}

// One mesh size: meshes, solves and measures in `dir`; the values of summary.json that depend on it.
// The axis (0-2) of the first inclusion along a box axis, the fibre's, or -1 without one.
int fibre_axis(const Case& c) {
  for (const Inclusion& inc : c.inclusions)
    if (const int a = inc.shape.aligned_axis(); a >= 0) return a;
  return -1;
}

// The CTE along the fibre's axis `a` and across it, relative to the matrix's.
void add_fibre_ratios(json& j, const Case& c, const Vec3& cte, int a) {
  const double alpha = c.phases[0].cte;
  j["cte_axial_relative"] = cte[a] / alpha;
  j["cte_transverse_relative"] = 0.5 * (cte[(a + 1) % 3] + cte[(a + 2) % 3]) / alpha;
}

json solve_level(const Case& c, const RunSettings& s, double h, int order, double diameter,
                 const std::optional<Vec3>& gauge, const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "model.geo") << gmsh_geometry(c, h, order);
  log::info("fem: meshing with gmsh (at most {:.4g} m between nodes, order {})", h, order);
  run_tool("gmsh", "gmsh -3 model.geo -format inp -o mesh.inp", dir, "gmsh.log");
  const Mesh mesh = read_mesh(dir / "mesh.inp");
  const auto faces = face_nodes(mesh, c.box);
  std::ofstream(dir / "job.inp") << calculix_deck(c, "mesh.inp", faces, mesh.node_id,
                                                  periodic_equations(c, mesh.node_id, mesh.node_position));
  log::info("fem: {} nodes, {} elements; solving with CalculiX", mesh.node_id.size(), mesh.elements.size());
  run_tool("ccx", "ccx -i job", dir, "ccx.log");
  const Results r = read_results(dir / "job.dat");

  json j;
  j["mesh"] = {{"nodes", mesh.node_id.size()}, {"elements", mesh.elements.size()}, {"size", h}, {"order", order}};
  const std::array<double, 6> u = face_displacement(mesh, r, c.box);
  for (int f = 0; f < 6; ++f) j["face_displacement"][std::string(face_names[f])] = u[f];
  const Vec3 size = c.box.size();
  Vec3 cte;
  for (int a = 0; a < 3; ++a) cte[a] = (u[2 * a + 1] - u[2 * a]) / (size[a] * c.temperature_change);
  j["cte"] = {{"x", cte.x()}, {"y", cte.y()}, {"z", cte.z()}};
  const int axis = fibre_axis(c);
  if (axis >= 0) {
    j["axial_axis"] = std::string(1, "xyz"[axis]);
    add_fibre_ratios(j, c, cte, axis);
  }
  if (gauge) {
    const Vec3 g = gauge_cte(mesh, r, c, *gauge);
    j["at_gauge"]["gauge_length"] = {gauge->x(), gauge->y(), gauge->z()};
    j["at_gauge"]["cte"] = {{"x", g.x()}, {"y", g.y()}, {"z", g.z()}};
    if (axis >= 0) add_fibre_ratios(j["at_gauge"], c, g, axis);
  }
  for (const ProbeSettings& p : s.probes)
    j["probes"][p.name] = probe_json(mesh, r, p.position, p.radius_diameters * diameter);
  return j;
}

// The largest relative change between two levels of the CTEs and the probes' traces; a value
// near zero is compared against 1e-6 of its scale (the largest alpha; E alpha dT) instead of itself.
double level_change(const Case& c, const json& coarse, const json& fine) {
  double alpha = 0, stress = 0;
  for (const Phase& p : c.phases) {
    alpha = std::max(alpha, std::abs(p.cte));
    stress = std::max(stress, std::abs(p.youngs_modulus * p.cte * c.temperature_change));
  }
  double worst = 0;
  auto compare = [&](const json& a, const json& b, double scale) {
    if (a.is_number() && b.is_number())
      worst = std::max(worst, std::abs(a.get<double>() - b.get<double>()) /
                                  std::max(std::abs(b.get<double>()), 1e-6 * scale));
  };
  for (const char* axis : {"x", "y", "z"}) compare(coarse["cte"][axis], fine["cte"][axis], alpha);
  if (fine.contains("probes"))
    for (auto it = fine["probes"].begin(); it != fine["probes"].end(); ++it)
      compare(coarse["probes"][it.key()].value("trace", json()), it.value().value("trace", json()), stress);
  return worst;
}

}  // namespace

json run(const RunSettings& s, const json& resolved, const Options& o, const fs::path& out) {
  const auto start = std::chrono::steady_clock::now();
  const Case c = make_case(s, resolved);
  const double h = o.mesh_size > 0 ? o.mesh_size : c.box.size().minCoeff() / 20;
  const double d = o.probe_diameter > 0 ? o.probe_diameter : estimated_diameter(resolved, c.box);
  fs::create_directories(out);
  fs::remove(out / "summary.json");
  // Without refinement, one level in the folder itself; with it, level_K/ per size, each 1.25
  // times finer (about twice the elements), until the values change by less than the tolerance.
  json level = solve_level(c, s, h, o.order, d, o.gauge_length, o.refine_levels > 1 ? out / "level_0" : out);
  // Converged after two refinements in a row that each change the values by less than the
  // tolerance (one small change can be a coincidence of two meshes).
  json levels = json::array({level});
  int settled = 0;
  for (int k = 1; k < o.refine_levels && settled < 2; ++k) {
    json finer =
        solve_level(c, s, h / std::pow(1.25, k), o.order, d, o.gauge_length, out / fmt::format("level_{}", k));
    const double change = level_change(c, level, finer);
    finer["change_from_previous"] = change;
    log::info("fem: level {}: the CTEs and probes changed by at most {:.3g} %", k, 100 * change);
    settled = change < o.refine_tolerance ? settled + 1 : 0;
    level = finer;
    levels.push_back(level);
  }
  const bool converged = settled >= 2;
  json j = level;
  j["solver"] = "fem";
  j["version"] = COBEAM_VERSION;
  j["temperature_change"] = c.temperature_change;
  j["probe_diameter"] = d;
  if (o.refine_levels > 1) {
    for (json& l : levels) l.erase("face_displacement");
    j["refinement"] = {{"levels", levels}, {"tolerance", o.refine_tolerance}, {"converged", converged}};
    if (!converged)
      log::warn("fem: after {} levels the values still changed by more than {:g} %", levels.size(),
                100 * o.refine_tolerance);
  }
  j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  j["case"] = resolved;
  write_json_atomically(out / "summary.json", j);
  return j;
}

}  // namespace cobeam::fem
