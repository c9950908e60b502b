#include "cobeam/damage/spring_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/physics/bond_geometry.hpp"

namespace cobeam {

void write_interface_springs_csv(const std::filesystem::path& path, const Model& m,
                                 const std::vector<double>& break_temperature, const CylinderAxis& axis) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const InterfaceSprings& s = m.springs;
  std::string text =
      "spring,bond,particle_i,particle_j,phase_i,phase_j,x_m,y_m,z_m,radial_distance_m,radial_alignment,"
      "stiffness_N_per_m,critical_opening_m,opening_m,shear_opening_m,max_opening_m,damage,broken,"
      "break_temperature_change_K\n";
  const Vec3 d = axis.direction.normalized();
  for (std::size_t q = 0; q < s.size(); ++q) {
    const std::uint32_t k = s.bond[q], i = b.i[k], j = b.j[k];
    const Vec3 mid0 = 0.5 * (p.initial_position[i] + p.initial_position[j]);
    Vec3 radial = (mid0 - axis.point) - (mid0 - axis.point).dot(d) * d;
    const double r = radial.norm();
    const Vec3 chord0 = (p.initial_position[j] - p.initial_position[i]).normalized();
    const double alignment = r > 0 ? std::abs(chord0.dot(radial / r)) : 0.0;
    SpringState state = s.state[q];  // a copy: evaluating must not advance the damage
    const SpringGeometry g = spring_geometry(p, b, k);
    const SpringResult now = interface_spring_update(g, s.parameters[q], s.shear, state);
    const Vec3 mid = 0.5 * (p.position[i] + p.position[j]);
    text += fmt::format(
        "{},{},{},{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.4f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{}\n", q, k,
        i, j, int(p.phase[i]), int(p.phase[j]), mid.x(), mid.y(), mid.z(), r, alignment,
        s.parameters[q].normal_stiffness, s.parameters[q].critical_opening, now.opening, now.shear_opening,
        s.state[q].max_opening, s.state[q].damage, int(b.broken[k]),
        std::isnan(break_temperature[q]) ? std::string() : fmt::format("{:.6g}", break_temperature[q]));
  }
  write_file_atomically(path, text);
}

}  // namespace cobeam
