#include "cobeam/damage/particle_removal.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/core/parallel.hpp"

namespace cobeam {

void particle_stress_measure(const Model& m, const std::vector<double>& packing_fraction, StressMeasure measure,
                             std::vector<double>& out) {
  const Particles& p = m.particles;
  COBEAM_VERIFY(p.virial.size() == p.size(), "the gather did not sum the bonds' virials");
  out.resize(p.size());
  const double pi = 3.14159265358979323846;
  const double scale = measure == StressMeasure::mean ? 1.0 / 3.0 : 1.0;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t q = 0; q < n; ++q) {
    if (!p.alive[q]) {
      out[q] = 0;
      continue;
    }
    const double volume = 4.0 / 3.0 * pi * p.radius[q] * p.radius[q] * p.radius[q] / packing_fraction[q];
    out[q] = scale * p.virial[q] / (2.0 * volume);
  }
}

}  // namespace cobeam
