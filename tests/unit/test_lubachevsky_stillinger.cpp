// Lubachevsky-Stillinger generator: kinematics of growing spheres, the collision rule, and the
// generator's contracts (no overlaps, target fraction, determinism, stop criteria, settings checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"

namespace cobeam {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

LsSettings small_run(std::size_t n, double target, bool periodic = false) {
  LsSettings s;
  s.box.hi = Vec3(1.0, 1.0, 1.0);
  s.particles = n;
  s.target_fraction = target;
  s.growth_rate = 1e-2;
  s.periodic = {periodic, periodic, periodic};
  s.seed = 7;
  return s;
}

// Exact answers of hand-worked cases; tolerance 1e-12 relative (a few roundings of O(1) numbers).
TEST(LsKinematics, PairContactTimeHandCases) {
  using ls_detail::pair_contact_time;
  const Vec3 dr(5.0, 0.0, 0.0);
  // head-on, no growth: the gap 3 closes at speed 1
  EXPECT_NEAR(pair_contact_time(dr, Vec3(-1.0, 0.0, 0.0), 2.0, 0.0), 3.0, 1e-12);
  // head-on with growth: the gap closes at 1 + 0.5
  EXPECT_NEAR(pair_contact_time(dr, Vec3(-1.0, 0.0, 0.0), 2.0, 0.5), 2.0, 1e-12);
  // at rest: growth alone closes the gap
  EXPECT_NEAR(pair_contact_time(dr, Vec3::Zero(), 2.0, 0.1), 30.0, 1e-11);
  // separating slower than the surfaces grow: caught up at gap / (g - u)
  EXPECT_NEAR(pair_contact_time(dr, Vec3(0.2, 0.0, 0.0), 2.0, 0.5), 10.0, 1e-11);
  // separating faster than they grow, or passing by without growth: never
  EXPECT_EQ(pair_contact_time(dr, Vec3(1.0, 0.0, 0.0), 2.0, 0.5), kInf);
  EXPECT_EQ(pair_contact_time(Vec3(5.0, 3.0, 0.0), Vec3(-1.0, 0.0, 0.0), 2.0, 0.0), kInf);
  // touching and approaching in the growing frame: now
  EXPECT_EQ(pair_contact_time(Vec3(2.0, 0.0, 0.0), Vec3(0.0, 0.0, 0.0), 2.0, 0.1), 0.0);
  // touching and separating faster than growth: never again
  EXPECT_EQ(pair_contact_time(Vec3(2.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 2.0, 0.1), kInf);
}

// Random pairs: the returned time is a root of |dr + du tau| = sigma + g tau (residual below 1e-9 of
// the scale, doubles with a quadratic solve in the form without cancellation), and no earlier time
// on a grid of 200 points has the spheres touching (the first root, not the second); for a miss,
// no time on a grid up to 1000 has them touching.
TEST(LsKinematics, PairContactTimeIsTheFirstRoot) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double sigma = 1.0 + 0.5 * (u(rng) + 1.0);
    const Vec3 dr = Vec3(u(rng), u(rng), u(rng)).normalized() * (sigma + 2.0 * (u(rng) + 1.0));
    const Vec3 du(u(rng), u(rng), u(rng));
    const double g = 0.05 * (u(rng) + 1.0);
    const double tau = ls_detail::pair_contact_time(dr, du, sigma, g);
    ASSERT_GE(tau, 0.0);
    if (tau == kInf) {
      // a miss is only possible when the pair separates faster than it grows in the long run
      EXPECT_GE(du.squaredNorm(), g * g);
      for (int k = 0; k <= 2000; ++k) {
        const double t = 0.5 * k;
        ASSERT_GT((dr + du * t).norm(), sigma + g * t) << "missed contact in trial " << trial;
      }
      continue;
    }
    ++hits;
    const double residual = (dr + du * tau).norm() - (sigma + g * tau);
    EXPECT_NEAR(residual, 0.0, 1e-9 * (sigma + g * tau)) << "trial " << trial;
    for (int k = 1; k < 200; ++k) {
      const double t = tau * k / 200.0;
      ASSERT_GT((dr + du * t).norm(), sigma + g * t) << "earlier contact in trial " << trial;
    }
  }
  EXPECT_GT(hits, 150);  // 211 of the 2000 random pairs meet with this seed
}

