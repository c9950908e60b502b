#pragma once
// Smoothed-aggregation multigrid for the lattice stiffness, used as the preconditioner of the
// static solver's conjugate gradients (Vanek, Mandel and Brezina 1996, in the variant for
// elasticity: the near-null space is the six rigid motions, so the coarse spaces contain them
// exactly and the iteration count hardly grows with the sample size). The levels:
//   aggregates    cubic cells of about `aggregate_edge` node spacings (geometric, deterministic)
//   tentative P   per aggregate, an orthonormal basis of the rigid motions restricted to it
//   smoothed P    (I - 4/(3 lambda) D^-1 A) P_tentative, D the 6x6 diagonal blocks
//   coarse A      P^T A P, and so on down to a dense Cholesky factor
// One application is a symmetric V-cycle with Chebyshev smoothing in D^-1 A (the same polynomial
// before and after), so the preconditioner is symmetric positive definite. Everything is a
// per-row loop or a fixed-order reduction: the bits do not depend on the thread count.
#include <Eigen/Cholesky>
#include <memory>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/solver/block_operator.hpp"

namespace cobeam {

struct MultigridOptions {
  double aggregate_edge = 3.0;       // in node spacings: about 27 nodes per aggregate in the bulk
  int smoother_degree = 2;           // Chebyshev polynomial degree, before and after the coarse correction
  double smoothing_ratio = 20;       // the smoother targets eigenvalues of D^-1 A in [lambda_max / ratio, lambda_max]
  std::size_t coarsest_nodes = 150;  // solved directly (dense Cholesky) at or below this size
  int max_levels = 12;
};

struct MultigridStats {
  std::vector<std::size_t> nodes;   // per level
  std::vector<std::size_t> blocks;  // nonzero 6x6 blocks of A per level
  double operator_complexity = 0;   // sum of blocks / fine blocks
  std::size_t bytes = 0;            // matrices and factors held by the hierarchy (not the fine A)
};

class SmoothedAggregation {
 public:
  /// `fine` must outlive this object. `near_null[k]` holds node k's six rigid motions (rows:
  /// its unknowns, zero where not free; columns: translation, rotation about `mode_centre`).
  /// `singular_modes` (6 x m) are the combinations of those columns that are free rigid motions
  /// of the whole body (the null space of `fine`); the coarsest solve regularises them.
  SmoothedAggregation(const BlockOperator& fine, const std::vector<Vec3>& coordinates, const Vec3& mode_centre,
                      std::vector<Mat6> near_null, const Eigen::Matrix<double, 6, Eigen::Dynamic>& singular_modes,
                      const MultigridOptions& options = {});

  /// z = M^-1 r (one V-cycle from z = 0).
  void apply(const Vector& r, Vector& z) const;
  const MultigridStats& stats() const { return stats_; }

 private:
  struct Level {
    const BlockOperator* a = nullptr;
    std::unique_ptr<StoredBlocks> owned;  // coarse levels own their matrix
    std::vector<Mat6> inverse_diagonal;
    double lambda_max = 0;
    SinglePrecisionBlocks prolongation;  // to this level from the next coarser one
    mutable Vector r, d, z, coarse_b, coarse_x;
    mutable std::vector<Vector> partials;  // of the restriction prolongation^T r
  };
  void smooth(const Level& level, const Vector& b, Vector& x, bool zero_start) const;
  void cycle(std::size_t l, const Vector& b, Vector& x) const;

  MultigridOptions options_;
  std::vector<Level> levels_;
  Eigen::LLT<Eigen::MatrixXd> coarsest_;
  Eigen::MatrixXd pseudo_inverse_;  // used instead when the coarsest matrix is singular
  bool direct_coarsest_ = false;
  MultigridStats stats_;
};

}  // namespace cobeam
