// Lubachevsky-Stillinger packings, statistical checks: the radius distributions (Kolmogorov-Smirnov
// against the requested CDF), the equation of state of the hard-sphere fluid (Carnahan-Starling),
// and the isotropy of the contact fabric of a dense packing.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <vector>

#include "cobeam/packing/cell_list.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"
#include "support/ks_test.hpp"

namespace cobeam {
namespace {

using test::ks_statistic;

// Critical value of D at significance alpha = 1e-3 (asymptotic, fine for n in the thousands):
// sqrt(-ln(alpha / 2) / 2) / sqrt(n) = 1.9495 / sqrt(n). With a fixed seed the test is
// deterministic; a correct generator fails it for 0.1 % of seeds.
double ks_critical(std::size_t n) { return 1.9495 / std::sqrt(static_cast<double>(n)); }

// The size factors only: the radii are drawn before the dynamics, so one event is enough.
LsResult radii_only(RadiusDistribution distribution, double spread, std::size_t n) {
  LsSettings s;
  s.box.hi = Vec3(1.0, 1.0, 1.0);
  s.particles = n;
  s.distribution = distribution;
  s.spread = spread;
  s.target_fraction = 0.3;
  s.max_events = 1;
  s.seed = 11;
  return generate_ls_packing(s);
}

TEST(LsRadii, UniformMatchesTheRequestedCdf) {
  const double d = 0.2;
  const std::size_t n = 20000;
  const LsResult r = radii_only(RadiusDistribution::uniform, d, n);
  std::vector<double> a;
  for (const double radius : r.packing.radius) a.push_back(radius / r.radius_scale);
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  EXPECT_GE(*lo, 1.0 - d - 1e-12);
  EXPECT_LE(*hi, 1.0 + d + 1e-12);
  const auto uniform = [d](double x) { return std::clamp((x - (1.0 - d)) / (2.0 * d), 0.0, 1.0); };
  EXPECT_LT(ks_statistic(a, uniform), ks_critical(n));
  // The test has power: the same radii against a 25 % spread fail it by far.
  const auto wider = [](double x) { return std::clamp((x - 0.75) / 0.5, 0.0, 1.0); };
  EXPECT_GT(ks_statistic(a, wider), 5.0 * ks_critical(n));
}

TEST(LsRadii, LognormalMatchesTheRequestedCdf) {
  const double sigma = 0.25;
  const std::size_t n = 20000;
  const LsResult r = radii_only(RadiusDistribution::lognormal, sigma, n);
  std::vector<double> z;  // ln(R / R_median) / sigma ~ N(0, 1)
  for (const double radius : r.packing.radius) z.push_back(std::log(radius / r.radius_scale) / sigma);
  const auto normal = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  EXPECT_LT(ks_statistic(z, normal), ks_critical(n));
  const auto too_narrow = [](double x) { return 0.5 * std::erfc(-x / (0.8 * std::sqrt(2.0))); };
  EXPECT_GT(ks_statistic(z, too_narrow), 3.0 * ks_critical(n));
}

// Equation of state: a slowly grown periodic monodisperse fluid at phi = 0.45 must have the
// Carnahan-Starling compressibility factor Z = (1 + p + p^2 - p^3) / (1 - p)^3 = 9.385 (accurate to
// a fraction of a percent against simulation at this density). The estimate is the collisional
// virial of the last thermostat interval (~10 collisions per particle, ~1 % noise) of a run that
// is not quite in equilibrium (growth rate 1e-3): tolerance 5 % (seeds 5, 6, 7 give Z / Z_CS =
// 0.999, 0.988, 1.008). This checks the collision rule (a wrong impulse changes the virial) and
// the pressure the jamming criterion uses. Runtime about 3 s.
TEST(LsPhysics, FluidPressureMatchesCarnahanStarling) {
  LsSettings s;
  s.box.hi = Vec3(1.0, 1.0, 1.0);
  s.particles = 2000;
  s.distribution = RadiusDistribution::monodisperse;
  s.target_fraction = 0.45;
  s.growth_rate = 1e-3;
  s.periodic = {true, true, true};
  s.seed = 5;
  const LsResult r = generate_ls_packing(s);
  ASSERT_EQ(r.stop, LsResult::Stop::target_fraction) << r.stop_reason;
  const double p = 0.45;
  const double z_cs = (1.0 + p + p * p - p * p * p) / std::pow(1.0 - p, 3);
  EXPECT_NEAR(r.reduced_pressure / z_cs, 1.0, 0.05) << "Z = " << r.reduced_pressure << ", CS " << z_cs;
}

// Contact fabric of a dense packing, N = 10 000 (runtime about 4 s here). Pairs with a gap below
// 5e-2 of the mean diameter count as contacts: at phi = 0.60 (below jamming, so few pairs touch
// exactly) that gives Z = 6.7, near the coordination bonding aims at (2e-2 gives Z = 4.8, 1e-2 gives
// 3.2). F = <n (x) n> over them; the eigenvalues of an isotropic fabric are all 1/3, and here they
// must lie within 10 % of each other (the brief's tolerance; measured spread 0.7 % over 34 000
// contacts, 1.1 % over the 19 500 of the bulk). Checked on the whole walled cube and on the bulk
// (contact points more than 2 mean diameters from every wall), where wall layering cannot average out.
TEST(LsFabric, ContactFabricIsIsotropic) {
  LsSettings s;
  s.box.hi = Vec3(1.0, 1.0, 1.0);
  s.particles = 10000;
  s.target_fraction = 0.60;
  s.growth_rate = 1e-2;
  s.seed = 3;
  const auto start = std::chrono::steady_clock::now();
  const LsResult r = generate_ls_packing(s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.stop, LsResult::Stop::target_fraction) << r.stop_reason;
  EXPECT_LE(r.max_overlap, 1e-12);
  const Packing& p = r.packing;
  const double mean_d = 2.0 * p.mean_radius();
  const double tol = 5e-2 * mean_d;
  const CellList cells(p.centre, p.box, 2.0 * p.max_radius() + tol);
  Mat3 all = Mat3::Zero(), bulk = Mat3::Zero();
  std::size_t n_all = 0, n_bulk = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    cells.for_each_near(p.centre[i], [&](std::size_t j) {
      if (j <= i) return;
      const Vec3 d = p.centre[j] - p.centre[i];
      if (d.norm() - p.radius[i] - p.radius[j] > tol) return;
      const Vec3 n = d.normalized();
      all += n * n.transpose();
      ++n_all;
      const Vec3 mid = 0.5 * (p.centre[i] + p.centre[j]);
      if (((mid - p.box.lo).array() > 2.0 * mean_d).all() && ((p.box.hi - mid).array() > 2.0 * mean_d).all()) {
        bulk += n * n.transpose();
        ++n_bulk;
      }
    });
  }
  const double z = 2.0 * static_cast<double>(n_all) / static_cast<double>(p.size());
  EXPECT_GT(z, 5.0);
  EXPECT_LT(z, 8.0);
  for (auto [f, count] : {std::pair{all, n_all}, std::pair{bulk, n_bulk}}) {
    ASSERT_GT(count, 10000u);
    f /= static_cast<double>(count);
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(f);
    const Vec3 lambda = eig.eigenvalues();
    EXPECT_NEAR(lambda.sum(), 1.0, 1e-12);
    EXPECT_LT((lambda.maxCoeff() - lambda.minCoeff()) / lambda.minCoeff(), 0.10)
        << "eigenvalues " << lambda.transpose() << " from " << count << " contacts (Z = " << z << ")";
  }
  RecordProperty("seconds", std::to_string(seconds));
}

}  // namespace
}  // namespace cobeam
