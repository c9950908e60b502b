#pragma once
// Point probes of the Zhou stress field (docs/theory/composite.md): the volume-weighted average over the
// live particles whose centres lie within a sphere of radius r_p around the probe point,
//   sigma(P) = sum Omega_i sigma_i / sum Omega_i,
// with the number of particles and the (volume-weighted) standard deviation of tr(sigma_i) among
// them, which says how noisy a single particle's value is at that resolution.
#include <cstddef>
#include <string>

#include "cobeam/core/vec.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

struct ProbeSettings {
  std::string name;
  Vec3 position = Vec3::Zero();  // m
  double radius_diameters = 3;   // r_p in mean particle diameters
};

struct ProbeValue {
  double radius = 0;                  // m
  std::size_t particles = 0;
  Mat3 tensor = Mat3::Zero();         // Pa
  double first_invariant = 0;         // tr(sigma), Pa (the paper's "hydrostatic stress")
  double mean = 0;                    // tr(sigma) / 3, Pa
  double von_mises = 0;               // of the averaged tensor, Pa
  double first_invariant_std = 0;     // spread of tr(sigma_i) among the particles, Pa
};

/// Averages at `position` over a sphere of `radius` (m); positions are the particles' initial
/// centres, so the set does not change as the sample deforms. No particle inside: particles = 0
/// and NaN values.
ProbeValue probe_stress(const Particles& particles, const ParticleStress& stress, const Vec3& position,
                        double radius);

}  // namespace cobeam
