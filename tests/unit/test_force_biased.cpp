// Force-biased generator: no overlaps, walls, target fraction, determinism, the radius distribution
// (the same size factors as LS), stop reasons and settings checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/force_biased.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"
#include "support/ks_test.hpp"

namespace cobeam {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FbSettings small_run(std::size_t n, double target) {
  FbSettings s;
  s.box.hi = Vec3(1.0, 1.0, 1.0);
  s.particles = n;
  s.target_fraction = target;
  s.seed = 7;
  return s;
}

// Every pair against brute force (N^2 / 2), which checks the generator's own final cell check too.
// Overlaps must stay at round-off: 1e-12 relative.
TEST(ForceBiasedPacking, NoOverlapsBruteForce) {
  FbSettings s = small_run(500, 0.55);
  s.box.lo = Vec3(-0.5, 1.0, 2.0);  // an offset, non-cubic box
  s.box.hi = Vec3(0.5, 2.2, 2.9);
  const FbResult r = generate_force_biased_packing(s);
  const Packing& p = r.packing;
  ASSERT_EQ(p.size(), 500u);
  double worst = -kInf;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double sigma = p.radius[i] + p.radius[j];
      worst = std::max(worst, (sigma - (p.centre[j] - p.centre[i]).norm()) / sigma);
    }
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(r.max_overlap, 1e-12);
  EXPECT_GE(r.max_overlap, worst - 1e-15);  // the cell check sees the worst pair
  EXPECT_EQ(r.stop, FbResult::Stop::target_fraction) << r.stop_reason;
}

// Every sphere lies inside the six walls (centre +- radius), to 1e-12 of its radius.
TEST(ForceBiasedPacking, WallsAreRespected) {
  FbSettings s = small_run(800, 0.58);
  s.box.lo = Vec3(0.0, 0.0, 0.0);
  s.box.hi = Vec3(1.0, 0.7, 1.3);
  const FbResult r = generate_force_biased_packing(s);
  const Packing& p = r.packing;
  double worst = -kInf;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, (p.radius[i] - (p.centre[i][k] - p.box.lo[k])) / p.radius[i]);
      worst = std::max(worst, (p.radius[i] - (p.box.hi[k] - p.centre[i][k])) / p.radius[i]);
    }
  EXPECT_LE(worst, 1e-12);
  EXPECT_NEAR(r.max_wall_overlap, worst, 1e-15);
}

// N = 2000 at 0.60 with radii uniform +-20 %: the target is reached (within 0.002; in fact exactly,
// since the radii are then set to the target scale).
TEST(ForceBiasedPacking, ReachesTheTargetFraction) {
  FbSettings s = small_run(2000, 0.60);
  s.contraction = 8000;  // 40 % of these spheres lie in the wall layers: a slower schedule
  const FbResult r = generate_force_biased_packing(s);
  EXPECT_EQ(r.stop, FbResult::Stop::target_fraction) << r.stop_reason;
  EXPECT_NEAR(r.fraction, 0.60, 0.002);
  double solid = 0;
  for (const double radius : r.packing.radius) solid += 4.0 / 3.0 * M_PI * radius * radius * radius;
  EXPECT_NEAR(solid / r.packing.box.volume(), r.fraction, 1e-12);
  EXPECT_LE(r.max_overlap, 1e-12);
  EXPECT_GT(r.iterations, 0);
}

TEST(ForceBiasedPacking, SameSeedSamePackingBitForBit) {
  FbSettings s = small_run(1000, 0.58);
  const FbResult a = generate_force_biased_packing(s);
  const FbResult b = generate_force_biased_packing(s);
  ASSERT_EQ(a.packing.size(), b.packing.size());
  EXPECT_EQ(std::memcmp(a.packing.centre.data(), b.packing.centre.data(), a.packing.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.packing.radius.data(), b.packing.radius.data(), a.packing.size() * sizeof(double)), 0);
  EXPECT_EQ(a.iterations, b.iterations);
  s.seed = 8;
  const FbResult c = generate_force_biased_packing(s);
  EXPECT_NE(std::memcmp(a.packing.centre.data(), c.packing.centre.data(), a.packing.size() * sizeof(Vec3)), 0);
}

using test::ks_statistic;

