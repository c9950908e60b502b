#pragma once
// The model as a thermal network (docs/theory/heat_conduction.md): a heat capacity per particle and
// a conductance per bond, through the section of its beam, its two halves in series, each with its
// own particle's micro conductivity, and an interface conductance on the bonds that join two phases.
// Built once from the model at bonding; fixed afterwards (the bonds' breaking is read at each use).
#include <optional>
#include <vector>

#include "cobeam/model/model.hpp"

namespace cobeam {

/// Per material: what the network needs besides the model (indexed as Model::materials).
struct ThermalMaterial {
  double conductivity_micro = 0;  // lambda_mu, W/(m K)
  double specific_heat = 0;       // c_p, J/(kg K)
};

struct ThermalNetworkOptions {
  // h_K, W/(m^2 K), on the bonds between two phases; empty: perfect contact (no interface resistance).
  std::optional<double> interface_conductance;
  // The mechanical density scale s_rho the particle masses carry: divided out of the capacities.
  double density_scale = 1;
};

struct ThermalNetwork {
  std::vector<double> capacity;     // C_i = c_p m_i / s_rho, J/K, per particle
  std::vector<double> conductance;  // G_b, W/K, per bond (its value when intact)
  // The same conductances per particle, for the heat pass: particle p's entries are
  // [entry_begin[p], entry_begin[p + 1]), in the incidence order (j ends, then i ends), each with
  // the particle at the bond's other end and the bond's G, or 0 once the bond is broken.
  std::vector<std::uint32_t> entry_begin, neighbour;
  std::vector<double> entry_conductance;
  std::vector<std::uint32_t> bond_entries;  // bond k's two entries: 2k (at its i end), 2k + 1 (at j)

  /// Zeroes the entries of the bonds broken since the last call (an intact bond's G is > 0, so a
  /// zero entry is one already followed): a sequential pass over the bonds' flags (a removed
  /// particle's bonds are broken with it).
  void follow_breaks(const Bonds& bonds);
};

/// The network of `model`; throws UserError naming the material when a value is missing or not
/// positive (a zero conductivity would leave a particle out of the heat flow unnoticed).
ThermalNetwork build_thermal_network(const Model& model, const std::vector<ThermalMaterial>& materials,
                                     const ThermalNetworkOptions& options = {});

/// G of one bond (the series law): lengths l_i, l_j of its halves, section area, the halves'
/// conductivities and, for an interface bond, h_K (0: none). W/K.
double bond_conductance(double half_i, double half_j, double area, double lambda_i, double lambda_j,
                        double interface_conductance);

}  // namespace cobeam
