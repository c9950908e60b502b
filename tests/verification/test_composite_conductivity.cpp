// The effective conductivity of a unidirectional composite, a fibre along z centred in a cube,
// from the steady slab: along the fibre the phases conduct in parallel (the rule of mixtures);
// across it, by mirror symmetry the cube with insulated sides is the unit cell of a square array
// of fibres, whose conductivity is Rayleigh's. Each phase's own conductivity on this packing is
// measured with the same slab (the lattice's constant times lambda_mu), so the comparison is of the
// mixing alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing.hpp"
#include "cobeam/packing/phase_geometry.hpp"
#include "cobeam/thermal/steady_conduction.hpp"
#include "cobeam/thermal/thermal_network.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

constexpr double kPi = std::numbers::pi;

// Rayleigh's square array of cylinders at fibre fraction f, to its f^4 term:
// lambda / lambda_m = 1 + 2 f / (B - f - 0.3058 f^4 / B), B = (lambda_f + lambda_m) / (lambda_f - lambda_m).
// Without the f^4 term it is Maxwell's (and Hashin's composite-cylinder) formula.
double rayleigh_square_array(double matrix, double fibre, double f) {
  const double b = (fibre + matrix) / (fibre - matrix);
  return matrix * (1 + 2 * f / (b - f - 0.3058 * std::pow(f, 4) / b));
}

struct Mixing {
  Vec3 homogeneous, composite;  // the slab's conductivity along x, y, z at lambda_mu = 1 everywhere, and of the composite
};

Mixing measure(int sites, double fibre_radius, double contrast) {
  Box box;
  box.hi = Vec3::Constant(1.0);
  const Packing packing = make_jittered_packing(box, sites, 0.05, 5);
  Inclusion fibre;
  fibre.shape.kind = ShapeKind::cylinder;
  fibre.shape.centre = Vec3(0.5, 0.5, 0.5);
  fibre.shape.axis = Vec3::UnitZ();
  fibre.shape.radius = fibre_radius;
  const std::vector<std::uint8_t> phase = assign_phases(packing, {fibre});
  Material matrix = test::test_material(), fibre_material = test::test_material();
  matrix.name = "matrix_phase";
  fibre_material.name = "fibre_phase";
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2 * packing.mean_radius();
  const Model model = build_model(packing, {matrix, fibre_material}, phase, build);
  const ThermalNetwork one = build_thermal_network(model, {{1.0, 1.0}, {1.0, 1.0}});
  const ThermalNetwork two = build_thermal_network(model, {{1.0, 1.0}, {contrast, 1.0}});
  Mixing m;
  for (int axis = 0; axis < 3; ++axis) {
    const double layer = 2 * packing.mean_radius();
    m.homogeneous[axis] = steady_slab(model, one, axis, layer).conductivity;
    m.composite[axis] = steady_slab(model, two, axis, layer).conductivity;
  }
  return m;
}

struct Errors {
  double axial = 0, transverse = 0;  // relative to the closed forms; transverse: the worse of x and y
};

Errors mixing_errors(int sites, double contrast) {
  const double radius = 0.3, f = kPi * radius * radius;  // the geometric fibre fraction, 0.283
  const Mixing m = measure(sites, radius, contrast);
  const double axial = (1 - f) + f * contrast, transverse = rayleigh_square_array(1.0, contrast, f);
  Errors e;
  e.axial = m.composite.z() / m.homogeneous.z() / axial - 1;
  for (int axis : {0, 1})
    e.transverse = std::max(e.transverse, std::abs(m.composite[axis] / m.homogeneous[axis] / transverse - 1));
  return e;
}

// A conducting fibre (10 times the matrix) and an insulating one (a tenth). The fibre's boundary
// is the particles' staircase, so the lattice converges to the continuum at first order in d / R_f:
// at 48 sites per edge (R_f = 14 d, 110k particles) the axial value is within 3 % and the
// transverse within 4 % (measured 0.8 and 2.7 % for the conducting fibre, 2.5 and 3.6 % for the
// insulating one), and from 16 sites (R_f = 5 d) the transverse difference falls at least twofold
// (measured 5.6 and 3.7 times: first order would be 3).
TEST(CompositeConductivity, RuleOfMixturesAlongAndRayleighAcross) {
  for (double contrast : {10.0, 0.1}) {
    const Errors coarse = mixing_errors(16, contrast), fine = mixing_errors(48, contrast);
    EXPECT_LT(std::abs(fine.axial), 0.03) << "contrast " << contrast;
    EXPECT_LT(fine.transverse, 0.04) << "contrast " << contrast;
    EXPECT_LT(fine.transverse, 0.5 * coarse.transverse) << "contrast " << contrast;
  }
}

}  // namespace
}  // namespace cobeam
