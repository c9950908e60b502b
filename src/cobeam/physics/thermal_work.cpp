#include "cobeam/physics/thermal_work.hpp"

#include "cobeam/core/parallel.hpp"

namespace cobeam {

double thermal_work(const Particles& p, const Bonds& b, double temperature_change_new, double temperature_change_old,
                    double dt) {
  const double step = temperature_change_new - temperature_change_old;
  if (step == 0) return 0.0;
  return deterministic_sum(static_cast<std::ptrdiff_t>(b.size()), [&](std::ptrdiff_t k) {
    if (b.broken[k]) return 0.0;
    const Vec3 d = p.position[b.j[k]] - p.position[b.i[k]];
    const Vec3 n = d / d.norm();
    const double tension = b.force_on_i[k].dot(n);
    const double growth = b.rest_length[k] * b.cte[k] * step;
    const double stretch_rate = (p.velocity[b.j[k]] - p.velocity[b.i[k]]).dot(n);
    return -(tension + 0.5 * b.axial_stiffness[k] * growth) * growth +
           0.5 * dt * b.axial_stiffness[k] * growth * stretch_rate;
  });
}

}  // namespace cobeam
