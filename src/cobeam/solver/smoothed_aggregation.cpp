#include "cobeam/solver/smoothed_aggregation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "cobeam/core/error.hpp"
#include "cobeam/solver/beam_tangent.hpp"

namespace cobeam {
namespace {

// A reproducible pseudo-random start vector for the power iteration (splitmix64 of the index).
double start_entry(std::uint64_t i) {
  std::uint64_t x = i + 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// Largest eigenvalue of D^-1 A (real and positive: it is similar to D^-1/2 A D^-1/2), by power
// iteration; 15 steps give it to a few per cent, and the callers add a 10 % margin.
double largest_eigenvalue(const BlockOperator& a, const std::vector<Mat6>& inverse_diagonal) {
  Vector v(static_cast<Eigen::Index>(6 * a.rows())), w;
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = start_entry(static_cast<std::uint64_t>(i));
  double lambda = 0;
  for (int it = 0; it < 15; ++it) {
    a.multiply(v, w);
    multiply_blocks(inverse_diagonal, w, w);
    const double norm_v = std::sqrt(dot(v, v)), norm_w = std::sqrt(dot(w, w));
    if (norm_w == 0) break;
    lambda = norm_w / norm_v;
    v = w / norm_w;
  }
  return 1.1 * lambda;
}

// Changes the centre of the rigid motions from c to c' (coefficients: translation, rotation):
// T(c') = T(c) W with W = [I, -[(c - c') x]; 0, I].
Mat6 centre_shift(const Vec3& c_minus_c_prime) {
  Mat6 w = Mat6::Identity();
  w.topRightCorner<3, 3>() = -cross_matrix(c_minus_c_prime);
  return w;
}

struct Aggregation {
  std::vector<std::int32_t> of_node;  // aggregate of each node, -1 if the node has no free unknown
  std::vector<std::size_t> start;     // CSR: aggregate -> nodes, in node order
  std::vector<std::uint32_t> node;
  std::size_t count() const { return start.empty() ? 0 : start.size() - 1; }
};

// Cubic cells of `edge` node spacings over the bounding box of the active nodes, numbered in the
// order their first node appears: deterministic and independent of the thread count.
Aggregation aggregate(const std::vector<Vec3>& x, const std::vector<Mat6>& near_null, double edge) {
  const std::size_t n = x.size();
  std::vector<std::uint8_t> active(n, 0);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::size_t n_active = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (near_null[k].isZero(0)) continue;
    active[k] = 1;
    ++n_active;
    lo = lo.cwiseMin(x[k]);
    hi = hi.cwiseMax(x[k]);
  }
  Aggregation agg;
  agg.of_node.assign(n, -1);
  if (n_active == 0) {
    agg.start.assign(1, 0);
    return agg;
  }
  const Vec3 extent = (hi - lo).cwiseMax(1e-3 * (hi - lo).maxCoeff()).cwiseMax(1e-300);
  const double spacing = std::cbrt(extent.prod() / static_cast<double>(n_active));
  const double h = edge * spacing;
  Eigen::Array<std::uint64_t, 3, 1> cells;
  for (int a = 0; a < 3; ++a) cells[a] = static_cast<std::uint64_t>(std::max(1.0, std::ceil(extent[a] / h)));
  std::unordered_map<std::uint64_t, std::int32_t> id;
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!active[k]) continue;
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::min(cells[a] - 1, static_cast<std::uint64_t>(std::max(0.0, (x[k][a] - lo[a]) / h)));
    const std::uint64_t key = c[0] + cells[0] * (c[1] + cells[1] * c[2]);
    const auto [it, inserted] = id.try_emplace(key, next);
    if (inserted) ++next;
    agg.of_node[k] = it->second;
  }
  agg.start.assign(static_cast<std::size_t>(next) + 1, 0);
  for (std::int32_t a : agg.of_node)
    if (a >= 0) ++agg.start[static_cast<std::size_t>(a) + 1];
  for (std::size_t a = 0; a < static_cast<std::size_t>(next); ++a) agg.start[a + 1] += agg.start[a];
  agg.node.resize(agg.start.back());
  std::vector<std::size_t> fill(agg.start.begin(), agg.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    if (agg.of_node[k] >= 0) agg.node[fill[static_cast<std::size_t>(agg.of_node[k])]++] = static_cast<std::uint32_t>(k);
  return agg;
}

struct Tentative {
  BlockSparseMatrix p;
  std::vector<Vec3> coordinates;  // aggregate centroids
  std::vector<Mat6> near_null;    // the rigid motions in the coarse unknowns
};

// Per aggregate: the stacked rigid motions B (recentred on the centroid, which only recombines
// columns and keeps the Gram matrix well conditioned) = Q R with Q orthonormal; Q is the block
// column of the tentative prolongator and R the coarse near-null block. Directions whose Gram
// eigenvalue is below 1e-10 of the largest (an aggregate of a few blocked nodes) are dropped; the
// coarse node keeps six unknowns, the unused ones being zero columns of P.
Tentative tentative_prolongator(const std::vector<Vec3>& x, const std::vector<Mat6>& near_null, const Vec3& centre,
                                const Aggregation& agg) {
  const std::size_t n = x.size(), m = agg.count();
  Tentative t;
  t.coordinates.assign(m, Vec3::Zero());
  t.near_null.assign(m, Mat6::Zero());
  t.p.rows = n;
  t.p.cols = m;
  t.p.row_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) t.p.row_start[k + 1] = t.p.row_start[k] + (agg.of_node[k] >= 0 ? 1 : 0);
  t.p.column.resize(t.p.row_start.back());
  t.p.block.resize(t.p.row_start.back());
  for (std::size_t k = 0; k < n; ++k)
    if (agg.of_node[k] >= 0) t.p.column[t.p.row_start[k]] = static_cast<std::uint32_t>(agg.of_node[k]);
  const auto n_agg = static_cast<std::ptrdiff_t>(m);
#pragma omp parallel for schedule(static) if (n_agg >= parallel_min_items())
  for (std::ptrdiff_t a = 0; a < n_agg; ++a) {
    const auto aa = static_cast<std::size_t>(a);
    Vec3 c = Vec3::Zero();
    for (std::size_t e = agg.start[aa]; e < agg.start[aa + 1]; ++e) c += x[agg.node[e]];
    c /= static_cast<double>(agg.start[aa + 1] - agg.start[aa]);
    const Mat6 w = centre_shift(centre - c);
    Mat6 gram = Mat6::Zero();
    for (std::size_t e = agg.start[aa]; e < agg.start[aa + 1]; ++e) {
      const Mat6 b = near_null[agg.node[e]] * w;
      gram.noalias() += b.transpose() * b;
    }
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(gram);
    // Columns in descending eigenvalue order; basis = V Lambda^-1/2 and coarse = Lambda^1/2 V^T
    // W^-1 over the kept directions, zero elsewhere (all fixed-size: no allocation per node).
    const double largest = eig.eigenvalues()[5];
    Mat6 basis = Mat6::Zero(), coarse = Mat6::Zero();
    for (int col = 0; col < 6; ++col) {
      const double lambda = eig.eigenvalues()[5 - col];
      if (!(lambda > 1e-10 * largest)) break;
      basis.col(col) = eig.eigenvectors().col(5 - col) / std::sqrt(lambda);
      coarse.row(col) = std::sqrt(lambda) * eig.eigenvectors().col(5 - col).transpose();
    }
    const Mat6 shifted_basis = w * basis;
    for (std::size_t e = agg.start[aa]; e < agg.start[aa + 1]; ++e)
      t.p.block[t.p.row_start[agg.node[e]]].noalias() = near_null[agg.node[e]] * shifted_basis;
    Mat6 w_inverse = Mat6::Identity();
    w_inverse.topRightCorner<3, 3>() = cross_matrix(centre - c);
    t.near_null[aa].noalias() = coarse * w_inverse;
    t.coordinates[aa] = c;
  }
  return t;
}

