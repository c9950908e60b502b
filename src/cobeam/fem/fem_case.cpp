#include "cobeam/fem/fem_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam::fem {
namespace {

using nlohmann::json;

// A cylinder along a box axis whose section lies inside the box: gmsh draws it from face to face.
void check_inclusion(const Inclusion& inc, const Box& box, std::size_t k) {
  const Shape& s = inc.shape;
  const std::string key = fmt::format("phases.inclusions[{}]", k);
  switch (s.kind) {
    case ShapeKind::cylinder: {
      const int axis = s.aligned_axis();
      if (axis < 0) throw UserError(key + ": cobeam fem meshes cylinders along a box axis only");
      for (int a : {(axis + 1) % 3, (axis + 2) % 3})
        if (s.centre[a] - s.radius < box.lo[a] || s.centre[a] + s.radius > box.hi[a])
          throw UserError(key + ": cobeam fem needs the cylinder's section inside the box");
      return;
    }
    case ShapeKind::sphere:
      for (int a = 0; a < 3; ++a)
        if (s.centre[a] - s.radius < box.lo[a] || s.centre[a] + s.radius > box.hi[a])
          throw UserError(key + ": cobeam fem needs the sphere inside the box");
      return;
    case ShapeKind::box:
      for (int a = 0; a < 3; ++a)
        if (s.box.lo[a] < box.lo[a] || s.box.hi[a] > box.hi[a])
          throw UserError(key + ": cobeam fem needs the box inclusion inside the box");
      return;
  }
}

// Whether every inclusion is the same on each plane normal to axis a (so is the periodic solution).
bool invariant_along(const std::vector<Inclusion>& inclusions, const Box& box, int a) {
  return std::all_of(inclusions.begin(), inclusions.end(), [&](const Inclusion& inc) {
    const Shape& s = inc.shape;
    if (s.kind == ShapeKind::cylinder) return s.aligned_axis() == a;
    if (s.kind == ShapeKind::box) return s.box.lo[a] <= box.lo[a] && s.box.hi[a] >= box.hi[a];
    return false;
  });
}

double final_temperature(const json& temperature) {
  if (temperature.value("source", std::string()) != "uniform")
    throw UserError("temperature.source: cobeam fem takes a uniform temperature history (its final value)");
  if (temperature.contains("ramp_to")) return temperature["ramp_to"].get<double>();
  if (temperature.contains("table") && !temperature["table"].empty())
    return temperature["table"].back()[1].get<double>();
  throw UserError("temperature: cobeam fem needs temperature.ramp_to or temperature.table");
}

std::string shape_geo(const Shape& s, const Box& box, int tag) {
  switch (s.kind) {
    case ShapeKind::cylinder: {
      const int axis = s.aligned_axis();
      Vec3 start = s.centre, extent = Vec3::Zero();
      start[axis] = box.lo[axis];
      extent[axis] = box.hi[axis] - box.lo[axis];
      return fmt::format("Cylinder({}) = {{{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", tag,
                         start.x(), start.y(), start.z(), extent.x(), extent.y(), extent.z(), s.radius);
    }
    case ShapeKind::sphere:
      return fmt::format("Sphere({}) = {{{:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", tag, s.centre.x(), s.centre.y(),
                         s.centre.z(), s.radius);
    case ShapeKind::box: {
      const Vec3 size = s.box.size();
      return fmt::format("Box({}) = {{{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", tag, s.box.lo.x(),
                         s.box.lo.y(), s.box.lo.z(), size.x(), size.y(), size.z());
    }
  }
  return {};
}

// gmsh: every surface on the far face of axis a meshed as the translate of the near-face surface
// with the same bounding box shifted by the cell length (the face may be cut into several pieces
// by the inclusions).
std::string periodic_surfaces_geo(const Box& box, int a) {
  const Vec3 size = box.size();
  const double e = 1e-6 * size.maxCoeff();
  Vec3 lo = box.lo - Vec3::Constant(e), hi = box.hi + Vec3::Constant(e);
  hi[a] = box.lo[a] + e;
  Vec3 shift = Vec3::Zero();
  shift[a] = size[a];
  std::string g = fmt::format("e = {:.17g};\n", e);
  g += fmt::format("near() = Surface In BoundingBox{{{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", lo.x(),
                   lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  g += "For i In {0:#near()-1}\n  b() = BoundingBox Surface{near(i)};\n";
  g += fmt::format("  far() = Surface In BoundingBox{{b(0)-e+{0:.17g}, b(1)-e+{1:.17g}, b(2)-e+{2:.17g}, "
                   "b(3)+e+{0:.17g}, b(4)+e+{1:.17g}, b(5)+e+{2:.17g}}};\n",
                   shift.x(), shift.y(), shift.z());
  g += "  For j In {0:#far()-1}\n    f() = BoundingBox Surface{far(j)};\n";
  g += fmt::format("    f({0}) -= {1:.17g}; f({2}) -= {1:.17g};\n", a, size[a], a + 3);
  g += "    If (Fabs(f(0)-b(0)) < e && Fabs(f(1)-b(1)) < e && Fabs(f(2)-b(2)) < e && Fabs(f(3)-b(3)) < e && "
       "Fabs(f(4)-b(4)) < e && Fabs(f(5)-b(5)) < e)\n";
  g += fmt::format("      Periodic Surface{{far(j)}} = {{near(i)}} Translate{{{:.17g}, {:.17g}, {:.17g}}};\n", shift.x(),
                   shift.y(), shift.z());
  g += "    EndIf\n  EndFor\nEndFor\n";
  return g;
}

// CalculiX reads at most 16 entries a line.
void append_list(std::string& out, const std::vector<long>& ids) {
  for (std::size_t k = 0; k < ids.size(); ++k) out += fmt::format("{}{}", ids[k], (k + 1) % 16 == 0 || k + 1 == ids.size() ? "\n" : ", ");
}

}  // namespace

Case make_case(const RunSettings& s, const json& resolved) {
  Case c;
  c.box = s.packing.common.box;
  for (const Material& m : s.materials) {
    if (!m.youngs_modulus || !m.poisson_ratio)
      throw UserError(fmt::format("materials.{}: cobeam fem needs the macroscopic youngs_modulus and poisson_ratio",
                                  m.name));
    c.phases.push_back({m.name, *m.youngs_modulus, *m.poisson_ratio, m.cte});
  }
  c.inclusions = s.inclusions;
  for (std::size_t k = 0; k < c.inclusions.size(); ++k)
    if (!any_periodic(s.packing.common.periodic)) check_inclusion(c.inclusions[k], c.box, k);
  c.periodic = s.packing.common.periodic;
  for (int a = 0; a < 3; ++a) {
    const auto aa = static_cast<std::size_t>(a);
    if (!c.periodic[aa] || !invariant_along(c.inclusions, c.box, a)) continue;
    c.periodic[aa] = false;
    c.symmetric[2 * aa] = c.plane[2 * aa + 1] = true;
  }
  for (int f = 0; f < 6; ++f) {
    const int axis = face_axis(f);
    if (s.packing.common.periodic[static_cast<std::size_t>(axis)]) continue;
    const std::string name(face_names[f]);
    const std::string type = resolved["boundary"][name].value("type", std::string("free"));
    if (type != "free" && type != "symmetric")
      throw UserError(fmt::format("boundary.{}.type = \"{}\": cobeam fem takes free and symmetric faces", name, type));
    c.symmetric[f] = type == "symmetric";
  }
  for (int axis = 0; axis < 3; ++axis)
    if (!c.periodic[static_cast<std::size_t>(axis)] && !c.symmetric[2 * axis] && !c.symmetric[2 * axis + 1])
      throw UserError(fmt::format("boundary: cobeam fem needs a symmetric face normal to {} (else the body can move "
                                  "freely along it)",
                                  "xyz"[axis]));
  c.temperature_change = final_temperature(resolved["temperature"]);
  return c;
}

std::string gmsh_geometry(const Case& c, double mesh_size, int order) {
  COBEAM_VERIFY(mesh_size > 0 && (order == 1 || order == 2), "mesh " << mesh_size << ", order " << order);
  std::string geo = "// written by cobeam fem\nSetFactory(\"OpenCASCADE\");\n";
  const Vec3 size = c.box.size();
  geo += fmt::format("Box(1) = {{{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", c.box.lo.x(), c.box.lo.y(),
                     c.box.lo.z(), size.x(), size.y(), size.z());
  std::string tools;
  // A periodic cell's inclusions may cross its faces: each is cut to the box (a copy of it, tag
  // `clip`) so that only the part inside is meshed; its images bring the rest.
  const int clip = static_cast<int>(c.inclusions.size()) + 2;
  if (c.periodic_any())
    geo += fmt::format("Box({}) = {{{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}}};\n", clip, c.box.lo.x(),
                       c.box.lo.y(), c.box.lo.z(), size.x(), size.y(), size.z());
  for (std::size_t k = 0; k < c.inclusions.size(); ++k) {
    const int tag = static_cast<int>(k) + 2;
    geo += shape_geo(c.inclusions[k].shape, c.box, tag);
    if (c.periodic_any())
      geo += fmt::format("inclusion_{0}() = BooleanIntersection{{ Volume{{{1}}}; Delete; }}{{ Volume{{{2}}}; }};\n", k,
                         tag, clip);
    else
      geo += fmt::format("inclusion_{}() = {{{}}};\n", k, tag);
    tools += fmt::format("{}inclusion_{}()", k ? ", " : "", k);
  }
  if (c.periodic_any()) geo += fmt::format("Recursive Delete {{ Volume{{{}}}; }}\n", clip);
  // The inclusions keep their tags through the fragments; what is left of the box is the default phase.
  if (!c.inclusions.empty()) geo += fmt::format("BooleanFragments{{ Volume{{1}}; Delete; }}{{ Volume{{{}}}; Delete; }}\n", tools);
  geo += "rest() = Volume{:};\n";
  if (!c.inclusions.empty()) geo += fmt::format("rest() -= {{{}}};\n", tools);
  geo += "Physical Volume(\"PHASE0\") = rest();\n";
  for (std::size_t ph = 1; ph < c.phases.size(); ++ph) {
    std::string members;
    for (std::size_t k = 0; k < c.inclusions.size(); ++k)
      if (c.inclusions[k].phase == ph) members += fmt::format("{}inclusion_{}()", members.empty() ? "" : ", ", k);
    if (!members.empty()) geo += fmt::format("Physical Volume(\"PHASE{}\") = {{{}}};\n", ph, members);
  }
  for (int a = 0; a < 3; ++a)
    if (c.periodic[static_cast<std::size_t>(a)]) geo += periodic_surfaces_geo(c.box, a);
  // One size everywhere (gmsh otherwise sizes by its own rules below the maximum): a refinement
  // level is then the same mesh, finer.
  geo += fmt::format("Mesh.CharacteristicLengthMin = {0:.17g};\nMesh.CharacteristicLengthMax = {0:.17g};\n"
                     "Mesh.ElementOrder = {1};\n",
                     mesh_size, order);
  return geo;
}

std::string calculix_deck(const Case& c, const std::string& mesh_file,
                          const std::array<std::vector<long>, 6>& face_nodes, const std::vector<long>& all_nodes,
                          const std::string& periodic) {
  std::string deck = "** written by cobeam fem\n*INCLUDE, INPUT=" + mesh_file + "\n*NSET, NSET=NALL\n";
  append_list(deck, all_nodes);
  for (int f = 0; f < 6; ++f) {
    if (!c.symmetric[f] || face_nodes[f].empty()) continue;
    deck += fmt::format("*NSET, NSET=F{}\n", f);
    append_list(deck, face_nodes[f]);
  }
  // A plane face: each node's normal displacement equals the face's first node's.
  for (int f = 0; f < 6; ++f) {
    if (!c.plane[f] || face_nodes[f].size() < 2) continue;
    deck += "*EQUATION\n";
    const int dof = f / 2 + 1;
    for (std::size_t k = 1; k < face_nodes[f].size(); ++k)
      deck += fmt::format("2\n{}, {}, 1., {}, {}, -1.\n", face_nodes[f][k], dof, face_nodes[f][0], dof);
  }
  deck += periodic;
  std::string sets = "PHASE0";
  for (std::size_t ph = 0; ph < c.phases.size(); ++ph) {
    const bool meshed = ph == 0 || std::any_of(c.inclusions.begin(), c.inclusions.end(),
                                               [&](const Inclusion& inc) { return inc.phase == ph; });
    if (!meshed) continue;
    if (ph > 0) sets += fmt::format(", PHASE{}", ph);
    deck += fmt::format("*MATERIAL, NAME=M{0}\n*ELASTIC\n{1:.12g}, {2:.12g}\n*EXPANSION, ZERO=0.\n{3:.12g}\n"
                        "*SOLID SECTION, ELSET=PHASE{0}, MATERIAL=M{0}\n",
                        ph, c.phases[ph].youngs_modulus, c.phases[ph].poisson_ratio, c.phases[ph].cte);
  }
  deck += "*ELSET, ELSET=EALL\n" + sets + "\n";
  if (std::any_of(c.symmetric.begin(), c.symmetric.end(), [](bool b) { return b; })) deck += "*BOUNDARY\n";
  for (int f = 0; f < 6; ++f)
    if (c.symmetric[f] && !face_nodes[f].empty()) deck += fmt::format("F{0}, {1}, {1}\n", f, f / 2 + 1);
  deck += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.\n*STEP\n*STATIC\n*TEMPERATURE\n";
  deck += fmt::format("NALL, {:.12g}\n", c.temperature_change);  // CalculiX reads 20 characters a field
  deck += "*NODE PRINT, NSET=NALL\nU\n*EL PRINT, ELSET=EALL\nS\n*EL PRINT, ELSET=EALL\nEVOL\n*END STEP\n";
  return deck;
}

namespace {

// Node lookup by position, within `tol`: a grid of cells `tol` wide, the 27 around a point searched.
class NodeFinder {
 public:
  NodeFinder(const std::vector<Vec3>& x, const Vec3& origin, double tol) : x_(x), origin_(origin), tol_(tol) {
    for (std::size_t k = 0; k < x.size(); ++k) cells_[cell(x[k])].push_back(k);
  }
  /// The index of the node within tol of p, or -1.
  long find(const Vec3& p) const {
    const auto c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second)
            if ((x_[k] - p).norm() <= tol_) return static_cast<long>(k);
        }
    return -1;
  }

