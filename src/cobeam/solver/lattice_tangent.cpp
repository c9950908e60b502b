#include "cobeam/solver/lattice_tangent.hpp"

#include "cobeam/model/periodic_cell.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/solver/cpu_versions.hpp"
#include "cobeam/solver/beam_tangent.hpp"

namespace cobeam {
namespace {

Vec3 load3(const Vector& x, std::size_t offset) { return x.segment<3>(static_cast<Eigen::Index>(offset)); }

/// Zeroes the components of (u, l theta) that `mask` does not free.
void mask_unknowns(std::uint8_t mask, Vec3& u, Vec3& t) {
  for (int d = 0; d < 3; ++d) {
    if (!((mask >> d) & 1u)) u[d] = 0;
    if (!((mask >> (3 + d)) & 1u)) t[d] = 0;
  }
}

/// Zeroes the rows and columns of a block that the row and column masks do not free.
void mask_block(std::uint8_t row_mask, std::uint8_t col_mask, Mat6& b) {
  if (row_mask == kAllFree && col_mask == kAllFree) return;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!((row_mask >> i) & 1u) || !((col_mask >> j) & 1u)) b(i, j) = 0;
}

}  // namespace

void zero_fixed(const FreeMask& free, Vector& v) {
  const auto n = static_cast<std::ptrdiff_t>(free.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::uint8_t f = free[static_cast<std::size_t>(k)];
    if (f == kAllFree) continue;
    for (int d = 0; d < 6; ++d)
      if (!((f >> d) & 1u)) v[6 * k + d] = 0;
  }
}

LatticeTangent::LatticeTangent(const Model& m, const FreeMask& free, double rotation_scale)
    : bonds_(m.bonds), incidence_(m.incidence), free_(free), coefficients_(m.bonds.size()) {
  const double s = 1.0 / rotation_scale;
  const auto n = static_cast<std::ptrdiff_t>(bonds_.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t kk = 0; kk < n; ++kk) {
    const auto k = static_cast<std::size_t>(kk);
    Coefficients& c = coefficients_[k];
    c = {};
    if (bonds_.broken[k]) continue;
    const Vec3 d = bond_chord(m.particles, bonds_, k);
    const double length = d.norm();
    const Vec3 axis = d / length;
    const double kb = bonds_.bending_stiffness[k];
    c = {{static_cast<float>(axis.x()), static_cast<float>(axis.y()), static_cast<float>(axis.z())},
         static_cast<float>(bonds_.axial_stiffness[k]),
         static_cast<float>(6.0 * kb / (length * length)),
         static_cast<float>(3.0 * kb * s / length),
         static_cast<float>(kb * s * s),
         static_cast<float>(bonds_.torsion_stiffness[k] * s * s)};
  }
  for (std::uint8_t broken : bonds_.broken) intact_ += broken ? 0 : 1;
}

// visit(other end, coefficients, n pointing from r to the other end) for r's intact bonds.
template <class Visit>
void LatticeTangent::for_each_intact(std::size_t r, Visit&& visit) const {
  incidence_.for_each(r, [&](std::uint32_t k, bool is_i_end) {
    if (bonds_.broken[k]) return;
    const Coefficients& c = coefficients_[k];
    const double sign = is_i_end ? 1.0 : -1.0;
    visit(is_i_end ? bonds_.j[k] : bonds_.i[k], c, Vec3(sign * Vec3(c.n[0], c.n[1], c.n[2])));
  });
}

// One bond's part of row r of the tangent times x: with e = u_o - u_r, sigma = l theta_r +
// l theta_o and n pointing from r to the other end o (sign = -1 at the bond's j end),
//   F_r = -(k_n nn + shear P) e - coupling n x sigma
//   M_r / l = -coupling n x e + carry (2 P + t nn) l theta_r + carry (P - t nn) l theta_o
// (t = torsion / carry), i.e. the blocks K_rr and K_ro of solver/beam_tangent.hpp.
template <bool restricted>
COBEAM_INLINE void LatticeTangent::add_bond_row(std::uint32_t k, double sign, const Vector& x, const Vec3& ur,
                                         const Vec3& tr, Vec3& f, Vec3& m) const {
  const Coefficients& c = coefficients_[k];
  const std::size_t o = sign > 0 ? bonds_.j[k] : bonds_.i[k];
  Vec3 uo = load3(x, 6 * o), to = load3(x, 6 * o + 3);
  if (restricted && free_[o] != kAllFree) mask_unknowns(free_[o], uo, to);
  const Vec3 n = sign * Vec3(c.n[0], c.n[1], c.n[2]);
  const double axial = c.axial, shear = c.shear, coupling = c.coupling, carry = c.carry, torsion = c.torsion;
  const Vec3 e = uo - ur;
  const double ne = n.dot(e), nr = n.dot(tr), no = n.dot(to);
  f -= ((axial - shear) * ne) * n + shear * e + coupling * n.cross(tr + to);
  m += carry * (2.0 * tr + to) - coupling * n.cross(e) + ((torsion - 2.0 * carry) * nr - (carry + torsion) * no) * n;
}

