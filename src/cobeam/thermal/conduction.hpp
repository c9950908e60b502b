#pragma once
// The heat flowing through the bonds of a thermal network (docs/theory/heat_conduction.md), and
// the network's stable explicit step.
#include <span>

#include "cobeam/model/model.hpp"
#include "cobeam/thermal/thermal_network.hpp"

namespace cobeam {

/// Heat into every particle from its bonds, W: Σ_b G_b (T_other − T_self) over the bonds not
/// broken (a removed particle's bonds are broken with it, so it exchanges nothing). `temperature`
/// holds one value per particle (K). The network first follows the bonds broken since the last
/// call. Each particle sums its entries in the incidence order, so the result is the same bits for
/// any thread count, and no two threads write one value.
void bond_heat_flow(const Model& model, ThermalNetwork& network, std::span<const double> temperature,
                    std::span<double> heat_in);

/// min_i C_i / (Σ_b G_b + extra_i) over the intact bonds (s), extra_i a conductance to the outside
/// (W/K per particle, as a convective face adds; empty: none): forward Euler is stable at any step
/// up to it (Gershgorin). Infinity when nothing conducts.
double stable_thermal_step(const Model& model, const ThermalNetwork& network, std::span<const double> extra = {});

}  // namespace cobeam
