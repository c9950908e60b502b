#include "cobeam/packing/size_factors.hpp"

namespace cobeam {

std::vector<double> draw_size_factors(RadiusDistribution distribution, double spread, std::size_t n,
                                      PackingRng& rng) {
  std::vector<double> a(n, 1.0);
  for (double& value : a) {
    switch (distribution) {
      case RadiusDistribution::monodisperse:
        break;
      case RadiusDistribution::uniform:
        value = 1.0 - spread + 2.0 * spread * rng.uniform();
        break;
      case RadiusDistribution::lognormal:
        value = std::exp(spread * rng.normal());
        break;
    }
  }
  return a;
}

}  // namespace cobeam
