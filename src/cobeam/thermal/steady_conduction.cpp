#include "cobeam/thermal/steady_conduction.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/geometry/face_layers.hpp"

namespace cobeam {

SteadySlab steady_slab(const Model& model, const ThermalNetwork& network, int axis, double layer_thickness,
                       double tolerance) {
  COBEAM_VERIFY(axis >= 0 && axis < 3, "axis " << axis);
  const Particles& p = model.particles;
  const Bonds& b = model.bonds;
  const FaceLayers layers = find_face_layers(p, model.box, layer_thickness);
  const auto& cold = layers.members[2 * axis];
  const auto& hot = layers.members[2 * axis + 1];
  if (cold.empty() || hot.empty())
    throw UserError(fmt::format("steady slab along {}: a face layer {} mm thick holds no particle", "xyz"[axis],
                                layer_thickness * 1e3));

  // Held values, and the numbering of the free unknowns.
  const std::size_t n = p.size();
  std::vector<double> held(n, -1.0);
  for (std::uint32_t q : cold) held[q] = 0.0;
  for (std::uint32_t q : hot) held[q] = 1.0;
  std::vector<std::int64_t> unknown(n, -1);
  std::int64_t free_count = 0;
  for (std::size_t q = 0; q < n; ++q)
    if (held[q] < 0 && p.alive[q]) unknown[q] = free_count++;

  // K u = f on the free particles: K the network's Laplacian, f from the held neighbours.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(free_count);
  std::vector<double> diagonal(static_cast<std::size_t>(free_count), 0.0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const double g = network.conductance[k];
    const std::uint32_t i = b.i[k], j = b.j[k];
    const std::int64_t ui = unknown[i], uj = unknown[j];
    if (ui >= 0) diagonal[static_cast<std::size_t>(ui)] += g;
    if (uj >= 0) diagonal[static_cast<std::size_t>(uj)] += g;
    if (ui >= 0 && uj >= 0) {
      entries.emplace_back(ui, uj, -g);
      entries.emplace_back(uj, ui, -g);
    } else if (ui >= 0 && held[j] >= 0) {
      f[ui] += g * held[j];
    } else if (uj >= 0 && held[i] >= 0) {
      f[uj] += g * held[i];
    }
  }
  for (std::int64_t u = 0; u < free_count; ++u)
    entries.emplace_back(u, u, diagonal[static_cast<std::size_t>(u)] > 0 ? diagonal[static_cast<std::size_t>(u)] : 1.0);
  Eigen::SparseMatrix<double> K(free_count, free_count);
  K.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(static_cast<Eigen::Index>(10 * free_count + 100));
  cg.compute(K);
  const Eigen::VectorXd u = free_count > 0 ? Eigen::VectorXd(cg.solve(f)) : Eigen::VectorXd();
  if (free_count > 0 && cg.info() != Eigen::Success)
    throw UserError(fmt::format("steady slab along {}: the conjugate gradients reached {:.3g} in {} iterations",
                                "xyz"[axis], cg.error(), cg.iterations()));

  SteadySlab out;
  out.temperature.assign(n, 0.0);
  for (std::size_t q = 0; q < n; ++q) out.temperature[q] = unknown[q] >= 0 ? u[unknown[q]] : std::max(held[q], 0.0);
  // The heat into the cold layer from the particles that are not in it.
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::uint32_t i = b.i[k], j = b.j[k];
    const bool cold_i = held[i] == 0.0, cold_j = held[j] == 0.0;
    if (cold_i != cold_j) out.heat_flow += network.conductance[k] * (cold_i ? out.temperature[j] : out.temperature[i]);
  }
  double cold_plane = 0, hot_plane = 0;
  for (std::uint32_t q : cold) cold_plane += p.position[q][axis] / static_cast<double>(cold.size());
  for (std::uint32_t q : hot) hot_plane += p.position[q][axis] / static_cast<double>(hot.size());
  const Vec3 size = model.box.size();
  out.length = hot_plane - cold_plane;
  out.area = size[(axis + 1) % 3] * size[(axis + 2) % 3];
  out.conductivity = out.heat_flow * out.length / out.area;  // dT = 1 K
  out.iterations = static_cast<int>(cg.iterations());
  return out;
}

}  // namespace cobeam