// P = P_t - omega D^-1 A P_t, omega = 4 / (3 lambda_max(D^-1 A)): damps the high-energy part of
// each coarse basis function, which is what makes the aggregation converge uniformly. Stored in
// single precision (the coarse matrix is formed from the same rounded entries, so it is exactly
// P^T A P of the P the cycle applies).
SinglePrecisionBlocks smooth_prolongator(const BlockOperator& a, const std::vector<Mat6>& inverse_diagonal,
                                         double lambda_max, const BlockSparseMatrix& tentative) {
  const double omega = 4.0 / (3.0 * lambda_max);
  return multiply_rounded(a, tentative,
                          [&](std::size_t r, const std::vector<std::uint32_t>& columns, std::vector<Mat6>& blocks) {
                            const bool has_tentative = tentative.row_start[r + 1] > tentative.row_start[r];
                            for (std::size_t e = 0; e < blocks.size(); ++e) {
                              Mat6 blk = -omega * inverse_diagonal[r] * blocks[e];
                              if (has_tentative && tentative.column[tentative.row_start[r]] == columns[e])
                                blk += tentative.block[tentative.row_start[r]];
                              blocks[e] = blk;
                            }
                          });
}

// Unknowns of a coarse node that no aggregate direction uses have zero rows and columns in P^T A P;
// an identity there keeps the diagonal blocks invertible and decouples them.
void fill_unused_diagonal(BlockSparseMatrix& a) {
  for (std::size_t r = 0; r < a.rows; ++r)
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      if (a.column[e] == r)
        for (int d = 0; d < 6; ++d)
          if (a.block[e](d, d) == 0) a.block[e](d, d) = 1;
}

}  // namespace

