// Crack analysis of RDEF removals (damage/crack_analysis): radial branches, the interface zone, the
// polar basis, the first criterion removal, the median radius curve and removals.csv, on synthetic
// removals whose answer is known by hand.
#include "cobeam/damage/crack_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cobeam/core/error.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::analyse_cracks;
using cobeam::CrackAnalysis;
using cobeam::CrackAnalysisOptions;
using cobeam::CylinderAxis;
using cobeam::RemovedParticle;
using cobeam::Vec3;
constexpr double kPi = std::numbers::pi;

constexpr double kD = 1e-3;       // mean diameter, m
constexpr double kR = 10 * kD;    // inclusion radius, m
const Vec3 kCentre(0.05, 0.05, 0.05);

// The inclusion along x through the cube's centre: e1 = y, e2 = z.
CylinderAxis x_axis() { return {kCentre, Vec3::UnitX(), kR}; }

CrackAnalysisOptions options() {
  CrackAnalysisOptions o;
  o.mean_diameter = kD;
  return o;
}

RemovedParticle removal(const Vec3& x, std::int64_t step = 1, double temperature_change = 10, std::uint8_t phase = 0,
                        bool orphan = false) {
  static std::uint32_t next_id = 0;
  return {next_id++, step, step * 1e-7, temperature_change, x, phase, orphan ? 0.0 : 5e7, orphan};
}

// A point at radius r, polar angle theta and axial offset t about x_axis().
Vec3 at(double r, double theta, double t = 0) {
  return kCentre + t * Vec3::UnitX() + r * (std::cos(theta) * Vec3::UnitY() + std::sin(theta) * Vec3::UnitZ());
}

// A radial line from R + 0.5 d outward, spacing 0.9 d, 15 points: (r - R)/d = 0.5 + 0.9 k. Those with
// k >= 2 (2.3 d and beyond) lie outside the default interface zone of 2 d.
void add_line(std::vector<RemovedParticle>& out, double theta) {
  for (int k = 0; k < 15; ++k) out.push_back(removal(at(kR + (0.5 + 0.9 * k) * kD, theta)));
}
constexpr double kLineInner = kR + 2.3 * kD, kLineOuter = kR + 13.1 * kD;
constexpr std::size_t kLineBranchParticles = 13;

// A ring just outside the interface, at R + 0.5 d, neighbours 0.9 d apart or less.
void add_ring(std::vector<RemovedParticle>& out) {
  const double r = kR + 0.5 * kD;
  const int n = static_cast<int>(std::ceil(2 * kPi * r / (0.9 * kD)));
  for (int j = 0; j < n; ++j) out.push_back(removal(at(r, 2 * kPi * j / n + 0.01)));
}

TEST(CrackAnalysis, ThreeRadialLinesAreThreeBranches) {
  std::vector<RemovedParticle> removed;
  for (double theta : {0.0, 2 * kPi / 3, 4 * kPi / 3}) add_line(removed, theta);
  // Left out of the clustering: an inclusion particle and an orphan beyond the interface zone.
  removed.push_back(removal(at(kR + 5 * kD, kPi / 3), 1, 10, 1));
  removed.push_back(removal(at(kR + 5 * kD, -kPi / 3), 1, 10, 0, true));

  const CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  ASSERT_EQ(a.branches.size(), 3u);
  const double expected[] = {-2 * kPi / 3, 0, 2 * kPi / 3};  // ordered by angle in (-pi, pi]
  for (int b = 0; b < 3; ++b) {
    EXPECT_NEAR(a.branches[b].polar_angle, expected[b], 1e-9) << b;
    EXPECT_NEAR(a.branches[b].inner_radius, kLineInner, 1e-12) << b;
    EXPECT_NEAR(a.branches[b].outer_radius, kLineOuter, 1e-12) << b;
    EXPECT_EQ(a.branches[b].particles, kLineBranchParticles) << b;
  }
  EXPECT_EQ(a.criterion_removals, 46u);
  EXPECT_EQ(a.orphan_removals, 1u);
  ASSERT_EQ(a.branch.size(), removed.size());
  for (std::size_t i = 0; i < removed.size(); ++i) {
    const int line = static_cast<int>(i / 15), k = static_cast<int>(i % 15);
    const int want = line >= 3 || k < 2 ? -1 : (line + 1) % 3;  // line 0 is branch 1, line 2 (4pi/3) branch 0
    EXPECT_EQ(a.branch[i], want) << i;
    EXPECT_NEAR(a.radial_distance[i], (removed[i].position - kCentre).norm(), 1e-15) << i;
  }
}

