#include "cobeam/thermal/conduction.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include "cobeam/core/error.hpp"
#include "cobeam/core/parallel.hpp"

namespace cobeam {

void bond_heat_flow(const Model& model, ThermalNetwork& network, std::span<const double> temperature,
                    std::span<double> heat_in) {
  const std::size_t n = model.particles.size();
  COBEAM_VERIFY(temperature.size() == n && heat_in.size() == n, "one temperature and one heat flow per particle");
  COBEAM_VERIFY(network.entry_begin.size() == n + 1, "the network is not this model's");
  network.follow_breaks(model.bonds);
  const std::uint32_t* begin = network.entry_begin.data();
  const std::uint32_t* other = network.neighbour.data();
  const double* g = network.entry_conductance.data();
  const double* t = temperature.data();
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count >= parallel_min_items())
  for (std::ptrdiff_t p = 0; p < count; ++p) {
    const double own = t[p];
    double q = 0;
    for (std::uint32_t e = begin[p]; e < begin[p + 1]; ++e) q += g[e] * (t[other[e]] - own);
    heat_in[static_cast<std::size_t>(p)] = q;
  }
}

double stable_thermal_step(const Model& model, const ThermalNetwork& network, std::span<const double> extra) {
  COBEAM_VERIFY(extra.empty() || extra.size() == model.particles.size(), "one extra conductance per particle");
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < model.particles.size(); ++p) {
    double sum = extra.empty() ? 0.0 : extra[p];
    model.incidence.for_each(p, [&](std::uint32_t k, bool) {
      if (!model.bonds.broken[k]) sum += network.conductance[k];
    });
    if (sum > 0) step = std::min(step, network.capacity[p] / sum);
  }
  return step;
}

}  // namespace cobeam
