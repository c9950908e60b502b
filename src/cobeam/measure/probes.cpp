#include "cobeam/measure/probes.hpp"

#include <cmath>
#include <limits>

namespace cobeam {

ProbeValue probe_stress(const Particles& p, const ParticleStress& stress, const Vec3& position, double radius) {
  ProbeValue v;
  v.radius = radius;
  // Omega_i = V_i / phi with one phi for the sample, so the weights are R_i^3.
  double weight = 0, trace_sum = 0, trace_sq = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.alive[i] || (p.initial_position[i] - position).squaredNorm() > radius * radius) continue;
    const double w = std::pow(p.radius[i], 3);
    const double tr = stress.first_invariant[i];
    v.tensor += w * stress.tensor[i];
    weight += w;
    trace_sum += w * tr;
    trace_sq += w * tr * tr;
    ++v.particles;
  }
  if (v.particles == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    v.tensor.setConstant(nan);
    v.first_invariant = v.mean = v.von_mises = v.first_invariant_std = nan;
    return v;
  }
  v.tensor /= weight;
  v.first_invariant = v.tensor.trace();
  v.mean = v.first_invariant / 3.0;
  const Mat3 dev = v.tensor - v.mean * Mat3::Identity();
  v.von_mises = std::sqrt(1.5 * dev.cwiseProduct(dev).sum());
  const double mean_trace = trace_sum / weight;
  v.first_invariant_std = std::sqrt(std::max(0.0, trace_sq / weight - mean_trace * mean_trace));
  return v;
}

}  // namespace cobeam
