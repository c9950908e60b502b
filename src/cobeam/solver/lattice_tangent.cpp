#include "cobeam/solver/lattice_tangent.hpp"

#include "cobeam/model/periodic_cell.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/solver/beam_tangent.hpp"
#include "cobeam/solver/cpu_versions.hpp"

namespace cobeam {
namespace {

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

LatticeTangent::LatticeTangent(const Model& m, const FreeMask& free, double rotation_scale) : free_(free) {
  const Bonds& bonds = m.bonds;
  const Incidence& inc = m.incidence;
  const std::size_t n = free.size();
  for (std::uint8_t f : free) all_free_ = all_free_ && f == kAllFree;
  start_.assign(n + 1, 0);
  for (std::size_t r = 0; r < n; ++r) {
    std::uint32_t intact = 0;
    inc.for_each(r, [&](std::uint32_t k, bool) { intact += bonds.broken[k] ? 0 : 1; });
    start_[r + 1] = start_[r] + intact;
  }
  const std::size_t entries = start_.back();
  other_.resize(entries);
  for (auto* a : {&nx_, &ny_, &nz_, &axial_, &shear_, &coupling_, &carry_, &torsion_}) a->resize(entries);
  const double s = 1.0 / rotation_scale;
  const auto rows = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (rows >= parallel_min_items())
  for (std::ptrdiff_t rr = 0; rr < rows; ++rr) {
    const auto r = static_cast<std::size_t>(rr);
    std::size_t e = start_[r];
    inc.for_each(r, [&](std::uint32_t k, bool is_i_end) {
      if (bonds.broken[k]) return;
      const Vec3 d = bond_chord(m.particles, bonds, k);
      const double length = d.norm();
      const Vec3 axis = (is_i_end ? 1.0 : -1.0) * d / length;  // from this particle to the other
      const double kb = bonds.bending_stiffness[k];
      other_[e] = is_i_end ? bonds.j[k] : bonds.i[k];
      nx_[e] = static_cast<float>(axis.x());
      ny_[e] = static_cast<float>(axis.y());
      nz_[e] = static_cast<float>(axis.z());
      axial_[e] = static_cast<float>(bonds.axial_stiffness[k]);
      shear_[e] = static_cast<float>(6.0 * kb / (length * length));
      coupling_[e] = static_cast<float>(3.0 * kb * s / length);
      carry_[e] = static_cast<float>(kb * s * s);
      torsion_[e] = static_cast<float>(bonds.torsion_stiffness[k] * s * s);
      ++e;
    });
  }
}

std::size_t LatticeTangent::bytes() const {
  return start_.size() * sizeof(std::uint32_t) + other_.size() * (sizeof(std::uint32_t) + 8 * sizeof(float)) +
         static_cast<std::size_t>(masked_.size()) * sizeof(double);
}

LatticeTangent::Entry LatticeTangent::entry(std::size_t e) const {
  return {Vec3(nx_[e], ny_[e], nz_[e]), axial_[e], shear_[e], coupling_[e], carry_[e], torsion_[e]};
}

// Row r of the tangent times x, summed over the row's entries (each bond is evaluated once per
// end): with e = u_o - u_r, sigma = l theta_r + l theta_o and n pointing from r to o,
//   F_r = -(k_n nn + shear P) e - coupling n x sigma
//   M_r / l = -coupling n x e + carry (2 P + t nn) l theta_r + carry (P - t nn) l theta_o
// (t = torsion / carry), i.e. the blocks K_rr and K_ro of solver/beam_tangent.hpp. The entry
// loop is a SIMD reduction over the row's bonds (the other ends' unknowns gathered).
COBEAM_INLINE void LatticeTangent::product_rows(std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& input,
                                                const Vector* identity_rows, const Vector* b, Vector& y) const {
  const double* x = input.data();
  for (std::ptrdiff_t r = lo; r < hi; ++r) {
    const double u0 = x[6 * r], u1 = x[6 * r + 1], u2 = x[6 * r + 2];
    const double t0 = x[6 * r + 3], t1 = x[6 * r + 4], t2 = x[6 * r + 5];
    double f0 = 0, f1 = 0, f2 = 0, m0 = 0, m1 = 0, m2 = 0;
    const std::uint32_t first = start_[static_cast<std::size_t>(r)], last = start_[static_cast<std::size_t>(r) + 1];
#pragma omp simd reduction(+ : f0, f1, f2, m0, m1, m2)
    for (std::uint32_t e = first; e < last; ++e) {
      const double* xo = x + 6 * std::size_t{other_[e]};
      const double n0 = nx_[e], n1 = ny_[e], n2 = nz_[e];
      const double axial = axial_[e], shear = shear_[e], coupling = coupling_[e], carry = carry_[e],
                   torsion = torsion_[e];
      const double e0 = xo[0] - u0, e1 = xo[1] - u1, e2 = xo[2] - u2;
      const double o0 = xo[3], o1 = xo[4], o2 = xo[5];
      const double s0 = t0 + o0, s1 = t1 + o1, s2 = t2 + o2;
      const double ne = n0 * e0 + n1 * e1 + n2 * e2;
      const double nr = n0 * t0 + n1 * t1 + n2 * t2, no = n0 * o0 + n1 * o1 + n2 * o2;
      const double a = (axial - shear) * ne;
      f0 -= a * n0 + shear * e0 + coupling * (n1 * s2 - n2 * s1);
      f1 -= a * n1 + shear * e1 + coupling * (n2 * s0 - n0 * s2);
      f2 -= a * n2 + shear * e2 + coupling * (n0 * s1 - n1 * s0);
      const double c = (torsion - 2.0 * carry) * nr - (carry + torsion) * no;
      m0 += carry * (2.0 * t0 + o0) - coupling * (n1 * e2 - n2 * e1) + c * n0;
      m1 += carry * (2.0 * t1 + o1) - coupling * (n2 * e0 - n0 * e2) + c * n1;
      m2 += carry * (2.0 * t2 + o2) - coupling * (n0 * e1 - n1 * e0) + c * n2;
    }
    Vec6 row;
    row << f0, f1, f2, m0, m1, m2;
    if (identity_rows) {
      const std::uint8_t mask = free_[static_cast<std::size_t>(r)];
      if (mask != kAllFree)
        for (int d = 0; d < 6; ++d)
          if (!((mask >> d) & 1u)) row[d] = (*identity_rows)[6 * r + d];
    }
    if (b)
      y.segment<6>(6 * r) = b->segment<6>(6 * r) - row;
    else
      y.segment<6>(6 * r) = row;
  }
}

namespace {
COBEAM_CPU_VERSIONS(tangent_rows,
                    (const LatticeTangent& a, std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& input,
                     const Vector* identity_rows, const Vector* b, Vector& y),
                    a.product_rows(lo, hi, input, identity_rows, b, y))
}  // namespace

const Vector& LatticeTangent::masked(const Vector& x) const {
  if (all_free_) return x;
  masked_ = x;
  zero_fixed(free_, masked_);
  return masked_;
}

void LatticeTangent::multiply(const Vector& x, Vector& y) const {
  const Vector& input = masked(x);
  y.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { tangent_rows(*this, lo, hi, input, &x, nullptr, y); });
}

void LatticeTangent::multiply_unrestricted(const Vector& x, Vector& y) const {
  y.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { tangent_rows(*this, lo, hi, x, nullptr, nullptr, y); });
}

