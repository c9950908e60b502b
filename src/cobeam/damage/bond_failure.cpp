#include "cobeam/damage/bond_failure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cobeam {

std::vector<double> rankine_strengths(const Model& m, const BondFailureSettings& s) {
  const double never = std::numeric_limits<double>::infinity();
  std::vector<double> out(m.bonds.size(), never);
  if (!s.enabled) return out;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    if (m.bonds.law[k] != beam_law) continue;
    const std::uint8_t a = m.particles.phase[m.bonds.i[k]], b = m.particles.phase[m.bonds.j[k]];
    const std::optional<double>& strength = a == b ? s.strength_within[a] : s.strength_between;
    if (strength) out[k] = *strength;
  }
  return out;
}

double peak_fibre_stress(const Particles& p, const Bonds& b, std::size_t k) {
  const double pi = 3.14159265358979323846;
  const Vec3 d = bond_chord(p, b, k);
  const Vec3 n = d / d.norm();
  const double a = b.section_radius[k];
  const double area = pi * a * a;
  const double second_moment = 0.25 * pi * a * a * a * a;
  const double tension = b.force_on_i[k].dot(n);
  const Vec3& mi = b.moment_on_i[k];
  const Vec3& mj = b.moment_on_j[k];
  const double bend_i = (mi - mi.dot(n) * n).norm();
  const double bend_j = (mj - mj.dot(n) * n).norm();
  return tension / area + (a / second_moment) * std::max(bend_i, bend_j);
}

}  // namespace cobeam
