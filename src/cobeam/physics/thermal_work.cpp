#include "cobeam/physics/thermal_work.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/core/parallel.hpp"
#include "cobeam/physics/bond_geometry.hpp"

namespace cobeam {

double thermal_work(const Particles& p, const Bonds& b, const TemperatureField& before, double dt) {
  if (p.temperature == before) return 0.0;
  return deterministic_sum(static_cast<std::ptrdiff_t>(b.size()), [&](std::ptrdiff_t k) {
    if (b.broken[k]) return 0.0;
    const Vec3 d = bond_chord(p, b, k);
    const Vec3 n = d / d.norm();
    return bond_thermal_work(b.force_on_i[k].dot(n), free_length_growth(b, k, p.temperature, before),
                             b.axial_stiffness[k], (p.velocity[b.j[k]] - p.velocity[b.i[k]]).dot(n), dt);
  });
}

double observed_thermal_work(const Bonds& b) {
  COBEAM_VERIFY(b.thermal_work.size() == b.size(), "the bonds were not observed by the kernels");
  const double* w = b.thermal_work.data();
  return deterministic_sum(static_cast<std::ptrdiff_t>(b.size()), [w](std::ptrdiff_t k) { return w[k]; });
}

}  // namespace cobeam