// Row r of the tangent times x, from the row's bonds alone (each bond is evaluated once per end).
template <bool restricted>
COBEAM_INLINE Vec6 LatticeTangent::row_product(std::size_t r, const Vector& x) const {
  const std::uint8_t row_mask = restricted ? free_[r] : kAllFree;
  Vec3 ur = load3(x, 6 * r), tr = load3(x, 6 * r + 3);
  if (row_mask != kAllFree) mask_unknowns(row_mask, ur, tr);
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  const Incidence& inc = incidence_;
  for (std::uint32_t e = inc.j_offsets[r]; e < inc.j_offsets[r + 1]; ++e)
    if (!bonds_.broken[inc.j_bond[e]]) add_bond_row<restricted>(inc.j_bond[e], -1.0, x, ur, tr, f, m);
  for (std::uint32_t k = inc.i_begin[r]; k < inc.i_begin[r + 1]; ++k)
    if (!bonds_.broken[k]) add_bond_row<restricted>(k, 1.0, x, ur, tr, f, m);
  Vec6 y;
  y << f, m;
  if (row_mask != kAllFree)
    for (int d = 0; d < 6; ++d)
      if (!((row_mask >> d) & 1u)) y[d] = x[static_cast<Eigen::Index>(6 * r) + d];
  return y;
}

template <bool restricted>
COBEAM_INLINE void LatticeTangent::product_rows(std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& x,
                                                   const Vector* b, Vector& y) const {
  for (std::ptrdiff_t r = lo; r < hi; ++r) {
    const Vec6 row = row_product<restricted>(static_cast<std::size_t>(r), x);
    if (b)
      y.segment<6>(6 * r) = b->segment<6>(6 * r) - row;
    else
      y.segment<6>(6 * r) = row;
  }
}

namespace {
COBEAM_CPU_VERSIONS(restricted_rows,
                    (const LatticeTangent& a, std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& x, const Vector* b,
                     Vector& y),
                    a.product_rows<true>(lo, hi, x, b, y))
}  // namespace

void LatticeTangent::multiply(const Vector& x, Vector& y) const {
  y.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { restricted_rows(*this, lo, hi, x, nullptr, y); });
}

void LatticeTangent::multiply_unrestricted(const Vector& x, Vector& y) const {
  y.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { product_rows<false>(lo, hi, x, nullptr, y); });
}

void LatticeTangent::residual(const Vector& x, const Vector& b, Vector& out) const {
  out.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { restricted_rows(*this, lo, hi, x, &b, out); });
}

namespace {

struct BondBlocks {
  Mat6 own, other;  // K_rr's share of this bond, K_ro
};

BondBlocks bond_blocks(const LatticeTangent::Coefficients& c, const Vec3& n) {
  const Mat3 nn = n * n.transpose();
  const Mat3 p = Mat3::Identity() - nn;
  const double axial = c.axial, shear = c.shear, carry = c.carry, torsion = c.torsion;
  const Mat3 translation = axial * nn + shear * p;
  const Mat3 coupling = double{c.coupling} * cross_matrix(n);
  BondBlocks b;
  b.own << translation, -coupling, coupling, 2.0 * carry * p + torsion * nn;
  b.other << -translation, -coupling, -coupling, carry * p - torsion * nn;
  return b;
}

void finish_diagonal(std::uint8_t mask, Mat6& d) {
  if (mask == kAllFree) return;
  mask_block(mask, mask, d);
  for (int i = 0; i < 6; ++i)
    if (!((mask >> i) & 1u)) d(i, i) = 1;
}

}  // namespace

void LatticeTangent::row_blocks(std::size_t r, RowBlocks& out) const {
  out.clear();
  out.emplace_back(static_cast<std::uint32_t>(r), Mat6::Zero());
  for_each_intact(r, [&](std::uint32_t o, const Coefficients& c, const Vec3& n) {
    const BondBlocks b = bond_blocks(c, n);
    out.front().second += b.own;
    out.emplace_back(o, b.other);
    mask_block(free_[r], free_[o], out.back().second);
  });
  finish_diagonal(free_[r], out.front().second);
}

Mat6 LatticeTangent::diagonal_block(std::size_t r) const {
  Mat6 d = Mat6::Zero();
  for_each_intact(r, [&](std::uint32_t, const Coefficients& c, const Vec3& n) { d += bond_blocks(c, n).own; });
  finish_diagonal(free_[r], d);
  return d;
}

}  // namespace cobeam
