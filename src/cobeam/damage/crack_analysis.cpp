#include "cobeam/damage/crack_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>
#include <tuple>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"

namespace cobeam {
namespace {

void validate(const CylinderAxis& axis, const CrackAnalysisOptions& o, int samples) {
  auto fail = [](const std::string& what) { throw UserError("crack analysis: " + what); };
  if (!(o.mean_diameter > 0) || !std::isfinite(o.mean_diameter))
    fail(fmt::format("mean_diameter must be > 0 m, got {}", o.mean_diameter));
  if (!(o.link_diameters > 0) || !std::isfinite(o.link_diameters))
    fail(fmt::format("link_diameters must be > 0, got {}", o.link_diameters));
  if (!(o.interface_zone_diameters >= 0) || !std::isfinite(o.interface_zone_diameters))
    fail(fmt::format("interface_zone_diameters must be >= 0, got {}", o.interface_zone_diameters));
  if (!(o.min_branch_extent_diameters >= 0) || !std::isfinite(o.min_branch_extent_diameters))
    fail(fmt::format("min_branch_extent_diameters must be >= 0, got {}", o.min_branch_extent_diameters));
  if (!axis.point.allFinite()) fail("the cylinder axis point must be finite");
  const double n = axis.direction.norm();
  if (!(n > 0) || !std::isfinite(n))
    fail(fmt::format("the cylinder direction must be a non-zero finite vector, got ({}, {}, {})", axis.direction.x(),
                     axis.direction.y(), axis.direction.z()));
  if (!(axis.radius >= 0) || !std::isfinite(axis.radius))
    fail(fmt::format("the cylinder radius must be >= 0 m, got {}", axis.radius));
  if (samples < 0) fail(fmt::format("samples must be >= 0, got {}", samples));
}

// e1: the box axis least aligned with d, perpendicular to d; e2 = d x e1. The candidates are taken
// in cyclic order after d's dominant axis, the first winning a (near) tie, so x gives (y, z).
std::pair<Vec3, Vec3> polar_basis(const Vec3& d) {
  int dominant = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(d[i]) > std::abs(d[dominant])) dominant = i;
  int best = (dominant + 1) % 3;
  const int other = (dominant + 2) % 3;
  if (std::abs(d[other]) < std::abs(d[best]) - 1e-12) best = other;
  Vec3 e1 = Vec3::Unit(best);
  e1 -= e1.dot(d) * d;
  e1.normalize();
  return {e1, d.cross(e1)};
}

// Union-find; the smaller index becomes the root, so the partition's labels do not depend on the
// order of the unions.
struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

using CellKey = std::array<std::int64_t, 3>;

// Clusters of the eligible records (indices into the record list) by centre distance < link, with a
// sorted cell list of cell size `link`: every pair closer than link lies in neighbouring cells.
// Returns, per eligible record (same order), its cluster's root record index.
std::vector<std::size_t> cluster(const std::vector<RemovedParticle>& removed, const std::vector<std::size_t>& eligible,
                                 const Vec3& origin, double link) {
  std::vector<std::pair<CellKey, std::size_t>> cells;  // (cell, position in `eligible`)
  cells.reserve(eligible.size());
  for (std::size_t k = 0; k < eligible.size(); ++k) {
    const Vec3 c = ((removed[eligible[k]].position - origin) / link).array().floor().matrix();
    cells.push_back(
        {{static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()), static_cast<std::int64_t>(c.z())}, k});
  }
  std::sort(cells.begin(), cells.end());
  DisjointSets sets(eligible.size());
  const double link2 = link * link;
  for (const auto& [key, k] : cells) {
    const Vec3& x = removed[eligible[k]].position;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const CellKey n{key[0] + dx, key[1] + dy, key[2] + dz};
          auto it = std::lower_bound(cells.begin(), cells.end(), std::pair<CellKey, std::size_t>{n, 0});
          for (; it != cells.end() && it->first == n; ++it)
            if (it->second > k && (removed[eligible[it->second]].position - x).squaredNorm() < link2)
              sets.join(k, it->second);
        }
  }
  std::vector<std::size_t> root(eligible.size());
  for (std::size_t k = 0; k < eligible.size(); ++k) root[k] = sets.find(k);
  return root;
}

