#include "cobeam/calibrate/tensile_test.hpp"

#include <cmath>
#include <numeric>

#include "cobeam/core/error.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"

namespace cobeam {
namespace {

double residual_measure(const Model& m) {
  double max_force = 0, bond_force = 0;
  for (const Vec3& f : m.particles.force) max_force = std::max(max_force, f.norm());
  std::size_t intact = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    if (m.bonds.broken[k]) continue;
    bond_force += m.bonds.force_on_i[k].norm();
    ++intact;
  }
  bond_force /= static_cast<double>(std::max<std::size_t>(intact, 1));
  return bond_force > 0 ? max_force / bond_force : 0.0;
}

std::array<FaceSettings, 6> tensile_faces(int axis, PiecewiseLinear displacement) {
  std::array<FaceSettings, 6> faces;
  for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
  FaceSettings& loaded = faces[static_cast<std::size_t>(2 * axis + 1)];
  loaded.kind = FaceKind::prescribed_displacement;
  loaded.displacement = std::move(displacement);
  return faces;
}

void fill_moduli(const Model& m, const Constraints& constraints, const FaceLayers& layers, int axis, TensileResult& r) {
  const FaceMeasures fm = measure_faces(m.particles, layers);
  const Vec3 size = m.box.size();
  const double area = size[(axis + 1) % 3] * size[(axis + 2) % 3];
  r.strain = fm.strain;
  r.stress = constraints.reactions()[static_cast<std::size_t>(2 * axis + 1)][axis] / area;
  r.youngs_modulus = r.stress / fm.strain[axis];
  r.poisson_ratio = -(fm.strain[(axis + 1) % 3] + fm.strain[(axis + 2) % 3]) / (2.0 * fm.strain[axis]);
}

// The same boundary conditions, solved directly at the full displacement (the problem is static,
// so there is no ramp).
TensileResult static_tensile_test(Model& m, int axis, const FaceLayers& layers, double gauge, const TensileOptions& o) {
  Constraints constraints(tensile_faces(axis, PiecewiseLinear::constant(o.strain * gauge)), layers, m.particles.size());
  StaticOptions so = o.static_solver;
  so.residual_tolerance = o.residual_tolerance;
  const StaticResult s = solve_static(m, constraints, 0.0, so);
  constraints.record_reactions(m.particles);
  TensileResult r;
  r.axis = axis;
  r.residual = s.residual;
  r.newton_iterations = s.newton_iterations;
  r.linear_iterations = s.linear_iterations;
  r.converged = s.converged;
  fill_moduli(m, constraints, layers, axis, r);
  return r;
}

}  // namespace

TensileResult tensile_test(const Model& original, int axis, const TensileOptions& o) {
  COBEAM_VERIFY(axis >= 0 && axis < 3, "axis " << axis);
  Model m = original;
  const Particles& p = m.particles;
  const double mean_radius = p.mean_radius();
  const FaceLayers layers = find_face_layers(p, m.box, 2.0 * mean_radius);
  const FaceMeasures initial = measure_faces(p, layers);
  const double gauge = initial.gauge_length[axis];
  COBEAM_VERIFY(gauge > 0, "no gauge length along axis " << axis);

  if (o.solver == SolverKind::static_equilibrium) return static_tensile_test(m, axis, layers, gauge, o);

  const TimeStepEstimate est = estimate_critical_time_step(m);
  const double dt = o.safety_factor * est.critical;
  // A lattice wave crosses about one particle spacing per (dt / safety) (1-D chain: c dt = a s),
  // so a transit of the loaded length takes about (gauge / 2R) / safety steps.
  const double transit_steps = gauge / (2.0 * mean_radius) / o.safety_factor;
  const double ramp_time = o.ramp_transits * transit_steps * dt;

  Constraints constraints(tensile_faces(axis, PiecewiseLinear({0.0, ramp_time}, {0.0, o.strain * gauge})), layers,
                          p.size());
  VerletIntegrator integrator(m, constraints, o.damping, PiecewiseLinear::constant(0.0), dt);
  integrator.initialise();

  TensileResult r;
  r.axis = axis;
  const auto ramp_steps = static_cast<std::int64_t>(std::ceil(ramp_time / dt));
  for (std::int64_t step = 1; step <= o.max_steps; ++step) {
    const bool check = step > ramp_steps && step % o.check_every == 0;
    integrator.step(check || step == o.max_steps);
    r.steps = step;
    if (check) {
      r.residual = residual_measure(m);
      if (r.residual < o.residual_tolerance) {
        r.converged = true;
        break;
      }
    }
  }
  fill_moduli(m, constraints, layers, axis, r);
  const double elastic = integrator.elastic_energy();
  r.kinetic_to_elastic = elastic > 0 ? integrator.kinetic_energy() / elastic : 0.0;
  return r;
}

}  // namespace cobeam