 private:
  std::array<long long, 3> cell(const Vec3& p) const {
    return {std::llround((p.x() - origin_.x()) / tol_), std::llround((p.y() - origin_.y()) / tol_),
            std::llround((p.z() - origin_.z()) / tol_)};
  }
  const std::vector<Vec3>& x_;
  Vec3 origin_;
  double tol_;
  std::map<std::array<long long, 3>, std::vector<std::size_t>> cells_;
};

}  // namespace

std::string periodic_equations(const Case& c, const std::vector<long>& id, const std::vector<Vec3>& x) {
  if (!c.periodic_any()) return {};
  const Vec3 size = c.box.size();
  const double tol = 1e-7 * size.maxCoeff();
  const NodeFinder nodes(x, c.box.lo, tol);
  auto far = [&](std::size_t k, int a) {
    return c.periodic[static_cast<std::size_t>(a)] && std::abs(x[k][a] - c.box.hi[a]) <= tol;
  };
  // On a face of a non-periodic axis d with a condition, u_d is set by that condition.
  auto held = [&](std::size_t k, int d) {
    const bool at_lo = std::abs(x[k][d] - c.box.lo[d]) <= tol, at_hi = std::abs(x[k][d] - c.box.hi[d]) <= tol;
    return (at_lo && (c.symmetric[2 * d] || c.plane[2 * d])) || (at_hi && (c.symmetric[2 * d + 1] || c.plane[2 * d + 1]));
  };
  auto image_of = [&](std::size_t k) {
    Vec3 p = x[k];
    for (int a = 0; a < 3; ++a)
      if (far(k, a)) p[a] -= size[a];
    const long m = nodes.find(p);
    if (m < 0)
      throw UserError(fmt::format("cobeam fem: node {} at ({:.9g}, {:.9g}, {:.9g}) on a periodic face has no image on "
                                  "the opposite face: gmsh did not mesh the cell periodically (see gmsh.log)",
                                  id[k], x[k].x(), x[k].y(), x[k].z()));
    return static_cast<std::size_t>(m);
  };
  // Per periodic axis, the reference pair: the far-face node nearest the face's centre that lies on
  // no other far face, and its image.
  std::array<long, 3> ref_far{-1, -1, -1}, ref_near{-1, -1, -1};
  for (int a = 0; a < 3; ++a) {
    if (!c.periodic[static_cast<std::size_t>(a)]) continue;
    Vec3 centre = 0.5 * (c.box.lo + c.box.hi);
    centre[a] = c.box.hi[a];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!far(k, a) || far(k, (a + 1) % 3) || far(k, (a + 2) % 3)) continue;
      if (const double d = (x[k] - centre).norm(); d < best) best = d, ref_far[a] = static_cast<long>(k);
    }
    COBEAM_VERIFY(ref_far[a] >= 0, "no node on the far face of axis " << a);
    ref_near[a] = static_cast<long>(image_of(static_cast<std::size_t>(ref_far[a])));
  }
  std::string out = "*EQUATION\n";
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!far(k, 0) && !far(k, 1) && !far(k, 2)) continue;
    const std::size_t m = image_of(k);
    for (int d = 0; d < 3; ++d) {
      const auto ad = static_cast<std::size_t>(d);
      if (far(k, d) && static_cast<long>(k) == ref_far[ad]) continue;  // the reference's own stretch: free
      if (held(k, d)) continue;  // a symmetric or plane face of axis d sets it (and its image's)
      if (far(k, d))
        out += fmt::format("4\n{}, {}, 1., {}, {}, -1., {}, {}, -1., {}, {}, 1.\n", id[k], d + 1, id[m], d + 1,
                           id[static_cast<std::size_t>(ref_far[ad])], d + 1, id[static_cast<std::size_t>(ref_near[ad])],
                           d + 1);
      else
        out += fmt::format("2\n{}, {}, 1., {}, {}, -1.\n", id[k], d + 1, id[m], d + 1);
    }
  }
  // The translations along the periodic axes: held at the near corner.
  const long corner = nodes.find(c.box.lo);
  COBEAM_VERIFY(corner >= 0, "no mesh node at the box's corner");
  out += "*BOUNDARY\n";
  for (int a = 0; a < 3; ++a)
    if (c.periodic[static_cast<std::size_t>(a)]) out += fmt::format("{0}, {1}, {1}\n", id[static_cast<std::size_t>(corner)], a + 1);
  return out;
}

}  // namespace cobeam::fem
