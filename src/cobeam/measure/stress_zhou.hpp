#pragma once
// Particle stress tensors after Zhou (paper eqs. 8-9, docs/theory/composite.md):
//   sigma_i = 1 / (2 Omega_i) * sum_j sym(r_ij (x) f_ij),  r_ij = x_j - x_i,  f_ij = bond action on i,
//   Omega_i = V_i / phi (phi: packing fraction of the sample).
// Both ends of a bond see the same r (x) f (r and f both change sign), so each bond's dyad is
// computed once and gathered through the CSR incidence: deterministic for any thread count.
// The kinetic term is omitted (Zhou 2003) and bond moments are not added (the Cauchy stress is the
// symmetric part). Tension positive.
#include <vector>

#include "cobeam/model/model.hpp"

namespace cobeam {

struct ParticleStress {
  std::vector<Mat3> tensor;           // Pa
  std::vector<double> mean;           // tr(sigma) / 3, Pa
  std::vector<double> first_invariant;  // tr(sigma), Pa (what the paper's Table 1 calls "hydrostatic")
  std::vector<double> von_mises;      // sqrt(3/2 s:s), s = deviator, Pa
};

/// Which packing fraction sets Omega_i = V_i / phi. `sample`: one value for the whole sample (paper
/// eq. 9). `layered`: the surface layer (centres within one mean diameter of a wall) and the bulk
/// each use their own packing fraction (their particle volume over their region's volume), since
/// walls loosen the layer next to them; sum Omega_i is still the box volume, so the virial identity
/// sum Omega_i sigma_i = sum_bonds sym(r (x) f) holds in both.
enum class StressVolume { sample, layered };

/// Uses the model's per-bond force buffers: call after a force evaluation.
ParticleStress zhou_particle_stress(const Model& model, StressVolume volume = StressVolume::sample);

/// Packing fractions of the surface layer (centres within `depth` = one mean diameter of a wall)
/// and of the bulk, each over its region of the box.
struct LayeredPackingFraction {
  double surface = 0, bulk = 0, depth = 0;
};
LayeredPackingFraction layered_packing_fraction(const Model& model);

/// The packing fraction each particle's Omega_i uses under `volume`.
std::vector<double> particle_packing_fraction(const Model& model, StressVolume volume);

}  // namespace cobeam
