#include "cobeam/thermal/conduction.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "cobeam/core/error.hpp"
#include "cobeam/core/parallel.hpp"

namespace cobeam {
namespace {

bool conducts(const Model& m, std::uint32_t bond) {
  return !m.bonds.broken[bond] && m.particles.alive[m.bonds.i[bond]] && m.particles.alive[m.bonds.j[bond]];
}

}  // namespace

void bond_heat_flow(const Model& model, const ThermalNetwork& network, std::span<const double> temperature,
                    std::span<double> heat_in) {
  const std::size_t n = model.particles.size();
  COBEAM_VERIFY(temperature.size() == n && heat_in.size() == n, "one temperature and one heat flow per particle");
  COBEAM_VERIFY(network.conductance.size() == model.bonds.size(), "the network is not this model's");
  const Bonds& b = model.bonds;
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count >= parallel_min_items())
  for (std::ptrdiff_t s = 0; s < count; ++s) {
    const auto p = static_cast<std::size_t>(s);
    double q = 0;
    model.incidence.for_each(p, [&](std::uint32_t k, bool is_i_end) {
      if (!conducts(model, k)) return;
      const std::uint32_t other = is_i_end ? b.j[k] : b.i[k];
      q += network.conductance[k] * (temperature[other] - temperature[p]);
    });
    heat_in[p] = model.particles.alive[p] ? q : 0.0;
  }
}

double stable_thermal_step(const Model& model, const ThermalNetwork& network) {
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < model.particles.size(); ++p) {
    if (!model.particles.alive[p]) continue;
    double sum = 0;
    model.incidence.for_each(p, [&](std::uint32_t k, bool) {
      if (conducts(model, k)) sum += network.conductance[k];
    });
    if (sum > 0) step = std::min(step, network.capacity[p] / sum);
  }
  return step;
}

}  // namespace cobeam
