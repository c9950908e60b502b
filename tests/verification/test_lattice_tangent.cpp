// The static solver's matrix-free pieces against the same algebra written out densely:
// LatticeTangent against the bond tangents of solver/beam_tangent.hpp assembled into one dense
// matrix, and the multigrid's Galerkin product and streamed restriction against dense products.
#include <gtest/gtest.h>

#include <random>

#include "cobeam/model/periodic_cell.hpp"
#include "cobeam/solver/beam_tangent.hpp"
#include "cobeam/solver/block_operator.hpp"
#include "cobeam/solver/lattice_tangent.hpp"
#include "support/lattice_sample.hpp"

namespace cobeam {
namespace {

using Dense = Eigen::MatrixXd;

// K over all unknowns (u, l theta per particle), from each intact bond's 12 x 12 tangent.
Dense dense_tangent(const Model& m, double l) {
  const auto n = static_cast<Eigen::Index>(6 * m.particles.size());
  Dense k = Dense::Zero(n, n);
  for (std::size_t b = 0; b < m.bonds.size(); ++b) {
    if (m.bonds.broken[b]) continue;
    const Vec3 d = bond_chord(m.particles, m.bonds, b);
    const BeamStiffness s{m.bonds.axial_stiffness[b], m.bonds.bending_stiffness[b], m.bonds.torsion_stiffness[b]};
    const BeamTangent t = beam_tangent(d.normalized(), d.norm(), s, l);
    const auto i = static_cast<Eigen::Index>(6 * m.bonds.i[b]), j = static_cast<Eigen::Index>(6 * m.bonds.j[b]);
    k.block<6, 6>(i, i) += t.ii;
    k.block<6, 6>(i, j) += t.ij;
    k.block<6, 6>(j, i) += t.ij.transpose();
    k.block<6, 6>(j, j) += t.jj;
  }
  return k;
}

// The free-free part, with the identity on the other unknowns.
Dense restricted(Dense k, const FreeMask& free) {
  for (Eigen::Index r = 0; r < k.rows(); ++r) {
    if (is_free(free, static_cast<std::size_t>(r / 6), static_cast<int>(r % 6))) continue;
    k.row(r).setZero();
    k.col(r).setZero();
    k(r, r) = 1;
  }
  return k;
}

Vector random_vector(Eigen::Index n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Vector v(n);
  for (Eigen::Index k = 0; k < n; ++k) v[k] = u(rng);
  return v;
}

// A sample with some unknowns fixed: the x_min layer's translations along x and a few rotations.
struct Sample {
  Model model = test::jittered_cube(0.02, 5);
  FreeMask free;
  double l = model.particles.mean_radius();
  Sample() {
    free.assign(model.particles.size(), kAllFree);
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (model.particles.position[k].x() < 2 * l) free[k] &= static_cast<std::uint8_t>(~1u);
      if (k % 7 == 0) free[k] &= static_cast<std::uint8_t>(~(1u << 4));
    }
  }
};

// The tangent's coefficients are stored in single precision (relative rounding 6e-8 each), so
// its products agree with the double-precision dense tangent to ~1e-7 of |K||x|; 1e-6 leaves a
// margin, while a wrong sign, a lost block or a mask applied on the wrong side is O(1).
TEST(LatticeTangent, IsTheAssembledBondTangentsRestrictedToTheFreeUnknowns) {
  const Sample s;
  const LatticeTangent a(s.model, s.free, s.l);
  const Dense full = dense_tangent(s.model, s.l), k = restricted(full, s.free);
  const Vector x = random_vector(k.rows(), 7);
  Vector y, r;
  a.multiply(x, y);
  const double scale = k.norm() * x.norm();
  EXPECT_LT((y - k * x).norm(), 1e-6 * scale);
  ASSERT_GT((full * x - k * x).norm(), 1e-2 * scale);  // the fixed unknowns matter in this sample
  a.multiply_unrestricted(x, y);
  EXPECT_LT((y - full * x).norm(), 1e-6 * scale);
  const Vector b = random_vector(k.rows(), 8);
  a.residual(x, b, r);
  EXPECT_LT((r - (b - k * x)).norm(), 1e-6 * scale);
}

// The rows the multigrid reads (row_blocks, diagonal_block) are the operator it applies: the
// same single-precision coefficients, so they agree to double round-off (1e-12).
TEST(LatticeTangent, RowBlocksAreTheOperatorItApplies) {
  const Sample s;
  const LatticeTangent a(s.model, s.free, s.l);
  const auto n = static_cast<Eigen::Index>(6 * a.rows());
  Dense rows = Dense::Zero(n, n);
  RowBlocks row;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    a.row_blocks(r, row);
    for (const auto& [c, blk] : row) rows.block<6, 6>(6 * static_cast<Eigen::Index>(r), 6 * Eigen::Index{c}) += blk;
    EXPECT_LT(
        (a.diagonal_block(r) - rows.block<6, 6>(6 * static_cast<Eigen::Index>(r), 6 * static_cast<Eigen::Index>(r)))
            .norm(),
        1e-12 * rows.norm());
  }
  const Vector x = random_vector(n, 9);
  Vector y;
  a.multiply(x, y);
  EXPECT_LT((y - rows * x).norm(), 1e-12 * rows.norm() * x.norm());
  EXPECT_EQ(a.blocks(), a.rows() + 2 * s.model.bonds.size());
}

