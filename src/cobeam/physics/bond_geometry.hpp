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
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/physics/interface_spring.hpp"

namespace cobeam {

inline double free_length(const Bonds& b, std::size_t k, double temperature_change) {
  return b.rest_length[k] * (1.0 + b.cte[k] * temperature_change);
}

inline BeamGeometry beam_geometry(const Particles& p, const Bonds& b, std::size_t k, double temperature_change) {
  const std::uint32_t i = b.i[k], j = b.j[k];
  const Quat& qi = p.orientation[i];
  const Quat& qj = p.orientation[j];
  const Vec3& n0 = b.axis[k];
  const Vec3 t0 = reference_tangent(n0);
  return {p.position[j] - p.position[i], qi * n0, qi * t0, qj * n0, qj * t0, free_length(b, k, temperature_change)};
}

inline SpringGeometry spring_geometry(const Particles& p, const Bonds& b, std::size_t k, double temperature_change) {
  const std::uint32_t i = b.i[k], j = b.j[k];
  return {p.position[j] - p.position[i], p.orientation[i] * b.axis[k], p.orientation[j] * b.axis[k],
          free_length(b, k, temperature_change)};
}

inline BeamStiffness beam_stiffness_of(const Bonds& b, std::size_t k) {
  return {b.axial_stiffness[k], b.bending_stiffness[k], b.torsion_stiffness[k]};
}

}  // namespace cobeam
