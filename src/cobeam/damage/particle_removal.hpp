#pragma once
// The stress measure the RDEF criterion reads (docs/theory/damage.md): the trace of Zhou's particle
// stress, tr(sigma_i) = (1 / (2 Omega_i)) sum_b d_b . f_b over the particle's intact bonds
// (d_b = x_j - x_i, f_b = the bond's action on i; both ends see the same product), or a third of
// it. Only the trace is formed: the bond kernel fills the products d_b . f_b (Bonds::virial,
// physics/bond_observation.hpp) and the gather sums them per particle (Particles::virial), so the
// check itself is a pass over the particles. (Forming the products here, from the particles'
// positions, took 20 % of the 2 M debonding step; summing them here, 10 %.)
#include <vector>

#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

/// Fills `out` (one value per particle, Pa; 0 for removed particles). `packing_fraction` is the
/// phi of each particle's Omega_i = V_i / phi (measure/stress_zhou.hpp). Call after a force
/// evaluation that observed the bonds (BondKernelOptions::observe) and a gather with virials;
/// whoever breaks a bond after them takes its product off both ends' Particles::virial.
void particle_stress_measure(const Model& model, const std::vector<double>& packing_fraction, StressMeasure measure,
                             std::vector<double>& out);

}  // namespace cobeam
