#include "cobeam/fem/fem_case.hpp"

#include <algorithm>
#include <cmath>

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

// A periodic cell whose inclusions are mirror-symmetric about its middle plane on each periodic
// axis is mirror-symmetric about its faces too (a mirror and a translation by the period), so the
// faces stay plane under a uniform load: the periodic solution is the one with the near face
// symmetric and the far face plane and free of net force.
void check_mirror_symmetric(const Inclusion& inc, const Box& box, int axis, std::size_t k) {
  const Shape& s = inc.shape;
  const double middle = 0.5 * (box.lo[axis] + box.hi[axis]), tol = 1e-9 * box.size()[axis];
  const bool symmetric = s.kind == ShapeKind::box ? std::abs(s.box.lo[axis] + s.box.hi[axis] - 2.0 * middle) <= tol
                         : s.kind == ShapeKind::cylinder && s.aligned_axis() == axis ? true
                                                                                       : std::abs(s.centre[axis] - middle) <= tol;
  if (!symmetric)
    throw UserError(fmt::format("phases.inclusions[{}]: cobeam fem solves a periodic cell through its mirror planes, so "
                                "each inclusion must be mirror-symmetric about the cell's middle plane {} = {:g} m",
                                k, static_cast<char>('x' + axis), middle));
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
  for (std::size_t k = 0; k < c.inclusions.size(); ++k) check_inclusion(c.inclusions[k], c.box, k);
  for (int f = 0; f < 6; ++f) {
    const int axis = face_axis(f);
    if (s.packing.common.periodic[static_cast<std::size_t>(axis)]) {
      for (std::size_t k = 0; k < c.inclusions.size(); ++k) check_mirror_symmetric(c.inclusions[k], c.box, axis, k);
      (face_is_max(f) ? c.plane : c.symmetric)[static_cast<std::size_t>(f)] = true;
      continue;
    }
    const std::string name(face_names[f]);
    const std::string type = resolved["boundary"][name].value("type", std::string("free"));
    if (type != "free" && type != "symmetric")
      throw UserError(fmt::format("boundary.{}.type = \"{}\": cobeam fem takes free and symmetric faces", name, type));
    c.symmetric[f] = type == "symmetric";
  }
  for (int axis = 0; axis < 3; ++axis)
    if (!c.symmetric[2 * axis] && !c.symmetric[2 * axis + 1])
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
  for (std::size_t k = 0; k < c.inclusions.size(); ++k) {
    const int tag = static_cast<int>(k) + 2;
    geo += shape_geo(c.inclusions[k].shape, c.box, tag);
    tools += fmt::format("{}{}", k ? ", " : "", tag);
  }
  // The inclusions keep their tags through the fragments; what is left of the box is the default phase.
  if (!c.inclusions.empty()) geo += fmt::format("BooleanFragments{{ Volume{{1}}; Delete; }}{{ Volume{{{}}}; Delete; }}\n", tools);
  geo += "rest() = Volume{:};\n";
  if (!c.inclusions.empty()) geo += fmt::format("rest() -= {{{}}};\n", tools);
  geo += "Physical Volume(\"PHASE0\") = rest();\n";
  for (std::size_t ph = 1; ph < c.phases.size(); ++ph) {
    std::string members;
    for (std::size_t k = 0; k < c.inclusions.size(); ++k)
      if (c.inclusions[k].phase == ph) members += fmt::format("{}{}", members.empty() ? "" : ", ", k + 2);
    if (!members.empty()) geo += fmt::format("Physical Volume(\"PHASE{}\") = {{{}}};\n", ph, members);
  }
  // One size everywhere (gmsh otherwise sizes by its own rules below the maximum): a refinement
  // level is then the same mesh, finer.
  geo += fmt::format("Mesh.CharacteristicLengthMin = {0:.17g};\nMesh.CharacteristicLengthMax = {0:.17g};\n"
                     "Mesh.ElementOrder = {1};\n",
                     mesh_size, order);
  return geo;
}

std::string calculix_deck(const Case& c, const std::string& mesh_file,
                          const std::array<std::vector<long>, 6>& face_nodes, const std::vector<long>& all_nodes) {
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
  deck += "*BOUNDARY\n";
  for (int f = 0; f < 6; ++f)
    if (c.symmetric[f] && !face_nodes[f].empty()) deck += fmt::format("F{0}, {1}, {1}\n", f, f / 2 + 1);
  deck += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.\n*STEP\n*STATIC\n*TEMPERATURE\n";
  deck += fmt::format("NALL, {:.12g}\n", c.temperature_change);  // CalculiX reads 20 characters a field
  deck += "*NODE PRINT, NSET=NALL\nU\n*EL PRINT, ELSET=EALL\nS\n*EL PRINT, ELSET=EALL\nEVOL\n*END STEP\n";
  return deck;
}

}  // namespace cobeam::fem
