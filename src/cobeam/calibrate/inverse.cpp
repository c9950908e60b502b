#include "cobeam/calibrate/inverse.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {

MacroMeasurement measure_macro(const Packing& packing, const Material& material, const ModelBuildOptions& build,
                               const TensileOptions& options) {
  const Model model = build_model(packing, {material}, std::vector<std::uint8_t>(packing.size(), 0), build);
  MacroMeasurement m;
  m.radius_ratio = material.radius_ratio;
  m.youngs_modulus_micro = material.youngs_modulus_micro;
  for (int axis = 0; axis < 3; ++axis) {
    const TensileResult t = tensile_test(model, axis, options);
    m.youngs_modulus[axis] = t.youngs_modulus;
    m.poisson_ratio[axis] = t.poisson_ratio;
    m.strain[axis] = t.strain;
    m.converged = m.converged && t.converged;
    if (!t.converged)
      log::warn("tensile test along {} did not reach the residual {:g} in {} steps (residual {:.3g})", "xyz"[axis],
                options.residual_tolerance, t.steps, t.residual);
  }
  return m;
}

CalibrationResult calibrate_material(const Packing& packing, const Material& material, double youngs_target,
                                     double poisson_target, const ModelBuildOptions& build,
                                     const CalibrationOptions& o) {
  CalibrationResult result;
  Material trial = material;
  trial.youngs_modulus_micro = youngs_target;  // any value: E is linear in E_mu, nu independent of it
  // The two ends of the bracket, the search, and the check: the most evaluations there can be.
  const int most = 2 + o.max_iterations + 1;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto evaluate = [&](double r) {
    trial.radius_ratio = r;
    result.search.push_back(measure_macro(packing, trial, build, o.tensile));
    const MacroMeasurement& m = result.search.back();
    const auto done = static_cast<double>(result.search.size());
    log::info("  r_mu = {:.5f}: nu = {:.4f} (x {:.4f}, y {:.4f}, z {:.4f}), E/E_mu = {:.4f}; evaluation {} of at "
              "most {}, {:.0f} s ({:.0f} s each)",
              r, m.mean_poisson_ratio(), m.poisson_ratio.x(), m.poisson_ratio.y(), m.poisson_ratio.z(),
              m.mean_youngs_modulus() / youngs_target, result.search.size(), most, elapsed(), elapsed() / done);
    return m.mean_poisson_ratio() - poisson_target;
  };

  // Reachable range first: nu decreases with r_mu, so the ends of the interval bound it.
  const double lo = o.radius_ratio_min, hi = o.radius_ratio_max;
  const double f_lo = evaluate(lo), f_hi = evaluate(hi);
  result.poisson_max = f_lo + poisson_target;
  result.poisson_min = f_hi + poisson_target;
  log::info("  reachable nu on this packing: [{:.4f}, {:.4f}] for r_mu in [{}, {}]", result.poisson_min,
            result.poisson_max, lo, hi);
  if (f_lo < -o.poisson_tolerance)
    throw UserError(fmt::format("{}: poisson_ratio = {} is not reachable on this packing: the largest is {:.4f}, "
                                "at radius_ratio = {} (the search limit). Lower the target, or use a packing with a "
                                "lower coordination number (nu grows as the lattice approaches isostaticity)",
                                material.name, poisson_target, result.poisson_max, lo));
  if (f_hi > o.poisson_tolerance)
    throw UserError(fmt::format("{}: poisson_ratio = {} is not reachable on this packing: the smallest is {:.4f}, "
                                "at radius_ratio = {} (the search limit). Raise the target or the radius ratio limit",
                                material.name, poisson_target, result.poisson_min, hi));

  // Safeguarded secant (regula falsi with the Illinois modification) on the bracket [a, b].
  double a = lo, fa = f_lo, b = hi, fb = f_hi;
  double r = 0, f = 0;
  if (std::abs(fa) <= o.poisson_tolerance) {
    r = a, f = fa;
  } else if (std::abs(fb) <= o.poisson_tolerance) {
    r = b, f = fb;
  } else {
    // Start from the affine estimate (docs/theory/calibration.md) when it lies inside the bracket.
    const double lambda0 = (1.0 - 4.0 * poisson_target) / (1.0 + poisson_target);
    r = lambda0 > 0 ? std::clamp(std::sqrt(4.0 * lambda0 / 3.0), a, b) : 0.5 * (a + b);
    int side = 0;
    for (int it = 0; it < o.max_iterations; ++it) {
      f = evaluate(r);
      if (std::abs(f) <= o.poisson_tolerance) break;
      if (f > 0) {  // nu too large: r too small
        a = r, fa = f;
        if (side == 1) fb *= 0.5;
        side = 1;
      } else {
        b = r, fb = f;
        if (side == -1) fa *= 0.5;
        side = -1;
      }
      r = b - fb * (b - a) / (fb - fa);
      if (it + 1 == o.max_iterations)
        throw UserError(fmt::format("{}: the radius ratio search did not reach |nu - {}| <= {} in {} iterations "
                                    "(last nu = {:.4f}); raise calibration.max_iterations",
                                    material.name, poisson_target, o.poisson_tolerance, o.max_iterations,
                                    f + poisson_target));
    }
  }
  const MacroMeasurement& found = *std::find_if(result.search.rbegin(), result.search.rend(),
                                                [&](const MacroMeasurement& m) { return m.radius_ratio == r; });
  result.micro = material;
  result.micro.radius_ratio = r;
  result.micro.youngs_modulus_micro = youngs_target * youngs_target / found.mean_youngs_modulus();
  result.check = measure_macro(packing, result.micro, build, o.tensile);
  log::info("  calibrated: E_mu = {:.5g} Pa, r_mu = {:.5f}; check E = {:.5g} Pa, nu = {:.4f}",
            result.micro.youngs_modulus_micro, r, result.check.mean_youngs_modulus(), result.check.mean_poisson_ratio());
  return result;
}

}  // namespace cobeam