TEST(CrackAnalysis, RingAtTheInterfaceIsNoBranch) {
  std::vector<RemovedParticle> removed;
  add_ring(removed);
  CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  EXPECT_TRUE(a.branches.empty());
  EXPECT_EQ(a.criterion_removals, removed.size());
  for (int b : a.branch) EXPECT_EQ(b, -1);
  for (double d : a.interface_distance) EXPECT_NEAR(d, 0.5, 1e-9);
  // Without an interface zone the ring is one cluster, but of no radial extent.
  CrackAnalysisOptions o = options();
  o.interface_zone_diameters = 0;
  a = analyse_cracks(removed, x_axis(), o);
  EXPECT_TRUE(a.branches.empty());
}

TEST(CrackAnalysis, RingPlusFourLinesIsFourBranches) {
  std::vector<RemovedParticle> removed;
  add_ring(removed);
  for (double theta : {0.0, kPi / 2, kPi, 3 * kPi / 2}) add_line(removed, theta);
  CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  ASSERT_EQ(a.branches.size(), 4u);
  const double expected[] = {-kPi / 2, 0, kPi / 2, kPi};
  for (int b = 0; b < 4; ++b) {
    EXPECT_NEAR(a.branches[b].polar_angle, expected[b], 1e-9) << b;
    EXPECT_NEAR(a.branches[b].outer_radius - a.branches[b].inner_radius, kLineOuter - kLineInner, 1e-12) << b;
    EXPECT_EQ(a.branches[b].particles, kLineBranchParticles) << b;
  }
  // The ring links the lines when it is not set apart as the interface zone.
  CrackAnalysisOptions o = options();
  o.interface_zone_diameters = 0;
  a = analyse_cracks(removed, x_axis(), o);
  EXPECT_EQ(a.branches.size(), 1u);
}

TEST(CrackAnalysis, ShortClusterIsNoBranchAndOrderDoesNotMatter) {
  std::vector<RemovedParticle> removed;
  for (double theta : {0.0, 2 * kPi / 3, 4 * kPi / 3}) add_line(removed, theta);
  // Two particles 0.9 d apart radially at pi: a cluster of extent 0.9 d < 2 d.
  removed.push_back(removal(at(kR + 6 * kD, kPi)));
  removed.push_back(removal(at(kR + 6.9 * kD, kPi)));
  const CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  ASSERT_EQ(a.branches.size(), 3u);
  EXPECT_EQ(a.branch.end()[-1], -1);
  EXPECT_EQ(a.branch.end()[-2], -1);

  std::vector<RemovedParticle> shuffled = removed;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  const CrackAnalysis b = analyse_cracks(shuffled, x_axis(), options());
  ASSERT_EQ(b.branches.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.branches[k].polar_angle, a.branches[k].polar_angle, 1e-12);
    EXPECT_EQ(b.branches[k].inner_radius, a.branches[k].inner_radius);
    EXPECT_EQ(b.branches[k].outer_radius, a.branches[k].outer_radius);
    EXPECT_EQ(b.branches[k].particles, a.branches[k].particles);
  }
  // Same input, same output, bit for bit.
  const CrackAnalysis c = analyse_cracks(removed, x_axis(), options());
  EXPECT_EQ(c.branch, a.branch);
  EXPECT_EQ(crack_analysis_json(c, options()).dump(), crack_analysis_json(a, options()).dump());
}

TEST(CrackAnalysis, PolarBasisForAxesAlongXYZ) {
  const std::vector<RemovedParticle> none;
  CrackAnalysis a = analyse_cracks(none, {Vec3::Zero(), Vec3(3, 0, 0), 1}, options());
  EXPECT_EQ(a.e1, Vec3::UnitY());
  EXPECT_EQ(a.e2, Vec3::UnitZ());
  EXPECT_EQ(a.axis.direction, Vec3::UnitX());
  a = analyse_cracks(none, {Vec3::Zero(), Vec3(0, 2, 0), 1}, options());
  EXPECT_EQ(a.e1, Vec3::UnitZ());
  EXPECT_EQ(a.e2, Vec3::UnitX());
  a = analyse_cracks(none, {Vec3::Zero(), Vec3(0, 0, 0.5), 1}, options());
  EXPECT_EQ(a.e1, Vec3::UnitX());
  EXPECT_EQ(a.e2, Vec3::UnitY());
}