double median_of(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

std::vector<std::pair<double, double>> median_curve(const std::vector<RemovedParticle>& removed,
                                                    const std::vector<double>& radius, std::uint8_t matrix_phase,
                                                    int samples) {
  std::vector<std::size_t> matrix;
  for (std::size_t i = 0; i < removed.size(); ++i)
    if (removed[i].phase == matrix_phase && std::isfinite(radius[i]) && std::isfinite(removed[i].temperature_change))
      matrix.push_back(i);
  if (matrix.empty() || samples == 0) return {};
  // First and last by step (the input order breaks ties).
  auto by_step = [&](std::size_t a, std::size_t b) {
    return std::pair(removed[a].step, a) < std::pair(removed[b].step, b);
  };
  const std::size_t first = *std::min_element(matrix.begin(), matrix.end(), by_step);
  const std::size_t last = *std::max_element(matrix.begin(), matrix.end(), by_step);
  const double t0 = removed[first].temperature_change, t1 = removed[last].temperature_change;
  // Heating or cooling: "up to T" means sign * dT <= sign * T.
  const double sign = t1 >= t0 ? 1.0 : -1.0;
  std::vector<std::pair<double, double>> keyed;  // (sign * dT, radius), ascending
  keyed.reserve(matrix.size());
  for (std::size_t i : matrix) keyed.push_back({sign * removed[i].temperature_change, radius[i]});
  std::sort(keyed.begin(), keyed.end());

  const int n = t0 == t1 ? 1 : samples;
  std::vector<std::pair<double, double>> curve;
  std::vector<double> prefix;
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 || k == n - 1 ? t1 : t0 + (t1 - t0) * k / (n - 1);
    const auto end =
        std::upper_bound(keyed.begin(), keyed.end(), std::pair(sign * t, std::numeric_limits<double>::infinity()));
    if (end == keyed.begin()) continue;
    prefix.clear();
    for (auto it = keyed.begin(); it != end; ++it) prefix.push_back(it->second);
    curve.push_back({t, median_of(prefix)});
  }
  return curve;
}

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

CrackAnalysis analyse_cracks(const std::vector<RemovedParticle>& removed, const CylinderAxis& axis,
                             const CrackAnalysisOptions& options, int samples) {
  validate(axis, options, samples);
  CrackAnalysis a;
  a.axis = axis;
  a.axis.direction = axis.direction.normalized();
  std::tie(a.e1, a.e2) = polar_basis(a.axis.direction);
  const Vec3& d = a.axis.direction;
  const double diameter = options.mean_diameter;
  const std::size_t n = removed.size();

  a.radial_distance.resize(n);
  a.interface_distance.resize(n);
  a.polar_angle.resize(n);
  a.branch.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 rel = removed[i].position - a.axis.point;
    const Vec3 perp = rel - rel.dot(d) * d;
    a.radial_distance[i] = perp.norm();
    a.interface_distance[i] = (a.radial_distance[i] - axis.radius) / diameter;
    double angle = std::atan2(perp.dot(a.e2), perp.dot(a.e1));
    if (angle <= -std::numbers::pi) angle = std::numbers::pi;  // atan2 gives -pi for a -0 sine
    a.polar_angle[i] = angle;
    (removed[i].orphan ? a.orphan_removals : a.criterion_removals) += 1;
  }

  // The earliest criterion step, then its record nearest the interface.
  std::int64_t first_step = std::numeric_limits<std::int64_t>::max();
  for (const RemovedParticle& p : removed)
    if (!p.orphan) first_step = std::min(first_step, p.step);
  for (std::size_t i = 0; i < n; ++i) {
    if (removed[i].orphan || removed[i].step != first_step) continue;
    const double dist = std::abs(a.interface_distance[i]);
    double& best = a.first_removal_interface_distance;
    if (std::isfinite(dist) && (std::isnan(best) || dist < best)) best = dist;
  }

  // Branches: criterion removals in the matrix beyond the interface zone, which would otherwise join
  // every radial crack through the ring of debonding around the inclusion.
  const double link = options.link_diameters * diameter;
  std::vector<std::size_t> eligible;
  for (std::size_t i = 0; i < n; ++i) {
    const RemovedParticle& p = removed[i];
    // A position absurdly far away (in cells) would overflow the cell index; such a record is no crack.
    const bool in_range = ((p.position - a.axis.point) / link).cwiseAbs().maxCoeff() < 1e15;
    if (p.phase == options.matrix_phase && !p.orphan && in_range &&
        a.interface_distance[i] > options.interface_zone_diameters)
      eligible.push_back(i);
  }
  const std::vector<std::size_t> root = cluster(removed, eligible, a.axis.point, link);

  struct Cluster {
    double sum_sin = 0, sum_cos = 0;
    double inner = std::numeric_limits<double>::infinity(), outer = -std::numeric_limits<double>::infinity();
    std::size_t count = 0;
    std::size_t first = 0;  // its smallest record index
  };
  std::vector<Cluster> clusters;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> cluster_of_root(eligible.size(), kNone), cluster_of(eligible.size());
  for (std::size_t k = 0; k < eligible.size(); ++k) {  // eligible is in record order: sums are deterministic
    std::size_t& c = cluster_of_root[root[k]];
    if (c == kNone) {
      c = clusters.size();
      clusters.push_back({});
      clusters.back().first = eligible[k];
    }
    cluster_of[k] = c;
    Cluster& cl = clusters[c];
    const std::size_t i = eligible[k];
    cl.sum_sin += std::sin(a.polar_angle[i]);
    cl.sum_cos += std::cos(a.polar_angle[i]);
    cl.inner = std::min(cl.inner, a.radial_distance[i]);
    cl.outer = std::max(cl.outer, a.radial_distance[i]);
    ++cl.count;
  }

  struct Candidate {
    CrackBranch branch;
    std::size_t first, cluster;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const Cluster& cl = clusters[c];
    if (cl.outer - cl.inner < options.min_branch_extent_diameters * diameter) continue;
    double angle = std::atan2(cl.sum_sin, cl.sum_cos);
    if (angle <= -std::numbers::pi) angle = std::numbers::pi;
    candidates.push_back({{angle, cl.inner, cl.outer, cl.count}, cl.first, c});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tuple(x.branch.polar_angle, x.branch.inner_radius, x.first) <
           std::tuple(y.branch.polar_angle, y.branch.inner_radius, y.first);
  });
  std::vector<int> branch_of_cluster(clusters.size(), -1);
  for (std::size_t b = 0; b < candidates.size(); ++b) {
    branch_of_cluster[candidates[b].cluster] = static_cast<int>(b);
    a.branches.push_back(candidates[b].branch);
  }
  for (std::size_t k = 0; k < eligible.size(); ++k) a.branch[eligible[k]] = branch_of_cluster[cluster_of[k]];

  a.median_radius_vs_temperature = median_curve(removed, a.radial_distance, options.matrix_phase, samples);
  return a;
}

