#pragma once
// Random numbers and particle size factors shared by the packing generators (Lubachevsky-Stillinger,
// force-biased), so that both draw the same radius distribution from the same seed.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace cobeam {

/// Size factors a_i: monodisperse a = 1; uniform: a in [1 - spread, 1 + spread] (mean 1);
/// lognormal: ln a ~ Normal(0, spread^2) (the median is 1), not truncated.
enum class RadiusDistribution { monodisperse, uniform, lognormal };

/// Deterministic random numbers: mt19937_64's output is fixed by the standard; the conversions to
/// uniform and normal deviates are written here (the std distributions differ between libraries).
class PackingRng {
 public:
  explicit PackingRng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {                                                              // Box-Muller
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kPi = 3.14159265358979323846;
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// Throws UserError, naming `generator`, when `spread` is outside its distribution's range: [0, 1)
/// for uniform (a radius must stay positive), [0, 1] for lognormal's sigma.
void check_spread(const char* generator, RadiusDistribution distribution, double spread);

/// n size factors of `distribution` (spread as in RadiusDistribution), drawn in order from rng.
std::vector<double> draw_size_factors(RadiusDistribution distribution, double spread, std::size_t n,
                                      PackingRng& rng);

}  // namespace cobeam