TEST(CrackAnalysis, RadialDistanceAndAngleAboutAxisAlongY) {
  // Axis along y (given unnormalised) through (1, 2, 3): e1 = z, e2 = x.
  const Vec3 p(1, 2, 3);
  CrackAnalysisOptions o;
  o.mean_diameter = 0.1;
  const std::vector<RemovedParticle> removed = {removal(p + Vec3(0.3, 5, 0.4)), removal(p + Vec3(0, -1, -0.2)),
                                                removal(p + Vec3(-0.6, 0, 0))};
  const CrackAnalysis a = analyse_cracks(removed, {p, Vec3(0, 2, 0), 0.25}, o);
  EXPECT_NEAR(a.radial_distance[0], 0.5, 1e-14);
  EXPECT_NEAR(a.polar_angle[0], std::atan2(0.3, 0.4), 1e-14);
  EXPECT_NEAR(a.interface_distance[0], (0.5 - 0.25) / 0.1, 1e-12);
  EXPECT_NEAR(a.radial_distance[1], 0.2, 1e-14);
  EXPECT_EQ(a.polar_angle[1], kPi);  // on -e1: pi, not -pi
  EXPECT_NEAR(a.interface_distance[1], (0.2 - 0.25) / 0.1, 1e-12);  // inside: negative
  EXPECT_NEAR(a.radial_distance[2], 0.6, 1e-14);
  EXPECT_NEAR(a.polar_angle[2], -kPi / 2, 1e-14);
}

TEST(CrackAnalysis, RadialDistanceAndAngleAboutTiltedAxis) {
  // d = (1, 2, 2)/3. The least aligned box axis is x: e1 = (x - d/3)/|...| = (4, -1, -1)/(3 sqrt 2),
  // e2 = d x e1 = (0, 1, -1)/sqrt 2.
  const Vec3 p(0.1, -0.2, 0.3);
  CrackAnalysisOptions o;
  o.mean_diameter = 0.1;
  const std::vector<RemovedParticle> removed = {removal(p + Vec3(1, 0, 0)), removal(p + Vec3(0, 1, -1)),
                                                removal(p + Vec3(0, 0, 1)), removal(p + Vec3(2, 4, 4))};
  const CrackAnalysis a = analyse_cracks(removed, {p, Vec3(1, 2, 2), 0.5}, o);
  EXPECT_NEAR((a.e1 - Vec3(4, -1, -1) / (3 * std::sqrt(2.0))).norm(), 0, 1e-14);
  EXPECT_NEAR((a.e2 - Vec3(0, 1, -1) / std::sqrt(2.0)).norm(), 0, 1e-14);
  // (1, 0, 0): axial part 1/3, perpendicular (8, -2, -2)/9 = |.| e1.
  EXPECT_NEAR(a.radial_distance[0], 2 * std::sqrt(2.0) / 3, 1e-14);
  EXPECT_NEAR(a.polar_angle[0], 0, 1e-14);
  EXPECT_NEAR(a.interface_distance[0], (2 * std::sqrt(2.0) / 3 - 0.5) / 0.1, 1e-12);
  // (0, 1, -1) is perpendicular to d and along e2.
  EXPECT_NEAR(a.radial_distance[1], std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(a.polar_angle[1], kPi / 2, 1e-14);
  // (0, 0, 1): perpendicular (-2, -4, 5)/9, e1 part -1/(3 sqrt 2), e2 part -1/sqrt 2.
  EXPECT_NEAR(a.radial_distance[2], std::sqrt(5.0) / 3, 1e-14);
  EXPECT_NEAR(a.polar_angle[2], std::atan2(-3.0, -1.0), 1e-14);
  // On the axis.
  EXPECT_NEAR(a.radial_distance[3], 0, 1e-14);
}

TEST(CrackAnalysis, FirstRemovalIsTheEarliestCriterionStep) {
  std::vector<RemovedParticle> removed = {
      removal(at(kR + 0.1 * kD, 0), 5, 10, 0, true),  // earlier, but an orphan
      removal(at(kR + 3.0 * kD, 1), 7),
      removal(at(kR - 1.2 * kD, 2), 7, 10, 1),        // inside the inclusion: |r - R| counts
      removal(at(kR + 0.2 * kD, 3), 9),               // nearer, but later
  };
  CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  EXPECT_NEAR(a.first_removal_interface_distance, 1.2, 1e-9);
  EXPECT_EQ(a.criterion_removals, 3u);
  EXPECT_EQ(a.orphan_removals, 1u);

  removed.resize(1);
  a = analyse_cracks(removed, x_axis(), options());
  EXPECT_TRUE(std::isnan(a.first_removal_interface_distance));
  EXPECT_TRUE(crack_analysis_json(a, options())["first_removal_interface_distance"].is_null());
}

TEST(CrackAnalysis, MedianRadiusGrowsWithOutwardRemovals) {
  for (double direction : {1.0, -1.0}) {  // heating and cooling
    std::vector<RemovedParticle> removed;
    for (int i = 0; i < 50; ++i)
      removed.push_back(removal(at(kR + 0.3 * kD * i, 0.7 * i), 100 + i, direction * (10 + i), 0, i % 7 == 3));
    // An inclusion removal: left out, or the curve would end at its temperature change and radius 0.
    removed.push_back(removal(kCentre, 1000, direction * 500, 1));
    const CrackAnalysis a = analyse_cracks(removed, x_axis(), options(), 20);
    const auto& c = a.median_radius_vs_temperature;
    ASSERT_EQ(c.size(), 20u);
    EXPECT_EQ(c.front().first, direction * 10);
    EXPECT_EQ(c.back().first, direction * 59);
    EXPECT_NEAR(c.front().second, kR, 1e-15);
    EXPECT_NEAR(c.back().second, kR + 0.3 * kD * 24.5, 1e-12);  // median of 50: mean of the 25th and 26th
    for (std::size_t k = 1; k < c.size(); ++k) {
      EXPECT_NEAR(c[k].first - c[k - 1].first, direction * 49.0 / 19, 1e-9) << k;
      EXPECT_GE(c[k].second, c[k - 1].second) << k;
    }
    EXPECT_GT(c.back().second, c.front().second);
  }
  // All at one temperature change: one point.
  const std::vector<RemovedParticle> same = {removal(at(kR, 0), 1, 5), removal(at(kR + kD, 0), 2, 5)};
  const auto c = analyse_cracks(same, x_axis(), options()).median_radius_vs_temperature;
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].second, kR + 0.5 * kD, 1e-15);
}

