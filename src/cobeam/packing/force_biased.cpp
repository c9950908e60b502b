// Force-biased generator: see the header for the method and its stop criteria.
//
// Schedule (after Jodrey & Tory 1985, as used by Bezrukov, Bargieł & Stoyan 2002): with
// dphi = phi_out - phi_in, the outer packing fraction shrinks each iteration by 0.5^j / tau with
// j = max(0, floor(-log10 dphi)): fast while the scales are far apart, halving the step for every
// decade they close in, so the pushes can keep up near the end. Two changes of this project's for a
// target below jamming: the outer fraction first rests on a floor 0.5 % above the target (pushes
// at fixed outer radii, until the inner fraction reaches the target or stops rising for 500
// iterations; then the floor is dropped and the scales are let meet), and each move adds 0.8 times
// the previous one (heavy-ball momentum), which removes the last overlaps 2-4 times faster than the
// plain pushes in a walled box of 2000 spheres at 0.60.
//
// Neighbour search: a cell grid (cells at least one outer maximum diameter wide) rebuilt every
// iteration, visited over half of the 27-cell shell so that each pair is seen once. The pushes of one
// iteration are all computed from the positions at its start (Jacobi), so that s_in is exact for
// those positions and the result does not depend on a visiting order within the iteration.
#include "cobeam/packing/force_biased.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/packing/cell_list.hpp"

