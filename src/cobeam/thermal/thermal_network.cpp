#include "cobeam/thermal/thermal_network.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {

double bond_conductance(double half_i, double half_j, double area, double lambda_i, double lambda_j,
                        double interface_conductance) {
  double resistance = half_i / (lambda_i * area) + half_j / (lambda_j * area);
  if (interface_conductance > 0) resistance += 1.0 / (interface_conductance * area);
  return 1.0 / resistance;
}

ThermalNetwork build_thermal_network(const Model& model, const std::vector<ThermalMaterial>& materials,
                                     const ThermalNetworkOptions& options) {
  COBEAM_VERIFY(materials.size() == model.materials.size(), "one thermal material per material");
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const ThermalMaterial& t = materials[m];
    if (!(t.conductivity_micro > 0) || !(t.specific_heat > 0))
      throw UserError(fmt::format("material '{}': heat conduction needs conductivity_micro > 0 and specific_heat > 0 "
                                  "(got {} W/(m K) and {} J/(kg K))",
                                  model.materials[m].name, t.conductivity_micro, t.specific_heat));
  }
  if (options.interface_conductance && !(*options.interface_conductance > 0))
    throw UserError(fmt::format("the interface conductance must be > 0 W/(m^2 K) (got {})",
                                *options.interface_conductance));
  const Particles& p = model.particles;
  const Bonds& b = model.bonds;
  ThermalNetwork net;
  net.capacity.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    net.capacity[k] = materials[p.phase[k]].specific_heat * p.mass[k] / options.density_scale;
  net.conductance.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t i = b.i[k], j = b.j[k];
    const double ri = p.radius[i], rj = p.radius[j], length = b.rest_length[k];
    const double area = std::numbers::pi * b.section_radius[k] * b.section_radius[k];
    const bool interface = p.phase[i] != p.phase[j];
    net.conductance[k] = bond_conductance(length * ri / (ri + rj), length * rj / (ri + rj), area,
                                          materials[p.phase[i]].conductivity_micro,
                                          materials[p.phase[j]].conductivity_micro,
                                          interface ? options.interface_conductance.value_or(0.0) : 0.0);
  }
  // The per-particle entries, in the incidence order.
  net.entry_begin.assign(p.size() + 1, 0);
  net.neighbour.resize(2 * b.size()), net.entry_conductance.resize(2 * b.size()), net.bond_entries.resize(2 * b.size());
  std::uint32_t e = 0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    net.entry_begin[q] = e;
    model.incidence.for_each(q, [&](std::uint32_t k, bool is_i_end) {
      net.neighbour[e] = is_i_end ? b.j[k] : b.i[k];
      net.entry_conductance[e] = net.conductance[k];
      net.bond_entries[2 * k + (is_i_end ? 0 : 1)] = e;
      ++e;
    });
  }
  net.entry_begin[p.size()] = e;
  net.follow_breaks(b);
  return net;
}

void ThermalNetwork::follow_breaks(const Bonds& bonds) {
  COBEAM_VERIFY(bond_entries.size() == 2 * bonds.size(), "the network is not this model's");
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (bonds.broken[k] && entry_conductance[bond_entries[2 * k]] != 0) {
      entry_conductance[bond_entries[2 * k]] = 0;
      entry_conductance[bond_entries[2 * k + 1]] = 0;
    }
}

}  // namespace cobeam
