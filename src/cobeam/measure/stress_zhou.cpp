#include "cobeam/measure/stress_zhou.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cobeam/core/parallel.hpp"

namespace cobeam {

namespace {
// Distance to the nearest face that is a surface (a periodic cell's faces on its periodic axes are not).
double wall_distance(const Box& box, const PeriodicCell& cell, const Vec3& x) {
  double d = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
    if (!cell.periodic[static_cast<std::size_t>(a)]) d = std::min({d, x[a] - box.lo[a], box.hi[a] - x[a]});
  return d;
}
}  // namespace

LayeredPackingFraction layered_packing_fraction(const Model& m) {
  const Particles& p = m.particles;
  LayeredPackingFraction out;
  out.depth = 2.0 * p.mean_radius();
  Vec3 inner = (m.box.hi - m.box.lo).array() - 2.0 * out.depth;
  for (int a = 0; a < 3; ++a)
    if (m.cell.periodic[static_cast<std::size_t>(a)]) inner[a] = m.box.size()[a];  // no surface layer there
  const double bulk_region = (inner.array() > 0).all() ? inner.prod() : 0.0;
  const double surface_region = m.box.volume() - bulk_region;
  double bulk_solid = 0, surface_solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    (wall_distance(m.box, m.cell, p.initial_position[i]) < out.depth ? surface_solid : bulk_solid) += std::pow(p.radius[i], 3);
  const double to_volume = 4.0 / 3.0 * 3.14159265358979323846;
  out.bulk = bulk_region > 0 ? to_volume * bulk_solid / bulk_region : m.packing_fraction;
  out.surface = surface_region > 0 ? to_volume * surface_solid / surface_region : m.packing_fraction;
  return out;
}

std::vector<double> particle_packing_fraction(const Model& m, StressVolume volume) {
  const Particles& p = m.particles;
  std::vector<double> phi(p.size(), m.packing_fraction);
  if (volume == StressVolume::sample) return phi;
  const LayeredPackingFraction layers = layered_packing_fraction(m);
  for (std::size_t i = 0; i < p.size(); ++i)
    phi[i] = wall_distance(m.box, m.cell, p.initial_position[i]) < layers.depth ? layers.surface : layers.bulk;
  return phi;
}

ParticleStress zhou_particle_stress(const Model& m, StressVolume volume_rule) {
  const std::vector<double> phi = particle_packing_fraction(m, volume_rule);
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const auto n_bonds = static_cast<std::ptrdiff_t>(b.size());
  std::vector<Mat3> dyad(b.size(), Mat3::Zero());
#pragma omp parallel for schedule(static) if (n_bonds >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n_bonds; ++k) {
    if (b.broken[k]) continue;
    const Vec3 r = bond_chord(p, b, k);
    dyad[k] = sym(r * b.force_on_i[k].transpose());
  }
  ParticleStress s;
  const std::size_t n = p.size();
  s.tensor.assign(n, Mat3::Zero());
  s.mean.assign(n, 0.0);
  s.first_invariant.assign(n, 0.0);
  s.von_mises.assign(n, 0.0);
  const double pi = 3.14159265358979323846;
  const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (np >= parallel_min_items())
  for (std::ptrdiff_t i = 0; i < np; ++i) {
    Mat3 sum = Mat3::Zero();
    m.incidence.for_each(static_cast<std::size_t>(i), [&](std::uint32_t k, bool) { sum += dyad[k]; });
    const double volume = 4.0 / 3.0 * pi * std::pow(p.radius[i], 3) / phi[i];  // Omega_i
    const Mat3 sigma = sum / (2.0 * volume);
    const double trace = sigma.trace();
    const Mat3 dev = sigma - (trace / 3.0) * Mat3::Identity();
    s.tensor[i] = sigma;
    s.first_invariant[i] = trace;
    s.mean[i] = trace / 3.0;
    s.von_mises[i] = std::sqrt(1.5 * dev.cwiseProduct(dev).sum());
  }
  return s;
}

}  // namespace cobeam
