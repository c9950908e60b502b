// Phases from geometry: membership of each shape, the exact geometric volume fractions against
// closed forms, the grid estimate against an independent closed form (a cylinder cut by the box),
// and overlapping inclusions as an input error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/packing.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace {

using namespace cobeam;
constexpr double pi = 3.14159265358979323846;

Box unit_box() {
  Box b;
  b.hi = Vec3::Ones();
  return b;
}

Shape cylinder_x(double y, double z, double r) {
  Shape s;
  s.kind = ShapeKind::cylinder;
  s.centre = Vec3(0.3, y, z);  // any point on the axis
  s.axis = Vec3::UnitX();
  s.radius = r;
  return s;
}

TEST(PhaseGeometry, ShapesContainWhatTheyShould) {
  const Shape c = cylinder_x(0.5, 0.5, 0.25);
  EXPECT_TRUE(c.contains(Vec3(0.0, 0.5, 0.74)));   // anywhere along the axis
  EXPECT_TRUE(c.contains(Vec3(0.99, 0.5, 0.26)));
  EXPECT_FALSE(c.contains(Vec3(0.5, 0.5, 0.76)));
  EXPECT_EQ(c.aligned_axis(), 0);
  Shape tilted = c;
  tilted.axis = Vec3(1, 1, 0).normalized();
  EXPECT_EQ(tilted.aligned_axis(), -1);
  // Distance from the tilted axis through (0.3, 0.5, 0.5): the point (0.4, 0.6, 0.5) lies on it.
  EXPECT_TRUE(tilted.contains(Vec3(0.4, 0.6, 0.5)));
  EXPECT_FALSE(tilted.contains(Vec3(0.5, 0.3, 0.5)));  // 0.2 sqrt(2) = 0.28 from the axis

  Shape s;
  s.kind = ShapeKind::sphere;
  s.centre = Vec3(0.5, 0.5, 0.5);
  s.radius = 0.1;
  EXPECT_TRUE(s.contains(Vec3(0.55, 0.55, 0.55)));
  EXPECT_FALSE(s.contains(Vec3(0.56, 0.56, 0.56)));  // 0.104 from the centre

  Shape b;
  b.kind = ShapeKind::box;
  b.box.lo = Vec3(0.1, 0.2, 0.3);
  b.box.hi = Vec3(0.2, 0.4, 0.6);
  EXPECT_TRUE(b.contains(Vec3(0.15, 0.3, 0.5)));
  EXPECT_FALSE(b.contains(Vec3(0.25, 0.3, 0.5)));
}

TEST(PhaseGeometry, ExactFractionsMatchClosedForms) {
  const Box box = unit_box();
  const GeometricFraction c = geometric_volume_fraction(cylinder_x(0.5, 0.5, 0.25), box);
  EXPECT_TRUE(c.exact);
  EXPECT_DOUBLE_EQ(c.value, pi / 16);  // the paper's fibre: 19.6 %
  Shape s;
  s.kind = ShapeKind::sphere;
  s.centre = Vec3::Constant(0.5);
  s.radius = 0.3;
  EXPECT_DOUBLE_EQ(geometric_volume_fraction(s, box).value, 4.0 / 3.0 * pi * 0.027);
  Shape b;
  b.kind = ShapeKind::box;
  b.box.lo = Vec3(-1, 0.5, 0.5);  // clipped by the sample box to 1 x 0.5 x 0.5
  b.box.hi = Vec3(2, 2, 0.75);
  EXPECT_DOUBLE_EQ(geometric_volume_fraction(b, box).value, 0.125);
}