TEST(CrackAnalysis, EmptyInput) {
  const std::vector<RemovedParticle> none;
  const CrackAnalysis a = analyse_cracks(none, x_axis(), options());
  EXPECT_TRUE(a.branches.empty());
  EXPECT_TRUE(a.radial_distance.empty());
  EXPECT_TRUE(a.branch.empty());
  EXPECT_TRUE(std::isnan(a.first_removal_interface_distance));
  EXPECT_EQ(a.criterion_removals, 0u);
  EXPECT_EQ(a.orphan_removals, 0u);
  EXPECT_TRUE(a.median_radius_vs_temperature.empty());
  const nlohmann::json j = crack_analysis_json(a, options());
  EXPECT_TRUE(j["first_removal_interface_distance"].is_null());
  EXPECT_EQ(j["branches"].size(), 0u);
  EXPECT_EQ(j["interface_radius"], kR);

  const fs::path csv = fs::temp_directory_path() / "cobeam_crack_analysis" / "empty" / "removals.csv";
  fs::remove_all(csv.parent_path());
  cobeam::write_removals_csv(csv, none, a);
  std::ifstream in(csv);
  std::string header, more;
  std::getline(in, header);
  EXPECT_EQ(header.substr(0, 5), "step,");
  EXPECT_FALSE(std::getline(in, more));
}

