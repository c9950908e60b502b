#pragma once
// Turns a packing into a bonded Model: masses and inertias from the materials, one cohesive beam per
// pair whose gap is at most the tolerance, bond frames stored in both particles' body frames, bonds
// sorted by (i, j), and the particle -> bond incidence built.
#include <cstdint>
#include <optional>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/packing/packing.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace cobeam {

/// Parameters of a bond between two phases (docs/theory/composite.md; the paper is silent). Stiffness:
/// harmonic mean of E_mu (two half-beams in series, exact for the axial mode), arithmetic mean, or
/// the matrix's (phase 0) values; r_mu and nu_mu are averaged arithmetically except under `matrix`,
/// which takes all three from phase 0; `rigidity`: the two half-beams, each of its own material
/// (E_mu and r_mu), in series for the axial and for the bending rigidity (E A and E I), the beam's
/// radius and modulus then those that give both. CTE: series (radius-weighted, exact for the free length of
/// two half-beams), arithmetic mean, or the matrix's.
enum class StiffnessMixing { harmonic, arithmetic, matrix, geometric, rigidity };
enum class CteMixing { series, arithmetic, matrix, geometric };
struct MixingRules {
  StiffnessMixing stiffness = StiffnessMixing::harmonic;
  CteMixing cte = CteMixing::series;
};

struct ModelBuildOptions {
  double gap_tolerance = 0;  // m; a pair with |x_i - x_j| - (R_i + R_j) <= this is bonded
  double density_scale = 1;  // s_rho: multiplies every mass and inertia (explicit mass scaling)
  // Particle density = material density / packing fraction, so the sample's mass is right
  // (docs/theory/time_integration.md). If false, the material density is used as the particle density.
  bool correct_density_for_packing_fraction = true;
  // Particles with no bond are left out of the model (Model::dropped_unbonded counts them).
  bool drop_unbonded = true;
  // Number the particles along a Morton curve (packing/locality_order.hpp) instead of in packing
  // order: several times faster kernels on packings that come out in random order. Cases use it
  // unless bonding.particle_order = "packing"; off by default here so that a test's particle k is
  // packing particle k.
  bool locality_order = false;
  MixingRules mixing;  // bonds between two phases
  // The shapes the geometric rules cut each bond's segment with (phases.mixing.* = "geometric").
  std::vector<Inclusion> inclusions;
};

/// How a case chooses its bonds: a gap tolerance in mean diameters, or a target mean coordination
/// (the gap tolerance is then the smallest that reaches it, found from the packing's pair gaps).
struct BondingSettings {
  double gap_tolerance = 0.1;          // mean diameters
  std::optional<double> coordination;  // target 2 N_b / N; overrides gap_tolerance when set
  bool locality_order = true;          // ModelBuildOptions::locality_order
};

/// Build options for `packing`: the gap tolerance in metres from `bonding`.
ModelBuildOptions model_build_options(const Packing& packing, const BondingSettings& bonding,
                                      bool correct_density_for_packing_fraction, double density_scale = 1.0);

/// `phase[k]` is the material index of particle k (all zeros for a homogeneous sample).
Model build_model(const Packing& packing, const std::vector<Material>& materials,
                  const std::vector<std::uint8_t>& phase, const ModelBuildOptions& options);

/// Bond statistics for reports.
struct BondingStats {
  std::size_t bonds = 0;
  double coordination = 0;  // mean number of bonds per particle, 2 N_b / N
  std::size_t isolated_particles = 0;  // particles with no bond
};
BondingStats bonding_stats(const Model& model);

}  // namespace cobeam