// The size factors only: one iteration, then a_i = radius_i / radius_scale.
std::vector<double> size_factors(RadiusDistribution distribution, double spread, std::size_t n) {
  FbSettings s = small_run(n, 0.3);
  s.distribution = distribution;
  s.spread = spread;
  s.max_iterations = 1;
  s.seed = 11;
  const FbResult r = generate_force_biased_packing(s);
  EXPECT_EQ(r.stop, FbResult::Stop::iteration_limit) << r.stop_reason;
  std::vector<double> a;
  for (const double radius : r.packing.radius) a.push_back(radius / r.radius_scale);
  return a;
}

TEST(ForceBiasedRadii, MatchTheRequestedDistribution) {
  const std::size_t n = 20000;
  const double critical = 1.9495 / std::sqrt(static_cast<double>(n));
  const std::vector<double> u = size_factors(RadiusDistribution::uniform, 0.2, n);
  const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
  EXPECT_GE(*lo, 0.8 - 1e-12);
  EXPECT_LE(*hi, 1.2 + 1e-12);
  EXPECT_LT(ks_statistic(u, [](double x) { return std::clamp((x - 0.8) / 0.4, 0.0, 1.0); }), critical);
  const double sigma = 0.3;
  const std::vector<double> g = size_factors(RadiusDistribution::lognormal, sigma, n);
  EXPECT_LT(ks_statistic(g, [sigma](double x) { return 0.5 * std::erfc(-std::log(x) / (sigma * std::sqrt(2.0))); }),
            critical);
  for (const double a : size_factors(RadiusDistribution::monodisperse, 0.2, 1000)) EXPECT_NEAR(a, 1.0, 1e-12);
}

// The same seed draws the same radii as LS (the sampling code is shared), up to the order.
TEST(ForceBiasedRadii, SameRadiiAsLubachevskyStillinger) {
  FbSettings f = small_run(3000, 0.3);
  f.max_iterations = 1;
  LsSettings l;
  l.box = f.box;
  l.particles = f.particles;
  l.target_fraction = f.target_fraction;
  l.max_events = 1;
  l.seed = f.seed;
  const FbResult fr = generate_force_biased_packing(f);
  const LsResult lr = generate_ls_packing(l);
  std::vector<double> a, b;
  for (const double r : fr.packing.radius) a.push_back(r / fr.radius_scale);
  for (const double r : lr.packing.radius) b.push_back(r / lr.radius_scale);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-12) << i;
}

// Above random close packing the two scales meet first: stalled, still without overlaps.
TEST(ForceBiasedPacking, StallIsReportedAboveRandomClosePacking) {
  FbSettings s = small_run(500, 0.70);
  s.contraction = 100;
  const FbResult r = generate_force_biased_packing(s);
  EXPECT_EQ(r.stop, FbResult::Stop::stalled) << r.stop_reason;
  EXPECT_LT(r.fraction, 0.70);
  EXPECT_GT(r.fraction, 0.5);
  EXPECT_LE(r.max_overlap, 0.0);
}

TEST(ForceBiasedPacking, ProgressIsReported) {
  FbSettings s = small_run(500, 0.58);
  int calls = 0;
  double last = 0;
  s.progress = [&](const FbProgress& p) {
    ++calls;
    EXPECT_GE(p.outer_fraction, p.fraction);
    EXPECT_GT(p.iterations_per_second, 0.0);
    last = p.fraction;
  };
  const FbResult r = generate_force_biased_packing(s);
  EXPECT_GE(calls, r.iterations / 100 - 1);
  EXPECT_GT(calls, 0);
  EXPECT_LT(last, 0.58);
}

TEST(ForceBiasedPacking, InvalidSettingsAreUserErrors) {
  auto throws = [](const std::function<void(FbSettings&)>& change) {
    FbSettings s = small_run(100, 0.5);
    change(s);
    EXPECT_THROW(generate_force_biased_packing(s), UserError);
  };
  throws([](FbSettings& s) { s.particles = 0; });
  throws([](FbSettings& s) { s.target_fraction = 1.0; });
  throws([](FbSettings& s) { s.target_fraction = 0.0; });
  throws([](FbSettings& s) { s.initial_outer_fraction = 0.4; });
  throws([](FbSettings& s) { s.contraction = 0.5; });
  throws([](FbSettings& s) { s.max_iterations = -1; });
  throws([](FbSettings& s) { s.spread = 1.0; });
  throws([](FbSettings& s) { s.box.hi = Vec3(1.0, 0.0, 1.0); });
  throws([](FbSettings& s) {  // one sphere at 0.6 is wider than the box
    s.particles = 1;
    s.target_fraction = 0.6;
  });
}

}  // namespace
}  // namespace cobeam