// The collision rule of docs/theory/packings.md: the gap rate u_n - g is reversed exactly (1e-15:
// one rounding), each particle takes half of the change (equal masses), and the floor keeps a
// grazing pair separating.
TEST(LsKinematics, CollisionReversesTheGapRate) {
  const double g = 0.1;
  for (const double un : {-1.0, -0.3, 0.0, 0.05}) {
    const double w = ls_detail::pair_collision_impulse(un, g);
    const double un_after = un + 2.0 * w;  // v_j += w n, v_i -= w n
    EXPECT_NEAR(un_after - g, -(un - g), 1e-15) << "u_n " << un;
    EXPECT_GT(un_after - g, 0.0);
  }
  EXPECT_EQ(ls_detail::pair_collision_impulse(g, g), 1e-10);  // grazing: the floor
}

// Pair check against brute force on small N: every pair (N^2 / 2) is compared, so the generator's
// own cell-based final check is checked too. Overlaps must stay at round-off: 1e-12 relative.
void expect_no_overlaps(const LsResult& r, bool periodic) {
  const Packing& p = r.packing;
  const Vec3 size = p.box.size();
  double worst = -kInf, worst_wall = -kInf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.centre[j] - p.centre[i];
      if (periodic)
        for (int k = 0; k < 3; ++k) d[k] -= size[k] * std::round(d[k] / size[k]);
      const double sigma = p.radius[i] + p.radius[j];
      worst = std::max(worst, (sigma - d.norm()) / sigma);
    }
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(p.centre[i][k], p.box.lo[k]);
      ASSERT_LE(p.centre[i][k], p.box.hi[k]);
      if (periodic) continue;
      const double r_i = p.radius[i];
      worst_wall = std::max(worst_wall, (r_i - (p.centre[i][k] - p.box.lo[k])) / r_i);
      worst_wall = std::max(worst_wall, (r_i - (p.box.hi[k] - p.centre[i][k])) / r_i);
    }
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_NEAR(r.max_overlap, worst, 1e-15);
  if (!periodic) {
    EXPECT_LE(worst_wall, 1e-12);
    EXPECT_NEAR(r.max_wall_overlap, worst_wall, 1e-15);
  }
}

// 500 spheres in a walled cube (7.5 mean diameters wide) jam near 0.58 overall: the wall layers
// are loose, so this one stops at 0.55.
TEST(LsPacking, NoOverlapsWalled) {
  LsSettings s = small_run(500, 0.55);
  s.box.lo = Vec3(-0.5, 1.0, 2.0);  // an offset, non-cubic box
  s.box.hi = s.box.lo + Vec3(1.0, 1.2, 0.9);
  const LsResult r = generate_ls_packing(s);
  EXPECT_EQ(r.stop, LsResult::Stop::target_fraction) << r.stop_reason;
  EXPECT_GT(r.collisions, 10000);
  EXPECT_GT(r.wall_collisions, 0);
  expect_no_overlaps(r, false);
}

TEST(LsPacking, NoOverlapsPeriodic) {
  LsSettings s = small_run(500, 0.62, true);
  s.box.lo = Vec3(-0.5, 1.0, 2.0);
  s.box.hi = s.box.lo + Vec3(1.0, 1.2, 0.9);
  s.distribution = RadiusDistribution::lognormal;
  s.spread = 0.15;
  const LsResult r = generate_ls_packing(s);
  EXPECT_EQ(r.stop, LsResult::Stop::target_fraction) << r.stop_reason;
  EXPECT_EQ(r.wall_collisions, 0);
  expect_no_overlaps(r, true);
}

// The run stops at s(t) = target exactly, so the only difference is the rounding of the volume sum
// (1e-12); the brief asks for 0.002.
TEST(LsPacking, ReachesTheTargetFraction) {
  const LsResult r = generate_ls_packing(small_run(2000, 0.60));
  ASSERT_EQ(r.stop, LsResult::Stop::target_fraction) << r.stop_reason;
  EXPECT_NEAR(r.fraction, 0.60, 0.002);
  EXPECT_NEAR(r.packing.packing_fraction(), 0.60, 1e-12);
  EXPECT_NE(r.stop_reason.find("target packing fraction 0.6"), std::string::npos) << r.stop_reason;
  EXPECT_GT(r.reduced_pressure, 5.0);  // a dense hard-sphere fluid (Carnahan-Starling at 0.5: 13)
  EXPECT_LE(r.max_overlap, 1e-12);
}