SmoothedAggregation::SmoothedAggregation(const BlockOperator& fine, const std::vector<Vec3>& coordinates,
                                         const Vec3& mode_centre, std::vector<Mat6> near_null,
                                         const Eigen::Matrix<double, 6, Eigen::Dynamic>& singular_modes,
                                         const MultigridOptions& options)
    : options_(options) {
  std::vector<Vec3> x = coordinates;
  levels_.emplace_back();
  levels_.back().a = &fine;
  for (;;) {
    Level& level = levels_.back();
    const BlockOperator& a = *level.a;
    level.inverse_diagonal = inverse_diagonal_blocks(a);
    level.lambda_max = largest_eigenvalue(a, level.inverse_diagonal);
    stats_.nodes.push_back(a.rows());
    stats_.blocks.push_back(a.blocks());
    if (level.owned) stats_.bytes += level.owned->bytes();
    stats_.bytes += level.inverse_diagonal.size() * sizeof(Mat6);
    if (a.rows() <= options_.coarsest_nodes || static_cast<int>(levels_.size()) >= options_.max_levels) break;
    const Aggregation agg = aggregate(x, near_null, options_.aggregate_edge);
    if (agg.count() == 0 || static_cast<double>(agg.count()) > 0.7 * static_cast<double>(a.rows())) break;
    Tentative t = tentative_prolongator(x, near_null, mode_centre, agg);
    x = std::move(t.coordinates);
    near_null = std::move(t.near_null);  // the finer level's are no longer needed
    level.prolongation = smooth_prolongator(a, level.inverse_diagonal, level.lambda_max, t.p);
    t.p = BlockSparseMatrix{};
    BlockSparseMatrix galerkin = galerkin_product(level.prolongation, transpose_pattern(level.prolongation), a);
    fill_unused_diagonal(galerkin);
    auto coarse = std::make_unique<StoredBlocks>(std::move(galerkin));
    stats_.bytes += level.prolongation.bytes();
    Level next;
    next.a = coarse.get();
    next.owned = std::move(coarse);
    levels_.push_back(std::move(next));
  }
  // The coarsest level: a dense Cholesky factor when small enough, else smoothing alone.
  const BlockOperator& a = *levels_.back().a;
  if (6 * a.rows() <= 3000) {
    const auto size = static_cast<Eigen::Index>(6 * a.rows());
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(size, size);
    RowBlocks row;
    for (std::size_t r = 0; r < a.rows(); ++r) {
      a.row_blocks(r, row);
      for (const auto& [c, blk] : row)
        dense.block<6, 6>(6 * static_cast<Eigen::Index>(r), 6 * static_cast<Eigen::Index>(c)) += blk;
    }
    dense = 0.5 * (dense + dense.transpose()).eval();
    if (singular_modes.cols() > 0) {
      // A free body: the coarse rigid motions span the null space. Adding sigma Q Q^T (Q an
      // orthonormal basis of them) makes the matrix definite without changing its action on
      // vectors orthogonal to them, which is all the outer iteration ever feeds it.
      Eigen::MatrixXd null(size, singular_modes.cols());
      for (std::size_t r = 0; r < a.rows(); ++r)
        null.middleRows(6 * static_cast<Eigen::Index>(r), 6) = near_null[r] * singular_modes;
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(null);
      const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(size, singular_modes.cols());
      const double sigma = dense.trace() / static_cast<double>(size);
      dense.noalias() += sigma * q * q.transpose();
    }
    coarsest_.compute(dense);
    if (coarsest_.info() != Eigen::Success) {
      // Still singular: a floating cluster (a body of its own) fills an aggregate, and its motions
      // are not those of the lattice as a whole. The pseudo-inverse leaves them alone.
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
      const double zero = 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff();
      Eigen::VectorXd inverse_values = Eigen::VectorXd::Zero(size);
      for (Eigen::Index k = 0; k < size; ++k)
        if (eig.eigenvalues()[k] > zero) inverse_values[k] = 1.0 / eig.eigenvalues()[k];
      pseudo_inverse_ = eig.eigenvectors() * inverse_values.asDiagonal() * eig.eigenvectors().transpose();
    }
    direct_coarsest_ = true;
    stats_.bytes += static_cast<std::size_t>(size * size) * sizeof(double);
  }
  double total = 0;
  for (std::size_t b : stats_.blocks) total += static_cast<double>(b);
  stats_.operator_complexity = total / static_cast<double>(stats_.blocks.front());
}