namespace cobeam {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kProgressInterval = 100;  // iterations between progress reports
constexpr double kRelaxation = 0.5;              // a sphere takes the sum of its pairs' pushes: damp overshoot
constexpr double kMomentum = 0.8;                // heavy-ball: each move adds this times the previous one (tuned)
constexpr double kOuterFloor = 1.005;            // the outer fraction rests at this times the target (tuned)
constexpr double kStallProgress = 1e-6;          // relative rise of the inner fraction that counts
constexpr std::int64_t kStallIterations = 500;   // on the floor without such a rise: jammed above it  // a sphere takes
                                                 // the sum of its pairs' pushes: damp overshoot
constexpr double kOverlapBug = 1e-9;             // a final relative overlap above this is a bug
constexpr int kMaxCellsPerAxis = 1024;

struct alignas(32) Record {
  double v[4];
};

// Uniform grid over the box, rebuilt from the positions by a counting sort.
class Grid {
 public:
  void build(const std::vector<Vec3>& x, const Box& box, double reach) {
    lo_ = box.lo;
    const Vec3 size = box.size();
    // No more than about 8 cells a point (a flat or tiny-particle box): widen the cells instead.
    const double max_cells = 8.0 * static_cast<double>(x.size()) + 64.0;
    while ((size / reach).array().floor().max(1.0).prod() > max_cells) reach *= 1.25;
    std::size_t cells = 1;
    for (int k = 0; k < 3; ++k) {
      dims_[k] = std::clamp(static_cast<int>(std::floor(size[k] / reach)), 1, kMaxCellsPerAxis);
      inv_width_[k] = dims_[k] / size[k];  // width size / dims >= reach
      cells *= static_cast<std::size_t>(dims_[k]);
    }
    start_.assign(cells + 1, 0);
    cell_.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      cell_[i] = cell_of(x[i]);
      ++start_[cell_[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    index_.resize(x.size());
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) index_[cursor_[cell_[i]]++] = static_cast<std::uint32_t>(i);
  }

  std::uint32_t cell_of(const Vec3& x) const {
    std::size_t c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<std::size_t>(
          std::clamp(static_cast<int>(std::floor((x[k] - lo_[k]) * inv_width_[k])), 0, dims_[k] - 1));
    return static_cast<std::uint32_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
  }

  /// The points in cell order: slot k holds point order()[k].
  const std::vector<std::uint32_t>& order() const { return index_; }

  /// f(k, l) once for every pair of slots (see order()) in the same or adjacent cells (a superset of
  /// the pairs within reach), in a fixed order.
  template <typename F>
  void for_each_pair(F&& f) const {
    for (int cz = 0; cz < dims_[2]; ++cz)
      for (int cy = 0; cy < dims_[1]; ++cy)
        for (int cx = 0; cx < dims_[0]; ++cx) {
          const std::size_t c = linear(cx, cy, cz);
          for (std::uint32_t p = start_[c]; p < start_[c + 1]; ++p)
            for (std::uint32_t q = p + 1; q < start_[c + 1]; ++q) f(p, q);
          // The 13 neighbours after this cell in (z, y, x) order.
          for (int dz = 0; dz <= 1; ++dz)
            for (int dy = (dz == 0 ? 0 : -1); dy <= 1; ++dy)
              for (int dx = (dz == 0 && dy == 0 ? 1 : -1); dx <= 1; ++dx) {
                const int nx = cx + dx, ny = cy + dy, nz = cz + dz;
                if (nx < 0 || ny < 0 || nx >= dims_[0] || ny >= dims_[1] || nz >= dims_[2]) continue;
                const std::size_t d = linear(nx, ny, nz);
                for (std::uint32_t p = start_[c]; p < start_[c + 1]; ++p)
                  for (std::uint32_t q = start_[d]; q < start_[d + 1]; ++q) f(p, q);
              }
        }
  }

 private:
  std::size_t linear(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_[1]) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(dims_[0]) +
           static_cast<std::size_t>(x);
  }
  Vec3 lo_;
  double inv_width_[3] = {1, 1, 1};
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_, index_, cell_, cursor_;
};

void validate(const FbSettings& s) {
  if (s.particles == 0) throw UserError("force-biased packing: the particle count must be positive");
  if (s.particles > std::numeric_limits<std::uint32_t>::max() / 2)
    throw UserError(fmt::format("force-biased packing: {} particles is too many", s.particles));
  const Vec3 size = s.box.size();
  if (!(size.minCoeff() > 0) || !std::isfinite(size.maxCoeff()))
    throw UserError("force-biased packing: the box must have a positive, finite size on every axis");
  if (!(s.target_fraction > 0 && s.target_fraction < 1))
    throw UserError(fmt::format("force-biased packing: the target fraction {} must lie in (0, 1)", s.target_fraction));
  if (!(s.initial_outer_fraction > s.target_fraction && s.initial_outer_fraction <= 2))
    throw UserError(fmt::format("force-biased packing: the initial outer fraction {} must lie in (target {}, 2]",
                                s.initial_outer_fraction, s.target_fraction));
  if (!(s.contraction >= 1 && std::isfinite(s.contraction)))
    throw UserError(fmt::format("force-biased packing: the contraction {} must be >= 1", s.contraction));
  if (s.max_iterations < 0) throw UserError("force-biased packing: max_iterations must be >= 0 (0 = no limit)");
  check_spread("force-biased packing", s.distribution, s.spread);
}

// Keeps the sphere of radius r inside the box (at the centre of an axis narrower than 2 r).
void clamp_to_walls(Vec3& x, double r, const Box& box) {
  for (int k = 0; k < 3; ++k) {
    const double lo = box.lo[k] + r, hi = box.hi[k] - r;
    x[k] = lo <= hi ? std::clamp(x[k], lo, hi) : 0.5 * (box.lo[k] + box.hi[k]);
  }
}

// Orders the particles by cell of a grid of `cell_size`, so that neighbours are close in memory.
void order_by_cell(Grid& grid, const Box& box, double cell_size, std::vector<Vec3>& x, std::vector<double>& a) {
  const std::size_t n = x.size();
  grid.build(x, box, cell_size);
  std::vector<std::uint32_t> cell(n), order(n);
  for (std::size_t i = 0; i < n; ++i) cell[i] = grid.cell_of(x[i]);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t p, std::uint32_t q) { return cell[p] < cell[q] || (cell[p] == cell[q] && p < q); });
  std::vector<Vec3> x_sorted(n);
  std::vector<double> a_sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_sorted[i] = x[order[i]];
    a_sorted[i] = a[order[i]];
  }
  x.swap(x_sorted);
  a.swap(a_sorted);
}