// Single-threaded with a fixed event order: the same seed gives the same doubles (exact compare).
TEST(LsPacking, SameSeedSamePackingBitForBit) {
  LsSettings s = small_run(400, 0.5);
  const LsResult a = generate_ls_packing(s);
  const LsResult b = generate_ls_packing(s);
  ASSERT_EQ(a.packing.size(), b.packing.size());
  EXPECT_EQ(a.events, b.events);
  for (std::size_t k = 0; k < a.packing.size(); ++k) {
    ASSERT_EQ(a.packing.centre[k], b.packing.centre[k]) << "particle " << k;
    ASSERT_EQ(a.packing.radius[k], b.packing.radius[k]) << "particle " << k;
  }
  s.seed = 8;
  const LsResult c = generate_ls_packing(s);
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.packing.size(); ++k) same += a.packing.centre[k] == c.packing.centre[k] ? 1 : 0;
  EXPECT_EQ(same, 0u);
  EXPECT_NE(a.packing.radius[0], c.packing.radius[0]);
}

TEST(LsPacking, MonodisperseRadiiAreEqual) {
  LsSettings s = small_run(300, 0.5);
  s.distribution = RadiusDistribution::monodisperse;
  const LsResult r = generate_ls_packing(s);
  for (const double radius : r.packing.radius) EXPECT_EQ(radius, r.radius_scale);
  EXPECT_NEAR(r.fraction, 0.5, 1e-12);
}

TEST(LsPacking, EventLimitStopsAndSaysSo) {
  LsSettings s = small_run(300, 0.6);
  s.max_events = 5000;
  const LsResult r = generate_ls_packing(s);
  EXPECT_EQ(r.stop, LsResult::Stop::event_limit);
  EXPECT_EQ(r.events, 5000);
  EXPECT_NE(r.stop_reason.find("event limit 5000"), std::string::npos) << r.stop_reason;
  EXPECT_LT(r.fraction, 0.6);
  EXPECT_LE(r.max_overlap, 1e-12);
}

TEST(LsPacking, ProgressIsReported) {
  LsSettings s = small_run(2000, 0.5, true);
  std::vector<LsProgress> seen;
  s.progress = [&](const LsProgress& p) { seen.push_back(p); };
  const LsResult r = generate_ls_packing(s);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(static_cast<std::int64_t>(seen.size()), r.events / 100000);
  for (std::size_t k = 1; k < seen.size(); ++k) {
    EXPECT_GT(seen[k].events, seen[k - 1].events);
    EXPECT_GE(seen[k].fraction, seen[k - 1].fraction);
  }
  EXPECT_GT(seen.back().events_per_second, 0.0);
  EXPECT_LE(seen.back().fraction, 0.5);
}

// Above random close packing (0.70 with 20 % polydispersity) the run must end by the jamming
// criterion (reduced pressure above the threshold) or the stall detector, and quickly: 500
// spheres, well under 10 s here (about 1 s measured).
TEST(LsPacking, StopsAtJammingAboveRandomClosePacking) {
  LsSettings s = small_run(500, 0.70);
  const auto start = std::chrono::steady_clock::now();
  const LsResult r = generate_ls_packing(s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.stop == LsResult::Stop::jammed || r.stop == LsResult::Stop::stalled) << r.stop_reason;
  EXPECT_GT(r.reduced_pressure, 1e9 * (r.stop == LsResult::Stop::jammed ? 1.0 : 0.0));
  EXPECT_GT(r.fraction, 0.55);
  EXPECT_LT(r.fraction, 0.70);
  EXPECT_LE(r.max_overlap, 1e-12);
  EXPECT_LT(seconds, 10.0);
}

TEST(LsPacking, StallIsReportedWhenThePressureThresholdIsOutOfReach) {
  LsSettings s = small_run(200, 0.70);
  s.jamming_pressure = 1e300;  // only the stall detector can end this run
  const LsResult r = generate_ls_packing(s);
  EXPECT_EQ(r.stop, LsResult::Stop::stalled) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("stalled"), std::string::npos);
  EXPECT_LE(r.max_overlap, 1e-12);
}

TEST(LsPacking, InvalidSettingsAreUserErrors) {
  const LsSettings good = small_run(100, 0.5);
  auto with = [&](auto change) {
    LsSettings s = good;
    change(s);
    return s;
  };
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.particles = 0; })), UserError);
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.target_fraction = 1.2; })), UserError);
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.growth_rate = 0; })), UserError);
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.spread = 1.0; })), UserError);
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.box.hi.z() = 0; })), UserError);
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.max_events = -1; })), UserError);
  // a periodic box must hold 3 neighbour cells per axis
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) {
                 s.periodic = {true, true, true};
                 s.particles = 20;
               })),
               UserError);
  // a walled slab thinner than a particle
  EXPECT_THROW(generate_ls_packing(with([](LsSettings& s) { s.box.hi.z() = 0.01; })), UserError);
}

}  // namespace
}  // namespace cobeam