void SmoothedAggregation::smooth(const Level& level, const Vector& b, Vector& x, bool zero_start) const {
  const BlockOperator& a = *level.a;
  const double upper = level.lambda_max, lower = upper / options_.smoothing_ratio;
  const double theta = 0.5 * (upper + lower), delta = 0.5 * (upper - lower), sigma = theta / delta;
  double rho = 1.0 / sigma;
  if (zero_start) {
    x.setZero(b.size());
    level.r = b;
  } else {
    a.residual(x, b, level.r);
  }
  multiply_blocks(level.inverse_diagonal, level.r, level.d);
  level.d /= theta;
  for (int k = 1;; ++k) {
    axpy(1.0, level.d, x);
    if (k >= options_.smoother_degree) break;
    a.multiply(level.d, level.z);
    axpy(-1.0, level.z, level.r);
    const double rho_next = 1.0 / (2.0 * sigma - rho);
    multiply_blocks(level.inverse_diagonal, level.r, level.z);
    const double keep = rho_next * rho, gain = 2.0 * rho_next / delta;
    for_each_chunk(level.d.size(), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
      level.d.segment(lo, hi - lo) = keep * level.d.segment(lo, hi - lo) + gain * level.z.segment(lo, hi - lo);
    });
    rho = rho_next;
  }
}

void SmoothedAggregation::cycle(std::size_t l, const Vector& b, Vector& x) const {
  const Level& level = levels_[l];
  if (l + 1 == levels_.size()) {
    if (direct_coarsest_) {
      x = pseudo_inverse_.size() > 0 ? Vector(pseudo_inverse_ * b) : Vector(coarsest_.solve(b));
    } else {
      smooth(level, b, x, true);
    }
    return;
  }
  smooth(level, b, x, true);
  level.a->residual(x, b, level.r);
  multiply_transposed(level.prolongation, level.r, level.coarse_b, level.partials);
  cycle(l + 1, level.coarse_b, level.coarse_x);
  multiply(level.prolongation, level.coarse_x, level.z);
  axpy(1.0, level.z, x);
  smooth(level, b, x, false);
}

void SmoothedAggregation::apply(const Vector& r, Vector& z) const { cycle(0, r, z); }

}  // namespace cobeam
