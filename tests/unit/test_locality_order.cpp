// Morton renumbering of the particles (packing/locality_order.hpp, ModelBuildOptions::
// locality_order): a permutation, deterministic, spatially coherent, and invisible to the physics
// (the same bonds with the same parameters, only numbered differently).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/locality_order.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {
namespace {

TEST(LocalityOrder, MortonKeysInterleaveTheAxes) {
  Box box;
  box.hi = Vec3::Constant(1.0);
  EXPECT_EQ(morton_key(Vec3::Zero(), box), 0u);
  // The top cell along one axis sets every third bit from that axis' offset.
  const std::uint64_t x = morton_key(Vec3(1, 0, 0), box), y = morton_key(Vec3(0, 1, 0), box);
  EXPECT_EQ(x, 0x1249249249249249ULL & ((1ULL << 63) - 1));
  EXPECT_EQ(y, x << 1);
}

TEST(LocalityOrder, RenumberingIsAPermutationThatKeepsEveryBond) {
  Box box;
  box.hi = Vec3::Constant(1e-2);
  const Packing p = make_jittered_packing(box, 8, 0.2, 5);
  Material m;
  m.name = "m";
  m.density = 2000;
  m.youngs_modulus_micro = 1e10;
  m.radius_ratio = 0.5;
  m.cte = 1e-5;
  ModelBuildOptions plain;
  plain.gap_tolerance = 0.1 * 2.0 * p.mean_radius();
  ModelBuildOptions ordered = plain;
  ordered.locality_order = true;
  const Model a = build_model(p, {m}, std::vector<std::uint8_t>(p.size(), 0), plain);
  const Model b = build_model(p, {m}, std::vector<std::uint8_t>(p.size(), 0), ordered);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  ASSERT_EQ(a.bonds.size(), b.bonds.size());
  // Map b's particles to a's by position (exact copies of the packing's centres).
  std::map<std::array<double, 3>, std::size_t> index;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    const Vec3& x = a.particles.position[k];
    index[{x.x(), x.y(), x.z()}] = k;
  }
  std::vector<std::size_t> to_a(b.particles.size());
  for (std::size_t k = 0; k < b.particles.size(); ++k) {
    const Vec3& x = b.particles.position[k];
    to_a[k] = index.at({x.x(), x.y(), x.z()});
  }
  std::vector<std::size_t> sorted = to_a;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";
  // Same bonds, same parameters; b's are sorted by (i, j) with i < j.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> bond_a;
  for (std::size_t k = 0; k < a.bonds.size(); ++k) bond_a[{a.bonds.i[k], a.bonds.j[k]}] = k;
  for (std::size_t k = 0; k < b.bonds.size(); ++k) {
    ASSERT_LT(b.bonds.i[k], b.bonds.j[k]);
    if (k > 0) {
      ASSERT_LT(std::pair(b.bonds.i[k - 1], b.bonds.j[k - 1]), std::pair(b.bonds.i[k], b.bonds.j[k]));
    }
    const std::size_t i = to_a[b.bonds.i[k]], j = to_a[b.bonds.j[k]];
    const std::size_t ka = bond_a.at({std::min(i, j), std::max(i, j)});
    EXPECT_DOUBLE_EQ(b.bonds.rest_length[k], a.bonds.rest_length[ka]);
    EXPECT_DOUBLE_EQ(b.bonds.axial_stiffness[k], a.bonds.axial_stiffness[ka]);
  }
  // Locality: consecutive particles lie on average within 3 mean diameters of each other (a
  // random order would put them about half the box side, 8 diameters here, apart).
  double step = 0;
  for (std::size_t k = 1; k < b.particles.size(); ++k)
    step += (b.particles.position[k] - b.particles.position[k - 1]).norm();
  step /= static_cast<double>(b.particles.size() - 1);
  EXPECT_LT(step, 3.0 * 2.0 * p.mean_radius());
}

}  // namespace
}  // namespace cobeam