// One iteration's pushes of the overlapping pairs at the outer scale s_out (grid built at it),
// into `push`; returns the inner scale: the smallest d / (a_i + a_j) of those pairs, or s_out.
double push_apart(const Grid& grid, const std::vector<Vec3>& x, const std::vector<double>& a,
                  const std::vector<double>& weight, double s_out, std::vector<Record>& slot,
                  std::vector<Record>& slot_push, std::vector<Vec3>& push) {
  const std::size_t n = x.size();
  // The pair loop runs on a copy in cell order (x, y, z, a in one 32-byte record): neighbours are
  // then close in memory.
  const std::vector<std::uint32_t>& order = grid.order();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    slot[k] = {x[i][0], x[i][1], x[i][2], a[i]};
    slot_push[k] = {0, 0, 0, weight[i]};
  }
  double s_in = s_out;  // pairs not overlapping at s_out have d / (a_i + a_j) >= s_out
  grid.for_each_pair([&](std::uint32_t k, std::uint32_t l) {
    const Record& p = slot[k];
    const Record& q = slot[l];
    const double dx = q.v[0] - p.v[0], dy = q.v[1] - p.v[1], dz = q.v[2] - p.v[2];
    const double a_sum = p.v[3] + q.v[3];
    const double sigma = a_sum * s_out;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= sigma * sigma) return;
    const double dist = std::sqrt(d2);
    s_in = std::min(s_in, dist / a_sum);
    // Coincident centres (measure zero, but possible): push along x, deterministically.
    const double nx = dist > 0 ? dx / dist : 1.0, ny = dist > 0 ? dy / dist : 0.0, nz = dist > 0 ? dz / dist : 0.0;
    Record& pp = slot_push[k];
    Record& qp = slot_push[l];
    const double step = kRelaxation * (sigma - dist) / (pp.v[3] + qp.v[3]);
    const double sp = step * qp.v[3], sq = step * pp.v[3];
    pp.v[0] -= sp * nx;
    pp.v[1] -= sp * ny;
    pp.v[2] -= sp * nz;
    qp.v[0] += sq * nx;
    qp.v[1] += sq * ny;
    qp.v[2] += sq * nz;
  });
  for (std::size_t k = 0; k < n; ++k) push[order[k]] = Vec3(slot_push[k].v[0], slot_push[k].v[1], slot_push[k].v[2]);
  return s_in;
}

// The packing at the final scale, and a final cell check of its overlaps (as LS reports them).
void finish_packing(FbResult& r, const Box& box, const std::vector<Vec3>& x, const std::vector<double>& a,
                    double s_final, double max_a) {
  const std::size_t n = x.size();
  r.radius_scale = s_final;
  r.packing.box = box;
  r.packing.centre = x;
  r.packing.radius.resize(n);
  double solid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r.packing.radius[i] = a[i] * s_final;
    solid += 4.0 / 3.0 * kPi * r.packing.radius[i] * r.packing.radius[i] * r.packing.radius[i];
  }
  r.fraction = solid / box.volume();
  r.max_overlap = -1;
  r.max_wall_overlap = -1;
  const CellList cells(r.packing.centre, box, 2.0 * max_a * s_final);
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = r.packing.radius[i];
    cells.for_each_near(x[i], [&](std::size_t k) {
      if (k <= i) return;
      const double sigma = ri + r.packing.radius[k];
      r.max_overlap = std::max(r.max_overlap, (sigma - (x[k] - x[i]).norm()) / sigma);
    });
    for (int k = 0; k < 3; ++k)
      r.max_wall_overlap = std::max(r.max_wall_overlap, (ri - std::min(x[i][k] - box.lo[k], box.hi[k] - x[i][k])) / ri);
  }
}

}  // namespace

