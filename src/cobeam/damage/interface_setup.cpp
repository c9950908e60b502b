#include "cobeam/damage/interface_setup.hpp"

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {
namespace {

const double pi = 3.14159265358979323846;

// Surface of the inclusion inside the box, m^2, for the shapes where it is exact.
double inclusion_surface(const Inclusion& inc, const Box& box) {
  const Shape& s = inc.shape;
  if (s.kind == ShapeKind::sphere) {
    const bool inside = ((s.centre.array() - s.radius) >= box.lo.array()).all() &&
                        ((s.centre.array() + s.radius) <= box.hi.array()).all();
    if (inside) return 4.0 * pi * s.radius * s.radius;
  } else if (s.kind == ShapeKind::cylinder) {
    const int a = s.aligned_axis();
    if (a >= 0) {
      bool inside = true;
      for (int b : {(a + 1) % 3, (a + 2) % 3})
        inside = inside && s.centre[b] - s.radius >= box.lo[b] && s.centre[b] + s.radius <= box.hi[b];
      if (inside) return 2.0 * pi * s.radius * (box.hi[a] - box.lo[a]);
    }
  }
  throw UserError(
      fmt::format("damage.interface.area = \"auto\" needs the surface of inclusion '{}' inside the box, "
                  "known only for a box-aligned cylinder or a sphere lying inside the box; give "
                  "damage.interface.area (m^2 per spring) or \"beam\"",
                  inc.name));
}

}  // namespace

InterfaceSetupReport make_interface_springs(Model& m, const InterfaceSpringSettings& s,
                                            const std::vector<Inclusion>& inclusions) {
  InterfaceSetupReport report;
  if (!s.enabled) return report;
  Bonds& b = m.bonds;
  const Particles& p = m.particles;
  InterfaceSprings& springs = m.springs;
  springs = InterfaceSprings{};
  springs.shear = s.shear;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (!b.broken[k] && p.phase[b.i[k]] != p.phase[b.j[k]]) springs.bond.push_back(static_cast<std::uint32_t>(k));
  report.springs = springs.size();
  if (springs.empty()) return report;

  double area_per_spring = s.area_value;
  report.area_source = s.area == InterfaceSpringSettings::Area::automatic ? "auto"
                       : s.area == InterfaceSpringSettings::Area::beam    ? "beam"
                                                                          : "given";
  if (s.area == InterfaceSpringSettings::Area::automatic) {
    for (const Inclusion& inc : inclusions) report.interface_area += inclusion_surface(inc, m.box);
    area_per_spring = report.interface_area / static_cast<double>(springs.size());
  }
  const double n = static_cast<double>(springs.size());
  for (std::uint32_t k : springs.bond) {
    const double a = b.section_radius[k];
    const double area = s.area == InterfaceSpringSettings::Area::beam ? pi * a * a : area_per_spring;
    double k0 = s.stiffness.value_or(b.axial_stiffness[k]);
    double uc = 0;
    if (s.critical_opening) {
      uc = *s.critical_opening;
    } else if (s.fracture_energy) {
      uc = *s.fracture_energy / (2.5 * *s.strength);
      k0 = 2.5 * *s.strength * *s.strength * area / *s.fracture_energy;
    } else {
      uc = *s.strength * area / k0;
    }
    // k_t / k_n of the beam: (12 E I / L0^3) / (E A / L0) = 6 (2 E I / L0) / (L0^2 k_n).
    const double shear_ratio =
        6.0 * b.bending_stiffness[k] / (b.rest_length[k] * b.rest_length[k] * b.axial_stiffness[k]);
    SpringParameters q{k0, s.shear == InterfaceShear::none ? 0.0 : k0 * shear_ratio, uc, s.decay_ratio * uc,
                       s.break_ratio * uc};
    springs.parameters.push_back(q);
    springs.state.push_back({});
    b.law[k] = spring_law;
    b.axial_stiffness[k] = k0;  // the thermal-work pass reads it
    report.mean_area += area / n;
    report.mean_stiffness += k0 / n;
    report.mean_critical_opening += uc / n;
    report.mean_peak_force += k0 * uc / n;
    report.total_fracture_work += spring_fracture_work(q);
  }
  springs.dissipated.assign(springs.size(), 0.0);
  return report;
}

}  // namespace cobeam