nlohmann::json crack_analysis_json(const CrackAnalysis& a, const CrackAnalysisOptions& options) {
  nlohmann::json branches = nlohmann::json::array();
  for (const CrackBranch& b : a.branches)
    branches.push_back({{"polar_angle", b.polar_angle},
                        {"polar_angle_deg", b.polar_angle * 180 / std::numbers::pi},
                        {"inner_radius", b.inner_radius},
                        {"outer_radius", b.outer_radius},
                        {"radial_extent_diameters", (b.outer_radius - b.inner_radius) / options.mean_diameter},
                        {"particles", b.particles}});
  nlohmann::json temperature = nlohmann::json::array(), median = nlohmann::json::array();
  for (const auto& [t, r] : a.median_radius_vs_temperature) {
    temperature.push_back(t);
    median.push_back(r);
  }
  nlohmann::json j;
  j["records"] = a.radial_distance.size();
  j["criterion_removals"] = a.criterion_removals;
  j["orphan_removals"] = a.orphan_removals;
  j["branch_count"] = a.branches.size();
  j["branches"] = branches;
  j["first_removal_interface_distance"] = std::isnan(a.first_removal_interface_distance)
                                              ? nlohmann::json(nullptr)
                                              : nlohmann::json(a.first_removal_interface_distance);
  j["median_radius_vs_temperature"] = {{"temperature_change", temperature}, {"median_radius", median}};
  j["interface_radius"] = a.axis.radius;
  j["axis"] = {{"point", vec_json(a.axis.point)},
               {"direction", vec_json(a.axis.direction)},
               {"e1", vec_json(a.e1)},
               {"e2", vec_json(a.e2)}};
  j["options"] = {{"mean_diameter", options.mean_diameter},
                  {"link_diameters", options.link_diameters},
                  {"interface_zone_diameters", options.interface_zone_diameters},
                  {"min_branch_extent_diameters", options.min_branch_extent_diameters},
                  {"matrix_phase", static_cast<int>(options.matrix_phase)}};
  return j;
}

void write_removals_csv(const std::filesystem::path& path, const std::vector<RemovedParticle>& removed,
                        const CrackAnalysis& a) {
  const std::size_t n = removed.size();
  COBEAM_VERIFY(a.radial_distance.size() == n && a.interface_distance.size() == n && a.polar_angle.size() == n &&
                    a.branch.size() == n,
                "the crack analysis has " << a.radial_distance.size() << " records for " << n << " removals");
  std::string text =
      "step,time_s,temperature_change_K,particle,phase,orphan,x_m,y_m,z_m,stress_Pa,radial_distance_m,"
      "interface_distance_diameters,polar_angle_rad,branch\n";
  for (std::size_t i = 0; i < n; ++i) {
    const RemovedParticle& p = removed[i];
    text += fmt::format("{},{:.10g},{:.10g},{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n",
                        p.step, p.time, p.temperature_change, p.id, static_cast<int>(p.phase), p.orphan ? 1 : 0,
                        p.position.x(), p.position.y(), p.position.z(), p.stress, a.radial_distance[i],
                        a.interface_distance[i], a.polar_angle[i], a.branch[i]);
  }
  // The run folder's damage/ subfolder may not exist yet.
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) throw UserError(fmt::format("cannot create '{}': {}", path.parent_path().string(), ec.message()));
  }
  write_file_atomically(path, text);
}

}  // namespace cobeam
