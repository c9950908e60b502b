#include "cobeam/core/parallel.hpp"
#include "cobeam/solver/timestep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cobeam/core/error.hpp"
#include "cobeam/physics/bond_kernel.hpp"

namespace cobeam {
namespace {

struct Mode {  // a generalised displacement: translation and rotation per particle
  std::vector<Vec3> u, theta;
};

double dot_mass(const Mode& a, const Mode& b, const Particles& p) {
  double s = 0;
  for (std::size_t k = 0; k < p.size(); ++k) s += p.mass[k] * a.u[k].dot(b.u[k]) + p.inertia[k] * a.theta[k].dot(b.theta[k]);
  return s;
}

// Loads (force, torque) at the reference state displaced by h * mode, evaluated in `work` (a copy
// of the reference particles whose position and orientation are overwritten).
void loads_at(Model& m, const Particles& reference, const Mode& mode, double h, Particles& work) {
  const auto n = static_cast<std::ptrdiff_t>(reference.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    work.position[k] = reference.position[k] + h * mode.u[k];
    work.orientation[k] = turned(reference.orientation[k], h * mode.theta[k]);
  }
  compute_bond_loads(work, m.bonds, {});
  gather_bond_loads(m.bonds, m.incidence, work);
}

}  // namespace

namespace {
[[noreturn]] void throw_unusable_stiffness(double ratio_min, double ratio_max) {
  throw UserError(fmt::format("the critical time step cannot be estimated: the bonds' stiffness over the particles' "
                              "mass, k_n / m, runs from {:.3g} to {:.3g} 1/s^2, beyond what the arithmetic holds; "
                              "check materials.*.density, youngs_modulus_micro and the packing's size",
                              ratio_min, ratio_max));
}
}  // namespace

TimeStepEstimate estimate_critical_time_step(Model& m, int iterations, std::uint64_t seed) {
  const Particles& p = m.particles;
  const std::size_t n = p.size();
  TimeStepEstimate est;

  // Characteristic time sqrt(m / k_n) for reference output.
  std::vector<double> kmax(n, 0.0);
  for (std::size_t b = 0; b < m.bonds.size(); ++b) {
    kmax[m.bonds.i[b]] = std::max(kmax[m.bonds.i[b]], m.bonds.axial_stiffness[b]);
    kmax[m.bonds.j[b]] = std::max(kmax[m.bonds.j[b]], m.bonds.axial_stiffness[b]);
  }
  est.characteristic = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k)
    if (kmax[k] > 0) est.characteristic = std::min(est.characteristic, std::sqrt(p.mass[k] / kmax[k]));
  if (m.bonds.size() == 0) return est;
  // Inputs far outside any solid (a density of 1e150, a modulus of 1e-200) overflow or underflow
  // K/M: say so rather than iterate on infinities.
  double ratio_min = std::numeric_limits<double>::infinity(), ratio_max = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (kmax[k] > 0) {
      const double r = kmax[k] / p.mass[k];
      ratio_min = std::min(ratio_min, r), ratio_max = std::max(ratio_max, r);
    }
  if (!(ratio_max < 1e200 && ratio_min > 1e-200) || !std::isfinite(p.mean_radius()) || !(p.mean_radius() > 1e-150))
    throw_unusable_stiffness(ratio_min, ratio_max);

  const double r_mean = p.mean_radius();

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Mode v{std::vector<Vec3>(n), std::vector<Vec3>(n)};
  for (std::size_t k = 0; k < n; ++k) {
    v.u[k] = Vec3(u(rng), u(rng), u(rng));
    v.theta[k] = Vec3(u(rng), u(rng), u(rng)) / p.radius[k];
  }
  // Loads at the reference state, so that K v = -(F(x + h v) - F(x)) / h holds whether or not the
  // reference state is stress-free (the error is O(h), with h ~ 1e-7 R: negligible).
  Particles work = p;
  loads_at(m, p, Mode{std::vector<Vec3>(n, Vec3::Zero()), std::vector<Vec3>(n, Vec3::Zero())}, 0.0, work);
  const std::vector<Vec3> base_force = work.force, base_torque = work.torque;
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    // Scale so the largest translation is 1e-7 R: linear regime, far above round-off.
    double vmax = 0;
    for (std::size_t k = 0; k < n; ++k) vmax = std::max({vmax, v.u[k].norm(), v.theta[k].norm() * p.radius[k]});
    if (!(vmax > 0) || !std::isfinite(vmax)) throw_unusable_stiffness(ratio_min, ratio_max);
    const double h = 1e-7 * r_mean / vmax;
    loads_at(m, p, v, h, work);
    Mode w{std::vector<Vec3>(n), std::vector<Vec3>(n)};  // w = M^-1 K v
    double vkv = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 kf = -(work.force[k] - base_force[k]) / h;
      const Vec3 km = -(work.torque[k] - base_torque[k]) / h;
      vkv += v.u[k].dot(kf) + v.theta[k].dot(km);
      w.u[k] = kf / p.mass[k];
      w.theta[k] = km / p.inertia[k];
    }
    const double next = vkv / dot_mass(v, v, p);  // Rayleigh quotient <= lambda_max
    est.last_relative_change = lambda > 0 ? std::abs(next - lambda) / next : 1.0;
    lambda = next;
    est.iterations = it + 1;
    // Normalise (M-norm) so the iterate neither overflows nor underflows.
    const double scale = 1.0 / std::sqrt(dot_mass(w, w, p));
    for (std::size_t k = 0; k < n; ++k) {
      w.u[k] *= scale;
      w.theta[k] *= scale;
    }
    v = std::move(w);
  }
  est.omega_max = std::sqrt(std::max(lambda, 0.0));
  est.critical = est.omega_max > 0 ? 2.0 / est.omega_max : std::numeric_limits<double>::infinity();
  if (!std::isfinite(lambda) || !(est.critical > 0)) throw_unusable_stiffness(ratio_min, ratio_max);
  return est;
}

}  // namespace cobeam
