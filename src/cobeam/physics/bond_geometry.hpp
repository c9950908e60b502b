#pragma once
// The world-frame state of one bond, read from the particles and the bond's reference axis: what the
// beam law (beam_bond.hpp) and the interface-spring law (interface_spring.hpp) take. Every reader of
// a single bond goes through here; the bond kernel's vector loop does the same in beam_lanes.hpp.
//
// Each bond stores one vector, its direction n0 at creation (Bonds::axis). build_model creates every
// bond with all orientations at the identity, so n0 is also the bond axis in both particles' body
// frames, and the reference tangent t0 follows from n0 by a fixed rule (reference_tangent).
#include <cstddef>

#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/model/periodic_cell.hpp"
#include "cobeam/model/temperature_field.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/physics/interface_spring.hpp"

namespace cobeam {

/// Free length of a beam of rest length L0 and CTE alpha at a uniform dT (paper eq. 7).
COBEAM_INLINE double free_length(double rest_length, double cte, double temperature_change) {
  return rest_length * (1.0 + cte * temperature_change);
}

/// The same with each half of the beam at its own end's dT: L0 (1 + a_i dT_i + (alpha - a_i) dT_j),
/// a_i = Bonds::cte_end_i. Written as L0 (1 + alpha dT_j + a_i (dT_i - dT_j)): equal ends give
/// (dT_i - dT_j) = 0 exactly, so the bits of the uniform form above.
COBEAM_INLINE double free_length(double rest_length, double cte, double cte_end_i, double temperature_i,
                                 double temperature_j) {
  return rest_length * (1.0 + cte * temperature_j + cte_end_i * (temperature_i - temperature_j));
}

/// How much that free length grows when the ends go from (dT_i', dT_j') to (dT_i, dT_j): written
/// out, not as a difference of two free lengths, which would lose the digits of a small step to
/// those of L0. Equal ends give L0 alpha (dT - dT') with the bits of the uniform form.
COBEAM_INLINE double free_length_growth(double rest_length, double cte, double cte_end_i, double temperature_i,
                                        double temperature_j, double before_i, double before_j) {
  return rest_length * cte * (temperature_j - before_j) +
         rest_length * cte_end_i * ((temperature_i - temperature_j) - (before_i - before_j));
}

/// Bond k's free length at the temperature field `t` (the particles' own, or another state's).
inline double free_length(const Bonds& b, std::size_t k, const TemperatureField& t) {
  if (t.uniform()) return free_length(b.rest_length[k], b.cte[k], t.uniform_value());
  return free_length(b.rest_length[k], b.cte[k], b.cte_end_i[k], t.at(b.i[k]), t.at(b.j[k]));
}

/// How much bond k's free length grew from the field `before` to `now`: L0 alpha (dT_now - dT_before)
/// for uniform fields (the form the kernels' observation uses).
inline double free_length_growth(const Bonds& b, std::size_t k, const TemperatureField& now,
                                 const TemperatureField& before) {
  if (now.uniform() && before.uniform())
    return b.rest_length[k] * b.cte[k] * (now.uniform_value() - before.uniform_value());
  const std::size_t i = b.i[k], j = b.j[k];
  return free_length_growth(b.rest_length[k], b.cte[k], b.cte_end_i[k], now.at(i), now.at(j), before.at(i),
                            before.at(j));
}

inline BeamGeometry beam_geometry(const Particles& p, const Bonds& b, std::size_t k) {
  const std::uint32_t i = b.i[k], j = b.j[k];
  const Quat& qi = p.orientation[i];
  const Quat& qj = p.orientation[j];
  const Vec3& n0 = b.axis[k];
  const Vec3 t0 = reference_tangent(n0);
  return {bond_chord(p, b, k), qi * n0, qi * t0, qj * n0, qj * t0, free_length(b, k, p.temperature)};
}

inline SpringGeometry spring_geometry(const Particles& p, const Bonds& b, std::size_t k) {
  const std::uint32_t i = b.i[k], j = b.j[k];
  return {bond_chord(p, b, k), p.orientation[i] * b.axis[k], p.orientation[j] * b.axis[k],
          free_length(b, k, p.temperature)};
}

inline BeamStiffness beam_stiffness_of(const Bonds& b, std::size_t k) {
  return {b.axial_stiffness[k], b.bending_stiffness[k], b.torsion_stiffness[k]};
}

}  // namespace cobeam
