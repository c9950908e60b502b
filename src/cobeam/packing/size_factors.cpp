#include "cobeam/packing/size_factors.hpp"

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {

void check_spread(const char* generator, RadiusDistribution distribution, double spread) {
  if (distribution == RadiusDistribution::uniform && !(spread >= 0 && spread < 1))
    throw UserError(fmt::format("{}: a uniform spread {} must lie in [0, 1)", generator, spread));
  if (distribution == RadiusDistribution::lognormal && !(spread >= 0 && spread <= 1))
    throw UserError(fmt::format("{}: a lognormal sigma {} must lie in [0, 1]", generator, spread));
}

std::vector<double> draw_size_factors(RadiusDistribution distribution, double spread, std::size_t n, PackingRng& rng) {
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
