#include "cobeam/thermal/backward_euler.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {

BackwardEulerStats backward_euler_step(const Model& model, ThermalNetwork& network, std::span<const std::uint8_t> held,
                                       const SurfaceExchange& exchange, double h, std::span<double> temperature,
                                       double tolerance) {
  const std::size_t n = model.particles.size();
  COBEAM_VERIFY(held.size() == n && temperature.size() == n && exchange.gain.size() == n &&
                    exchange.loss.size() == n,
                "one value per particle");
  COBEAM_VERIFY(h > 0, "step " << h);
  network.follow_breaks(model.bonds);
  std::vector<std::int64_t> unknown(n, -1);
  std::int64_t count = 0;
  for (std::size_t p = 0; p < n; ++p)
    if (model.particles.alive[p] && !held[p]) unknown[p] = count++;
  if (count == 0) return {};

  // (C/h + K + loss) T' = C/h T + gain + (the held neighbours' G T'), on the free particles.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(count) + network.neighbour.size());
  Eigen::VectorXd rhs(count), start(count);
  for (std::size_t p = 0; p < n; ++p) {
    const std::int64_t row = unknown[p];
    if (row < 0) continue;
    const double c = network.capacity[p] / h;
    double diagonal = c + exchange.loss[p];
    double b = c * temperature[p] + exchange.gain[p];
    for (std::uint32_t e = network.entry_begin[p]; e < network.entry_begin[p + 1]; ++e) {
      const double g = network.entry_conductance[e];
      if (g == 0) continue;
      const std::uint32_t q = network.neighbour[e];
      diagonal += g;
      if (unknown[q] >= 0)
        entries.emplace_back(row, unknown[q], -g);
      else
        b += g * temperature[q];  // held (a removed neighbour's bond is broken: g = 0)
    }
    entries.emplace_back(row, row, diagonal);
    rhs[row] = b;
    start[row] = temperature[p];
  }
  Eigen::SparseMatrix<double> a(count, count);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(static_cast<Eigen::Index>(std::min<std::int64_t>(10 * count + 100, 1000000)));
  cg.compute(a);
  const Eigen::VectorXd next = cg.solveWithGuess(rhs, start);
  if (cg.info() != Eigen::Success)
    throw UserError(fmt::format("implicit conduction step of {:.4g} s: the conjugate gradients reached {:.3g} in {} "
                                "iterations (tolerance {:.3g})",
                                h, cg.error(), cg.iterations(), tolerance));
  for (std::size_t p = 0; p < n; ++p)
    if (unknown[p] >= 0) temperature[p] = next[unknown[p]];
  return {static_cast<int>(cg.iterations()), cg.error()};
}

}  // namespace cobeam