FbResult generate_force_biased_packing(const FbSettings& set) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  validate(set);
  const std::size_t n = set.particles;
  const Box& box = set.box;
  const Vec3 size = box.size();

  // The same size factors as LS for the same seed; then uniform random centres.
  PackingRng rng(set.seed);
  std::vector<double> a = draw_size_factors(set.distribution, set.spread, n, rng);
  std::vector<Vec3> x(n);
  for (Vec3& p : x)
    for (int k = 0; k < 3; ++k) p[k] = box.lo[k] + size[k] * rng.uniform();

  double sum_a3 = 0;
  for (const double v : a) sum_a3 += v * v * v;
  const double max_a = *std::max_element(a.begin(), a.end());
  const double volume = box.volume();
  auto scale_of = [&](double phi) { return std::cbrt(phi * volume / (4.0 / 3.0 * kPi * sum_a3)); };
  auto fraction_of = [&](double s) { return 4.0 / 3.0 * kPi * s * s * s * sum_a3 / volume; };
  const double s_target = scale_of(set.target_fraction);
  for (int k = 0; k < 3; ++k)
    if (size[k] <= 2.0 * max_a * s_target)
      throw UserError(
          fmt::format("force-biased packing: the box is only {:.3g} largest final diameters wide on "
                      "axis {}; lower the target fraction or use more, smaller particles",
                      size[k] / (2.0 * max_a * s_target), "xyz"[k]));

  Grid grid;
  order_by_cell(grid, box, 2.0 * max_a * s_target, x, a);

  double phi_out = set.initial_outer_fraction;
  double s_out = scale_of(phi_out);
  for (std::size_t i = 0; i < n; ++i) clamp_to_walls(x[i], a[i] * s_out, box);
  std::vector<Vec3> push(n), last(n, Vec3::Zero());
  std::vector<Record> slot(n), slot_push(n);  // cell-ordered copies: x, y, z, a and push, a^3
  std::vector<double> weight(n);              // a^3: the share of a push is the partner's a^3 over the pair's
  for (std::size_t i = 0; i < n; ++i) weight[i] = a[i] * a[i] * a[i];

  FbResult r;
  double s_final = 0;
  const double phi_floor = std::min(set.target_fraction * kOuterFloor, 0.5 * (set.target_fraction + phi_out));
  bool floored = true;
  double best_phi_in = 0;
  std::int64_t best_at = 0;
  for (std::int64_t it = 0;; ++it) {
    grid.build(x, box, 2.0 * max_a * s_out);
    double s_in = push_apart(grid, x, a, weight, s_out, slot, slot_push, push);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) s_in = std::min(s_in, std::min(x[i][k] - box.lo[k], box.hi[k] - x[i][k]) / a[i]);
    const double phi_in = fraction_of(s_in);
    r.iterations = it;
    if (phi_in >= set.target_fraction) {
      s_final = s_target;
      r.stop = FbResult::Stop::target_fraction;
      r.stop_reason = fmt::format("target packing fraction {} reached after {} iterations (outer fraction {:.6f})",
                                  set.target_fraction, it, phi_out);
      break;
    }
    if (phi_out - phi_in <= 1e-12 * phi_out) {
      s_final = s_in * (1.0 - 4.0 * std::numeric_limits<double>::epsilon());  // strictly no overlap
      r.stop = FbResult::Stop::stalled;
      r.stop_reason = fmt::format(
          "stalled: the outer and inner fractions met at {:.6f}, below the target {}, "
          "after {} iterations",
          phi_in, set.target_fraction, it);
      break;
    }
    if (set.max_iterations > 0 && it >= set.max_iterations) {
      s_final = s_in * (1.0 - 4.0 * std::numeric_limits<double>::epsilon());
      r.stop = FbResult::Stop::iteration_limit;
      r.stop_reason = fmt::format("iteration limit {} reached at packing fraction {:.6f} (outer {:.6f})",
                                  set.max_iterations, phi_in, phi_out);
      break;
    }
    // Progress of the inner fraction while the outer one rests on its floor.
    if (phi_out > phi_floor || phi_in > best_phi_in * (1.0 + kStallProgress)) {
      best_phi_in = phi_in;
      best_at = it;
    }
    if (floored && it - best_at >= kStallIterations) floored = false;  // jammed above the target
    const int j = std::max(0, static_cast<int>(std::floor(-std::log10(phi_out - phi_in))));
    phi_out -= std::ldexp(1.0, -j) / set.contraction;
    if (floored) phi_out = std::max(phi_out, phi_floor);
    phi_out = std::max(phi_out, phi_in);  // a step past the inner fraction: the scales meet next
    s_out = scale_of(phi_out);
    for (std::size_t i = 0; i < n; ++i) {
      push[i] += kMomentum * last[i];
      last[i] = push[i];
      x[i] += push[i];
      clamp_to_walls(x[i], a[i] * s_out, box);
    }
    if (set.progress && (it + 1) % kProgressInterval == 0) {
      FbProgress pr;
      pr.fraction = phi_in;
      pr.outer_fraction = phi_out;
      pr.iterations = it + 1;
      pr.seconds = elapsed();
      pr.iterations_per_second = pr.seconds > 0 ? static_cast<double>(it + 1) / pr.seconds : 0.0;
      set.progress(pr);
    }
  }

  finish_packing(r, box, x, a, s_final, max_a);
  r.seconds = elapsed();
  COBEAM_VERIFY(
      r.max_overlap <= kOverlapBug && r.max_wall_overlap <= kOverlapBug,
      "force-biased packing ends with an overlap: pairs " << r.max_overlap << ", walls " << r.max_wall_overlap);
  return r;
}

}  // namespace cobeam
