#pragma once
// What a case asks of the damage models (paper section 4.3, docs/theory/damage.md), as plain
// validated data. io/damage_reader fills it; damage/ and sim/ only read it.
#include <cstdint>
#include <optional>
#include <vector>

#include "cobeam/physics/interface_spring.hpp"

namespace cobeam {

/// The particle stress a criterion compares with its limit. The paper's "hydrostatic stress" is
/// the first invariant tr(sigma) (its Table 1 matches FE only that way); mean = tr(sigma)/3.
enum class StressMeasure { first_invariant, mean };

/// RDEF: a live particle whose stress measure exceeds the limit is removed with all its bonds.
struct ParticleRemovalSettings {
  bool enabled = false;
  StressMeasure measure = StressMeasure::first_invariant;
  double limit = 0;              // Pa
  std::int64_t check_every = 1;  // steps
};

/// Rankine bond failure: a beam breaks (the bond alone) when its peak tensile fibre stress
/// F_n/A + (a/I) max(|M_bend,i|, |M_bend,j|) exceeds the strength of its bond type.
struct BondFailureSettings {
  bool enabled = false;
  std::vector<std::optional<double>> strength_within;  // Pa, per phase (bonds inside it); empty: never fails
  std::optional<double> strength_between;              // Pa, bonds joining two phases
  std::int64_t check_every = 1;
};

/// DDZM: every bond joining two phases becomes an interface spring.
struct InterfaceSpringSettings {
  bool enabled = false;
  std::optional<double> stiffness;         // K0, N/m; empty: k_n of the beam it replaces
  std::optional<double> critical_opening;  // u_c, m (or from strength)
  std::optional<double> strength;          // sigma_G, Pa: u_c = sigma_G A_s / K0
  std::optional<double>
      fracture_energy;  // G_c, J/m^2, with strength: u_c = G_c/(2.5 sigma_G), K0 = 2.5 sigma_G^2 A_s/G_c
  enum class Area { automatic, beam, given } area = Area::automatic;  // A_s per spring
  double area_value = 0;                                              // m^2, when given
  double decay_ratio = 1;                                             // u_d / u_c
  double break_ratio = 15;                                            // u_break / u_c
  InterfaceShear shear = InterfaceShear::degraded;
};

struct DamageSettings {
  ParticleRemovalSettings removal;
  BondFailureSettings rankine;
  InterfaceSpringSettings interface;
  bool any() const { return removal.enabled || rankine.enabled || interface.enabled; }
};

}  // namespace cobeam