TEST(PhaseGeometry, GridEstimateOfACutCylinderMatchesTheCircularSegment) {
  // A cylinder of radius 0.3 whose axis runs 0.1 above the face z = 0: inside the box is the
  // circle minus a segment of height g = r - 0.1, of area r^2 acos((r - g)/r) - (r - g) sqrt(2 r g - g^2).
  const double r = 0.3, d = 0.1;  // d: axis distance from the cutting face
  const double g = r - d;
  const double segment = r * r * std::acos((r - g) / r) - (r - g) * std::sqrt(2 * r * g - g * g);
  const double expected = pi * r * r - segment;
  const GeometricFraction f = geometric_volume_fraction(cylinder_x(0.5, d, r), unit_box());
  EXPECT_FALSE(f.exact);
  // Midpoint rule on 256^3 cells: the boundary cells' error averages out; 2e-3 relative is about
  // one layer of boundary cells (perimeter x cell size / area), an upper bound.
  EXPECT_NEAR(f.value, expected, 2e-3 * expected);
}

TEST(PhaseGeometry, AssignsPhasesAndRefusesOverlaps) {
  Packing p;
  p.box = unit_box();
  p.centre = {Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.9, 0.9), Vec3(0.1, 0.1, 0.1)};
  p.radius = {0.05, 0.05, 0.05};
  Inclusion fibre{"fibre", 1, cylinder_x(0.5, 0.5, 0.25)};
  Inclusion corner{"corner", 2, {}};
  corner.shape.kind = ShapeKind::box;
  corner.shape.box.lo = Vec3::Zero();
  corner.shape.box.hi = Vec3::Constant(0.2);
  const auto phase = assign_phases(p, {fibre, corner});
  EXPECT_EQ(phase, (std::vector<std::uint8_t>{1, 0, 2}));

  Inclusion ball{"ball", 2, {}};
  ball.shape.kind = ShapeKind::sphere;
  ball.shape.centre = Vec3(0.5, 0.5, 0.6);
  ball.shape.radius = 0.2;
  try {
    assign_phases(p, {fibre, ball});
    FAIL() << "overlap not reported";
  } catch (const UserError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("phases.inclusions.fibre and phases.inclusions.ball overlap"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle 0"), std::string::npos) << msg;
  }
}

// The chord of a line through each shape, from the shape's equation solved by hand.
TEST(PhaseGeometry, ChordsOfLinesThroughEachShape) {
  auto expect_chord = [](const Shape& shape, const Vec3& a, const Vec3& b, double in, double out) {
    const auto c = shape.chord(a, b);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->first, in, 1e-15);
    EXPECT_NEAR(c->second, out, 1e-15);
  };
  // Across a cylinder of radius 0.25 about (y, z) = (0.5, 0.5): y = 4t - 1.5 from 0.25 to 0.75.
  const Shape cyl = cylinder_x(0.5, 0.5, 0.25);
  expect_chord(cyl, Vec3(0.7, -1.5, 0.5), Vec3(0.7, 2.5, 0.5), 0.4375, 0.5625);
  EXPECT_FALSE(cyl.chord(Vec3(0, -1, 0.8), Vec3(0, 2, 0.8)).has_value());  // passes 0.3 from the axis
  const auto along = cyl.chord(Vec3(0, 0.5, 0.6), Vec3(1, 0.5, 0.6));      // parallel, inside
  ASSERT_TRUE(along.has_value());
  EXPECT_TRUE(std::isinf(along->first) && std::isinf(along->second));
  EXPECT_FALSE(cyl.chord(Vec3(0, 0.5, 0.9), Vec3(1, 0.5, 0.9)).has_value());  // parallel, outside
  // A sphere of radius 0.5 at the origin, a line along x from -2 to 2, and one offset by 0.3:
  // x^2 + 0.09 = 0.25 at x = +-0.4.
  Shape ball;
  ball.kind = ShapeKind::sphere;
  ball.radius = 0.5;
  expect_chord(ball, Vec3(-2, 0, 0), Vec3(2, 0, 0), 0.375, 0.625);
  expect_chord(ball, Vec3(-2, 0.3, 0), Vec3(2, 0.3, 0), 0.4, 0.6);
  EXPECT_FALSE(ball.chord(Vec3(-2, 0.6, 0), Vec3(2, 0.6, 0)).has_value());
  // The unit box: x = 4t - 1 in [0, 1]; a line outside it in y; a diagonal entering at a corner.
  Shape box;
  box.kind = ShapeKind::box;
  box.box = unit_box();
  expect_chord(box, Vec3(-1, 0.5, 0.5), Vec3(3, 0.5, 0.5), 0.25, 0.5);
  EXPECT_FALSE(box.chord(Vec3(-1, 1.5, 0.5), Vec3(3, 1.5, 0.5)).has_value());
  expect_chord(box, Vec3(-1, -1, -1), Vec3(2, 2, 2), 1.0 / 3, 2.0 / 3);
}