void LatticeTangent::residual(const Vector& x, const Vector& b, Vector& out) const {
  const Vector& input = masked(x);
  out.resize(static_cast<Eigen::Index>(6 * rows()));
  for_each_chunk(static_cast<std::ptrdiff_t>(rows()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { tangent_rows(*this, lo, hi, input, &x, &b, out); });
}

namespace {

struct BondBlocks {
  Mat6 own, other;  // K_rr's share of this bond, K_ro
};

template <class Entry>
BondBlocks bond_blocks(const Entry& c) {
  const Mat3 nn = c.n * c.n.transpose();
  const Mat3 p = Mat3::Identity() - nn;
  const Mat3 translation = c.axial * nn + c.shear * p;
  const Mat3 coupling = c.coupling * cross_matrix(c.n);
  BondBlocks b;
  b.own << translation, -coupling, coupling, 2.0 * c.carry * p + c.torsion * nn;
  b.other << -translation, -coupling, -coupling, c.carry * p - c.torsion * nn;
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
  for (std::uint32_t e = start_[r]; e < start_[r + 1]; ++e) {
    const BondBlocks b = bond_blocks(entry(e));
    out.front().second += b.own;
    out.emplace_back(other_[e], b.other);
    mask_block(free_[r], free_[other_[e]], out.back().second);
  }
  finish_diagonal(free_[r], out.front().second);
}

Mat6 LatticeTangent::diagonal_block(std::size_t r) const {
  Mat6 d = Mat6::Zero();
  for (std::uint32_t e = start_[r]; e < start_[r + 1]; ++e) d += bond_blocks(entry(e)).own;
  finish_diagonal(free_[r], d);
  return d;
}

}  // namespace cobeam