// A random sparse prolongator (1 to 3 blocks a row over 9 coarse nodes, single precision): the
// Galerkin product formed a few coarse rows at a time is P^T A P, and the streamed restriction
// is P^T x, both to double round-off (1e-12; the summation orders differ).
TEST(LatticeTangent, GalerkinProductAndRestrictionAreTheDenseProducts) {
  const Sample s;
  const LatticeTangent a(s.model, s.free, s.l);
  const std::size_t coarse = 9;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  SinglePrecisionBlocks p;
  p.rows = a.rows();
  p.cols = coarse;
  p.row_start.assign(p.rows + 1, 0);
  for (std::size_t r = 0; r < p.rows; ++r) {
    const std::size_t count = 1 + r % 3;
    for (std::size_t e = 0; e < count; ++e) {
      p.column.push_back(static_cast<std::uint32_t>((r / 4 + 2 * e) % coarse));
      Mat6f blk;
      for (int i = 0; i < 36; ++i) blk(i / 6, i % 6) = u(rng);
      p.block.push_back(blk);
    }
    p.row_start[r + 1] = p.column.size();
  }
  Dense pd = Dense::Zero(static_cast<Eigen::Index>(6 * p.rows), static_cast<Eigen::Index>(6 * coarse));
  for (std::size_t r = 0; r < p.rows; ++r)
    for (std::size_t e = p.row_start[r]; e < p.row_start[r + 1]; ++e)
      pd.block<6, 6>(6 * static_cast<Eigen::Index>(r), 6 * Eigen::Index{p.column[e]}) += p.block[e].cast<double>();
  Dense ad = Dense::Zero(pd.rows(), pd.rows());
  for (Eigen::Index c = 0; c < ad.cols(); ++c) {
    Vector unit = Vector::Zero(ad.rows()), col;
    unit[c] = 1;
    a.multiply(unit, col);
    ad.col(c) = col;
  }
  const BlockSparseMatrix g = galerkin_product(p, transpose_pattern(p), a);
  Dense gd = Dense::Zero(pd.cols(), pd.cols());
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t e = g.row_start[r]; e < g.row_start[r + 1]; ++e)
      gd.block<6, 6>(6 * static_cast<Eigen::Index>(r), 6 * Eigen::Index{g.column[e]}) += g.block[e];
  const Dense expected = pd.transpose() * ad * pd;
  EXPECT_LT((gd - expected).norm(), 1e-12 * expected.norm());

  const Vector x = random_vector(pd.rows(), 12);
  Vector y;
  std::vector<Vector> partials;
  multiply_transposed(p, x, y, partials);
  EXPECT_LT((y - pd.transpose() * x).norm(), 1e-12 * pd.norm() * x.norm());
}

}  // namespace
}  // namespace cobeam