TEST(PhaseGeometry, SignedDistancesOfEachShape) {
  Shape sphere;
  sphere.kind = ShapeKind::sphere, sphere.centre = Vec3(1, 1, 1), sphere.radius = 0.5;
  EXPECT_DOUBLE_EQ(sphere.signed_distance(Vec3(1, 1, 1)), -0.5);
  EXPECT_DOUBLE_EQ(sphere.signed_distance(Vec3(2, 1, 1)), 0.5);
  Shape cylinder;
  cylinder.kind = ShapeKind::cylinder, cylinder.centre = Vec3(0, 1, 1), cylinder.axis = Vec3::UnitX();
  cylinder.radius = 0.25;
  EXPECT_DOUBLE_EQ(cylinder.signed_distance(Vec3(7, 1, 1.75)), 0.5);  // along the axis: no matter
  EXPECT_DOUBLE_EQ(cylinder.signed_distance(Vec3(-3, 1.125, 1)), -0.125);
  Shape box;
  box.kind = ShapeKind::box, box.box = Box{Vec3(0, 0, 0), Vec3(1, 2, 3)};
  EXPECT_DOUBLE_EQ(box.signed_distance(Vec3(0.5, 1, 1.5)), -0.5);  // nearest the x faces
  EXPECT_DOUBLE_EQ(box.signed_distance(Vec3(0.5, 1, 3.25)), 0.25);
  EXPECT_DOUBLE_EQ(box.signed_distance(Vec3(1.3, 2.4, 1)), 0.5);  // beyond an edge: 0.3, 0.4
}

// By volume, a fibre's particles hold its geometric share of the particle volume to within half a
// particle, and only particles at its surface differ from the centre rule.
TEST(PhaseGeometry, AssignmentByVolumeMeetsTheGeometricShare) {
  const Packing packing = make_jittered_packing(Box{Vec3::Zero(), Vec3(0.1, 0.1, 0.1)}, 20, 0.2, 3);
  Inclusion fibre;
  fibre.shape.kind = ShapeKind::cylinder, fibre.shape.centre = Vec3(0.05, 0.05, 0.05);
  fibre.shape.axis = Vec3::UnitX(), fibre.shape.radius = 0.025;
  const std::vector<Inclusion> inclusions{fibre};
  const auto by_centre = assign_phases(packing, inclusions), by_volume = assign_phases_by_volume(packing, inclusions);
  double held = 0, largest = 0;
  for (std::size_t p = 0; p < packing.size(); ++p) {
    const double v = 4.0 / 3.0 * pi * std::pow(packing.radius[p], 3);
    largest = std::max(largest, v);
    if (by_volume[p] == 1) held += v;
    if (by_volume[p] != by_centre[p]) {
      EXPECT_LT(std::abs(fibre.shape.signed_distance(packing.centre[p])), 2 * packing.max_radius()) << p;
    }
  }
  const double target = geometric_volume_fraction(fibre.shape, packing.box).value * packing.solid_volume();
  EXPECT_LE(std::abs(held - target), 0.5 * largest);
  EXPECT_NE(by_volume, by_centre);  // the jittered lattice's centre rule misses the share
}

}  // namespace
