// The random fibre array (packing/fibre_array.hpp): its radius from the fraction, every gap at
// least the minimum (checked here by brute force over the nearest images), the same arrangement
// for a seed and another for another seed, the periodic images that make up the cut fibres'
// area, and a clear refusal when the fibres cannot fit.
#include <gtest/gtest.h>

#include <cmath>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/fibre_array.hpp"

namespace cobeam {
namespace {

constexpr double kPi = 3.14159265358979323846;

Box cell() {
  Box b;
  b.hi = Vec3(0.02, 0.1, 0.1);
  return b;
}

FibreArraySettings settings(double fraction, std::uint64_t seed = 1) {
  FibreArraySettings s;
  s.axis = 0;
  s.count = 25;
  s.fraction = fraction;
  s.min_gap = 0.002;
  s.seed = seed;
  return s;
}

TEST(FibreArray, RadiusFromTheFractionAndEveryGapAtLeastTheMinimum) {
  for (double fraction : {0.3, 0.5}) {
    const FibreArray a = random_fibre_array(cell(), settings(fraction));
    ASSERT_EQ(a.centre.size(), 25u);
    EXPECT_NEAR(25 * kPi * a.radius * a.radius / (0.1 * 0.1), fraction, 1e-14);
    double smallest = 1.0;
    for (std::size_t i = 0; i < a.centre.size(); ++i) {
      EXPECT_DOUBLE_EQ(a.centre[i].x(), 0.01);  // on the box's middle plane along the fibres
      for (std::size_t j = 0; j < i; ++j)
        for (int du = -1; du <= 1; ++du)
          for (int dv = -1; dv <= 1; ++dv) {
            const double dy = a.centre[j].y() + 0.1 * du - a.centre[i].y(), dz = a.centre[j].z() + 0.1 * dv - a.centre[i].z();
            smallest = std::min(smallest, std::hypot(dy, dz) - 2 * a.radius);
          }
    }
    EXPECT_GE(smallest, 0.002) << fraction;
    EXPECT_NEAR(smallest, a.smallest_gap, 1e-15) << fraction;
    EXPECT_GT(a.acceptance, 0.1) << fraction;  // the shaking moved them (the step adapts to a third)
  }
}

TEST(FibreArray, ASeedGivesOneArrangement) {
  const FibreArray a = random_fibre_array(cell(), settings(0.3, 4));
  const FibreArray b = random_fibre_array(cell(), settings(0.3, 4));
  const FibreArray c = random_fibre_array(cell(), settings(0.3, 5));
  for (std::size_t k = 0; k < a.centre.size(); ++k) EXPECT_EQ(a.centre[k], b.centre[k]) << k;
  double moved = 0;
  for (std::size_t k = 0; k < a.centre.size(); ++k) moved += (a.centre[k] - c.centre[k]).norm();
  EXPECT_GT(moved, 25 * 0.01);  // another seed, another arrangement
}

// The fibres and their images, each clipped to the box's section, hold N pi r^2: the area of the
// section inside some cylinder, counted on a 2000 x 2000 grid (error ~ perimeter x cell, 1e-3).
TEST(FibreArray, ImagesCompleteTheFibresCutByTheFaces) {
  const FibreArray a = random_fibre_array(cell(), settings(0.5));
  const std::vector<Inclusion> inc = fibre_inclusions(a, cell(), 1, "fibre");
  EXPECT_GT(inc.size(), 25u);
  const int n = 2000;
  std::size_t inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 x(0.01, (i + 0.5) * 0.1 / n, (j + 0.5) * 0.1 / n);
      for (const Inclusion& f : inc)
        if (f.shape.contains(x)) {
          ++inside;
          break;
        }
    }
  EXPECT_NEAR(static_cast<double>(inside) / (n * n), 0.5, 1e-3);
}

TEST(FibreArray, FibresThatCannotFitAreRefused) {
  FibreArraySettings s = settings(0.7);
  try {
    random_fibre_array(cell(), s);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("phases.fibres"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cobeam
