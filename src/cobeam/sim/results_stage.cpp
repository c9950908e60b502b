#include "cobeam/sim/results_stage.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/analytic/effective_properties.hpp"
#include "cobeam/measure/probes.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/packing/packing_source.hpp"

namespace cobeam {
namespace {

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// The axis shared by every cylinder inclusion when all are parallel to one box axis, else -1.
int fibre_axis(const std::vector<Inclusion>& inclusions) {
  int axis = -1;
  for (const Inclusion& inc : inclusions) {
    if (inc.shape.kind != ShapeKind::cylinder) continue;
    const int a = inc.shape.aligned_axis();
    if (a < 0 || (axis >= 0 && a != axis)) return -1;
    axis = a;
  }
  return axis;
}

// Closed-form references for a two-phase composite whose cylinders share one box axis, when both
// materials state their macroscopic E and nu (docs/theory/composite_analytic.md). Uses the
// geometric fibre fraction.
std::optional<AnalyticReferences> analytic_references(const RunSettings& s, const std::vector<PhaseResult>& phases) {
  if (s.materials.size() != 2) return std::nullopt;
  const Material& m = s.materials[0];
  const Material& f = s.materials[1];
  if (!m.youngs_modulus || !m.poisson_ratio || !f.youngs_modulus || !f.poisson_ratio) return std::nullopt;
  const analytic::Phase matrix{*m.youngs_modulus, *m.poisson_ratio, m.cte};
  const analytic::Phase fibre{*f.youngs_modulus, *f.poisson_ratio, f.cte};
  const double fraction = phases[1].geometric_volume_fraction;
  const analytic::UdCteResult ud = analytic::ud_composite_cte(matrix, fibre, fraction);
  const analytic::Bounds hs = analytic::hashin_shtrikman_cte_bounds(matrix, fibre, fraction);
  return AnalyticReferences{.contrast = f.cte / m.cte,
                            .matrix_cte = m.cte,
                            .inclusion_fraction = fraction,
                            .cca_axial = ud.axial,
                            .cca_transverse = ud.transverse,
                            .ud_axial_lower = ud.axial_bounds.lower,
                            .ud_axial_upper = ud.axial_bounds.upper,
                            .ud_transverse_lower = ud.transverse_bounds.lower,
                            .ud_transverse_upper = ud.transverse_bounds.upper,
                            .hs_lower = hs.lower,
                            .hs_upper = hs.upper,
                            .schapery_axial = ud.schapery.axial,
                            .schapery_transverse = ud.schapery.transverse};
}

std::optional<FibreCte> fibre_cte(const RunSettings& s, const Vec3& cte, const std::vector<PhaseResult>& phases) {
  const int axial = fibre_axis(s.inclusions);
  if (axial < 0) return std::nullopt;
  FibreCte f;
  f.axis = axial;
  f.axial = cte[axial];
  f.transverse = 0.5 * (cte[(axial + 1) % 3] + cte[(axial + 2) % 3]);
  const double matrix = s.materials.front().cte;
  f.axial_relative = f.axial / matrix;
  f.transverse_relative = f.transverse / matrix;
  f.analytic = analytic_references(s, phases);
  return f;
}

std::vector<ProbeResult> probe_results(const RunSettings& s, const Model& model) {
  std::vector<ProbeResult> probes;
  if (s.probes.empty()) return probes;
  const ParticleStress stress = zhou_particle_stress(model, s.stress_volume);
  const double diameter = 2.0 * model.particles.mean_radius();
  for (const ProbeSettings& probe : s.probes) {
    ProbeResult r{probe.name,
                  probe.position,
                  probe.radius_diameters,
                  probe_stress(model.particles, stress, probe.position, probe.radius_diameters * diameter),
                  {}};
    for (double radius : {2.0, 3.0, 5.0})
      r.at_radius.emplace_back(radius, probe_stress(model.particles, stress, probe.position, radius * diameter));
    probes.push_back(r);
  }
  return probes;
}

ModelCounts model_counts(const RunModel& built, const RunBoundary& boundary) {
  ModelCounts c;
  c.particles = built.model.particles.size();
  c.bonds = built.stats.bonds;
  c.packing_particles = built.packing.size();
  c.dropped_unbonded = built.model.dropped_unbonded;
  for (std::size_t f = 0; f < 6; ++f) c.face_layers[f] = boundary.layers.members[f].size();
  c.coordination = built.stats.coordination;
  c.packing_fraction = built.model.packing_fraction;
  c.packing_hash = packing_hash(built.packing);
  c.box = built.packing.box;
  c.mean_radius = built.packing.mean_radius();
  c.gap_tolerance = built.build.gap_tolerance;
  c.face_layer_thickness = boundary.thickness;
  c.packing_fraction_layers = layered_packing_fraction(built.model);
  return c;
}

}  // namespace

RunResults collect_results(const RunSettings& s, const RunModel& built, const RunBoundary& boundary, SolveOutcome&& o) {
  RunResults r;
  r.cte = o.cte;
  r.matrix_cte = s.materials.front().cte;
  r.phases = built.phases;
  r.fibre = fibre_cte(s, o.cte, r.phases);
  r.energy = o.energy;
  r.damage = std::move(o.damage);
  if (r.damage) r.damage->interface = built.interface;
  r.stress_volume = s.stress_volume;
  r.probes = probe_results(s, built.model);
  r.model = model_counts(built, boundary);
  r.gauge_length = o.faces.gauge_length;
  r.static_run = std::move(o.static_run);
  r.explicit_run = std::move(o.explicit_run);
  r.cell = o.cell;
  r.fibre_array = s.fibre_array;
  r.steps = o.steps;
  r.simulated_time = o.time;
  r.threads = thread_count();
  r.loop_seconds = o.loop_seconds;
  // The model's arrays as the run left them: the buffers that only some evaluations fill (the
  // energies, the bond observations of a damage run) exist by now, unlike at the set-up's line.
  r.memory = memory_footprint(built.model);
  r.peak_rss_bytes = peak_rss_bytes();
  FinalState& f = r.final_state;
  f.temperature_change = o.temperature_change;
  f.kinetic_energy = o.kinetic;
  f.elastic_energy = o.elastic;
  for (int k = 0; k < 6; ++k) {
    const auto fk = static_cast<std::size_t>(k);
    f.face_displacement[fk] = o.faces.mean_displacement[fk];
    f.reaction[fk] = boundary.constraints.reactions()[fk][face_axis(k)];
  }
  r.materials = s.materials;
  r.mixing = s.mixing;
  return r;
}

}  // namespace cobeam