TEST(CrackAnalysis, CsvHeaderAndRowReadBack) {
  std::vector<RemovedParticle> removed;
  add_line(removed, kPi / 2);
  removed[14].orphan = true;  // the outermost: taking it out does not split the branch
  removed[14].stress = 0;
  const CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  const fs::path csv = fs::temp_directory_path() / "cobeam_crack_analysis" / "damage" / "removals.csv";
  fs::remove_all(csv.parent_path());
  cobeam::write_removals_csv(csv, removed, a);

  std::ifstream in(csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), removed.size() + 1);
  EXPECT_EQ(lines[0],
            "step,time_s,temperature_change_K,particle,phase,orphan,x_m,y_m,z_m,stress_Pa,radial_distance_m,"
            "interface_distance_diameters,polar_angle_rad,branch");
  for (std::size_t i : {std::size_t{3}, std::size_t{14}}) {
    std::vector<std::string> cell;
    std::stringstream row(lines[i + 1]);
    for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 14u) << lines[i + 1];
    const RemovedParticle& p = removed[i];
    EXPECT_EQ(std::stoll(cell[0]), p.step);
    EXPECT_NEAR(std::stod(cell[1]), p.time, 1e-9 * p.time);
    EXPECT_EQ(std::stod(cell[2]), p.temperature_change);
    EXPECT_EQ(std::stoul(cell[3]), p.id);
    EXPECT_EQ(std::stoi(cell[4]), p.phase);
    EXPECT_EQ(std::stoi(cell[5]), p.orphan ? 1 : 0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::stod(cell[6 + k]), p.position[k], 1e-11);
    EXPECT_NEAR(std::stod(cell[9]), p.stress, 1e-3);
    EXPECT_NEAR(std::stod(cell[10]), a.radial_distance[i], 1e-12);
    EXPECT_NEAR(std::stod(cell[11]), a.interface_distance[i], 1e-8);
    EXPECT_NEAR(std::stod(cell[12]), kPi / 2, 1e-9);
    EXPECT_EQ(std::stoi(cell[13]), a.branch[i]);
  }
  EXPECT_EQ(a.branch[3], 0);   // (r - R)/d = 3.2: in the branch
  EXPECT_EQ(a.branch[14], -1);  // an orphan
}

TEST(CrackAnalysis, JsonHasCountsBranchesCurveAndOptions) {
  std::vector<RemovedParticle> removed;
  add_line(removed, 0);
  const CrackAnalysis a = analyse_cracks(removed, x_axis(), options(), 5);
  const nlohmann::json j = crack_analysis_json(a, options());
  EXPECT_EQ(j["criterion_removals"], 15);
  EXPECT_EQ(j["orphan_removals"], 0);
  ASSERT_EQ(j["branches"].size(), 1u);
  EXPECT_NEAR(j["branches"][0]["polar_angle"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(j["branches"][0]["outer_radius"].get<double>(), kLineOuter, 1e-12);
  EXPECT_EQ(j["branches"][0]["particles"], kLineBranchParticles);
  EXPECT_NEAR(j["first_removal_interface_distance"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["median_radius_vs_temperature"]["temperature_change"].size(), 1u);  // one temperature change
  EXPECT_EQ(j["interface_radius"], kR);
  EXPECT_EQ(j["options"]["mean_diameter"], kD);
  EXPECT_EQ(j["options"]["link_diameters"], 1.5);
  EXPECT_EQ(j["options"]["matrix_phase"], 0);
}

TEST(CrackAnalysis, ManyRecordsStayFast) {
  // 1e5 removals on a cubic lattice of spacing d beyond the interface zone: one cluster (each links to
  // its 18 neighbours within 1.5 d), so one branch. A pairwise search would take minutes.
  std::vector<RemovedParticle> removed;
  const int n = 46;  // 46^3 = 97336
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) removed.push_back(removal(kCentre + Vec3(i, kR / kD + 3 + j, k) * kD));
  const CrackAnalysis a = analyse_cracks(removed, x_axis(), options());
  ASSERT_EQ(a.branches.size(), 1u);
  EXPECT_EQ(a.branches[0].particles, removed.size());
}

TEST(CrackAnalysis, InvalidOptionsAreUserErrors) {
  const std::vector<RemovedParticle> none;
  auto message = [&](const CylinderAxis& axis, const CrackAnalysisOptions& o, int samples = 20) -> std::string {
    try {
      analyse_cracks(none, axis, o, samples);
    } catch (const cobeam::UserError& e) {
      return e.what();
    }
    return "no error";
  };
  CrackAnalysisOptions o = options();
  o.mean_diameter = 0;
  EXPECT_NE(message(x_axis(), o).find("mean_diameter"), std::string::npos);
  o.mean_diameter = -1e-3;
  EXPECT_NE(message(x_axis(), o).find("mean_diameter"), std::string::npos);
  EXPECT_NE(message({kCentre, Vec3::Zero(), kR}, options()).find("direction"), std::string::npos);
  EXPECT_NE(message({kCentre, Vec3::UnitX(), -1}, options()).find("radius"), std::string::npos);
  o = options();
  o.link_diameters = 0;
  EXPECT_NE(message(x_axis(), o).find("link_diameters"), std::string::npos);
  EXPECT_NE(message(x_axis(), options(), -1).find("samples"), std::string::npos);
}

}  // namespace
