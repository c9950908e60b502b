#include "cobeam/packing/packing_stats.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/pair_search.hpp"

#include <limits>

namespace cobeam {
namespace {

// Calls f(i, j, gap, chord) for every pair i < j with gap <= max_gap (across a periodic cell's
// faces too).
template <typename F>
void for_each_pair(const Packing& p, double max_gap, F&& f) {
  for_each_close_pair(p, max_gap, [&](std::size_t i, std::size_t j, double gap, const Vec3& chord, ImageOffset) {
    f(i, j, gap, chord);
  });
}

}  // namespace

double gap_tolerance_for_coordination(const Packing& p, double coordination, double max_gap) {
  std::vector<double> gaps;
  for_each_pair(p, max_gap, [&](std::size_t, std::size_t, double gap, const Vec3&) { gaps.push_back(gap); });
  const auto needed = static_cast<std::size_t>(std::ceil(coordination * static_cast<double>(p.size()) / 2.0));
  if (needed == 0) return 0;
  if (gaps.size() < needed)
    throw UserError(
        fmt::format("bonding.coordination = {}: even a gap tolerance of {:g} m gives only {:.3f}; "
                    "lower the target or use a denser packing",
                    coordination, max_gap, 2.0 * static_cast<double>(gaps.size()) / static_cast<double>(p.size())));
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(needed - 1), gaps.end());
  return std::max(0.0, gaps[needed - 1]);
}

PackingStats packing_stats(const Packing& p, double gap_tolerance) {
  PackingStats s;
  const std::size_t n = p.size();
  s.particles = n;
  s.packing_fraction = p.packing_fraction();
  s.radius_mean = p.mean_radius();
  s.radius_min = *std::min_element(p.radius.begin(), p.radius.end());
  s.radius_max = p.max_radius();
  double var = 0;
  for (double r : p.radius) var += (r - s.radius_mean) * (r - s.radius_mean);
  s.radius_std = std::sqrt(var / static_cast<double>(n));
  s.surface_depth = 4.0 * s.radius_mean;

  std::vector<std::size_t> degree(n, 0);
  Mat3 fabric = Mat3::Zero();
  std::size_t bonds = 0;
  for_each_pair(p, gap_tolerance, [&](std::size_t i, std::size_t j, double gap, const Vec3& chord) {
    s.largest_overlap = std::max(s.largest_overlap, -gap / (p.radius[i] + p.radius[j]));
    if (gap > gap_tolerance) return;
    ++degree[i], ++degree[j], ++bonds;
    const Vec3 nrm = chord.normalized();
    fabric += nrm * nrm.transpose();
  });
  if (bonds > 0) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(fabric / static_cast<double>(bonds));
    for (int a = 0; a < 3; ++a) s.fabric_eigenvalues[static_cast<std::size_t>(a)] = eig.eigenvalues()[a];
  }
  s.coordination = 2.0 * static_cast<double>(bonds) / static_cast<double>(n);
  // Bulk: centres farther than surface_depth from every wall.
  const Vec3 lo = p.box.lo + Vec3::Constant(s.surface_depth), hi = p.box.hi - Vec3::Constant(s.surface_depth);
  double bulk_volume = 0, bulk_degree = 0, surface_degree = 0;
  std::size_t bulk = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (degree[k] >= s.coordination_histogram.size()) s.coordination_histogram.resize(degree[k] + 1, 0);
    ++s.coordination_histogram[degree[k]];
    const bool inside = (p.centre[k].array() > lo.array()).all() && (p.centre[k].array() < hi.array()).all();
    if (inside) {
      ++bulk;
      bulk_degree += static_cast<double>(degree[k]);
      bulk_volume += 4.0 / 3.0 * 3.14159265358979323846 * std::pow(p.radius[k], 3);
    } else {
      surface_degree += static_cast<double>(degree[k]);
    }
  }
  const Vec3 inner = (hi - lo).cwiseMax(0.0);
  s.bulk_particles = bulk;
  s.bulk_packing_fraction = bulk >= PackingStats::min_bulk_particles && inner.prod() > 0
                                ? bulk_volume / inner.prod()
                                : std::numeric_limits<double>::quiet_NaN();
  if (bulk > 0) s.bulk_coordination = bulk_degree / static_cast<double>(bulk);
  if (n > bulk) s.surface_coordination = surface_degree / static_cast<double>(n - bulk);
  return s;
}

}  // namespace cobeam
