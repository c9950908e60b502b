#include "cobeam/io/summary_json.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/model/box.hpp"

namespace cobeam::io {
using json = nlohmann::json;

namespace {

json vec_json(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

json probe_json(const ProbeValue& v) {
  const Mat3& t = v.tensor;
  return {{"radius", v.radius},
          {"particles", v.particles},
          {"trace", v.first_invariant},
          {"mean_stress", v.mean},
          {"von_mises", v.von_mises},
          {"trace_std", v.first_invariant_std},
          {"tensor",
           {{"xx", t(0, 0)}, {"yy", t(1, 1)}, {"zz", t(2, 2)}, {"yz", t(1, 2)}, {"xz", t(0, 2)}, {"xy", t(0, 1)}}}};
}

json analytic_json(const AnalyticReferences& a) {
  return {{"contrast", a.contrast},
          {"matrix_cte", a.matrix_cte},
          {"inclusion_fraction", a.inclusion_fraction},
          {"cca_axial", a.cca_axial},
          {"cca_transverse", a.cca_transverse},
          {"ud_axial_lower", a.ud_axial_lower},
          {"ud_axial_upper", a.ud_axial_upper},
          {"ud_transverse_lower", a.ud_transverse_lower},
          {"ud_transverse_upper", a.ud_transverse_upper},
          {"hs_lower", a.hs_lower},
          {"hs_upper", a.hs_upper},
          {"schapery_axial", a.schapery_axial},
          {"schapery_transverse", a.schapery_transverse}};
}

json phases_json(const std::vector<PhaseResult>& phases) {
  json j;
  for (std::size_t ph = 0; ph < phases.size(); ++ph) {
    const PhaseResult& p = phases[ph];
    j[p.name] = {{"index", ph},
                 {"particles", p.particles},
                 {"volume_fraction", p.volume_fraction},
                 {"geometric_volume_fraction", p.geometric_volume_fraction},
                 {"geometric_fraction_exact", p.geometric_fraction_exact}};
  }
  return j;
}

json energy_json(const EnergyResult& e) {
  const EnergyLedger& l = e.ledger;
  return {{"initial", e.initial},
          {"thermal_work", l.thermal_work},
          {"elastic", e.elastic},
          {"kinetic", e.kinetic},
          {"damping_dissipation", l.damping_dissipation},
          {"interface_dissipation", l.interface_dissipation},
          {"breakage_energy", l.breakage_energy},
          {"removal_energy", l.removal_energy},
          {"balance_error", e.balance_error},
          {"balance_error_relative", e.balance_error_relative}};
}

json interface_json(const InterfaceSetupReport& r) {
  return {{"springs", r.springs},
          {"interface_area", r.interface_area},
          {"tributary_area", r.area_source},
          {"mean_area", r.mean_area},
          {"mean_stiffness", r.mean_stiffness},
          {"mean_critical_opening", r.mean_critical_opening},
          {"mean_peak_force", r.mean_peak_force},
          {"total_fracture_work", r.total_fracture_work}};
}

json damage_json(const DamageResult& d) {
  const DamageCounts& c = d.counts;
  const json crack = crack_record(d);
  const double first = d.cracks.first_removal_interface_distance;
  json j = {{"removed_particles", c.removed_particles},
            {"orphan_particles", c.orphan_particles},
            {"removed_mass_fraction", c.removed_mass_fraction},
            {"first_removal_interface_distance", std::isnan(first) ? json(nullptr) : json(first)},
            {"radial_branches", d.cracks.branches.size()},
            {"broken_bonds", c.broken_bonds},
            {"interface_springs_total", c.springs_total},
            {"interface_springs_damaged", c.springs_damaged},
            {"interface_springs_broken", c.springs_broken},
            {"full_debond_delta_T", optional_json(d.full_debond_delta_t)},
            {"full_debond_step", optional_json(d.full_debond_step)},
            {"separation_delta_T", optional_json(d.separation_delta_t)},
            {"separation_step", optional_json(d.separation_step)},
            {"first_removal_delta_T", optional_json(d.first_removal_delta_t)},
            {"first_matrix_failure_delta_T", optional_json(d.first_matrix_failure_delta_t)},
            {"first_spring_damage_delta_T", optional_json(d.first_spring_damage_delta_t)},
            {"crack_analysis", crack},
            {"files", d.files}};
  if (d.interface) j["interface"] = interface_json(*d.interface);
  for (const auto& [fraction, t] : d.debond_delta_t)
    j["debond_delta_T"][fmt::format("{:g}", fraction)] = optional_json(t);
  return j;
}

json static_json(const StaticRun& s) {
  json j;
  for (const StaticIncrement& inc : s.increments) {
    const StaticResult& r = inc.solve;
    j["increments"].push_back({{"time", inc.time},
                               {"temperature_change", inc.temperature_change},
                               {"newton_iterations", r.newton_iterations},
                               {"linear_iterations", r.linear_iterations},
                               {"residual", r.residual},
                               {"moment_residual", r.moment_residual},
                               {"linear_residual", r.linear_residual},
                               {"rigid_modes", r.rigid_modes},
                               {"setup_seconds", r.setup_seconds},
                               {"solve_seconds", r.solve_seconds},
                               {"matrix_bytes", r.matrix_bytes},
                               {"preconditioner_bytes", r.preconditioner_bytes}});
    if (inc.cell_solves > 0) {
      json& last = j["increments"].back();
      last["cell_solves"] = inc.cell_solves;
      last["cell_newton_iterations"] = inc.cell_newton_iterations;
      last["cell_linear_iterations"] = inc.cell_linear_iterations;
      last["cell_stress_residual"] = inc.cell_stress_residual;
    }
  }
  j["solver"] = "static";
  j["residual_tolerance"] = s.residual_tolerance;
  return j;
}

json cell_json(const CellResult& c) {
  std::string axes;
  for (int a = 0; a < 3; ++a)
    if (c.periodic[static_cast<std::size_t>(a)]) axes += static_cast<char>('x' + a);
  json stiffness = json::array();
  for (int a = 0; a < 3; ++a) stiffness.push_back({c.stiffness(a, 0), c.stiffness(a, 1), c.stiffness(a, 2)});
  return {{"periodic", axes},
          {"strain", vec_json(c.strain)},
          {"mean_stress", vec_json(c.mean_stress)},
          {"stiffness", stiffness},
          {"setup_solves", c.setup_solves}};
}

// The explicit run's keys sit at the top level of summary.json.
void add_explicit(json& summary, const ExplicitRun& e, const RunResults& r) {
  summary["dt"] = e.dt;
  summary["dt_critical_estimate"] = e.estimate.critical;
  summary["dt_characteristic"] = e.estimate.characteristic;
  summary["dt_estimate_iterations"] = e.estimate.iterations;
  summary["planned_steps"] = e.planned_steps;
  summary["truncated"] = e.truncated;
  summary["steps"] = r.steps;
  // Time in the loop's parts (the loop's other seconds: the time-step estimate, set-up of the
  // integrator, the first frame).
  const double in_loop = e.step_seconds + e.series_seconds + e.frame_seconds;
  const double output_fraction = in_loop > 0 ? (e.series_seconds + e.frame_seconds) / in_loop : 0.0;
  summary["loop_timing"] = {{"step_seconds", e.step_seconds},
                            {"series_seconds", e.series_seconds},
                            {"frame_seconds", e.frame_seconds},
                            {"output_fraction", output_fraction}};
  const double steps = static_cast<double>(r.steps);
  summary["steps_per_second"] = r.loop_seconds > 0 ? steps / r.loop_seconds : 0.0;
  summary["bond_steps_per_second"] =
      r.loop_seconds > 0 ? steps * static_cast<double>(r.model.bonds) / r.loop_seconds : 0.0;
}

void add_model(json& summary, const RunResults& r) {
  const ModelCounts& m = r.model;
  json layers;
  for (std::size_t f = 0; f < 6; ++f) layers[std::string(face_names[f])] = m.face_layers[f];
  summary["counts"] = {{"particles", m.particles},
                       {"bonds", m.bonds},
                       {"packing_particles", m.packing_particles},
                       {"dropped_unbonded", m.dropped_unbonded},
                       {"face_layers", layers}};
  summary["coordination"] = m.coordination;
  summary["packing_fraction"] = m.packing_fraction;
  summary["packing_hash"] = m.packing_hash;
  summary["box"] = {{"lo", {m.box.lo.x(), m.box.lo.y(), m.box.lo.z()}},
                    {"hi", {m.box.hi.x(), m.box.hi.y(), m.box.hi.z()}}};
  summary["mean_radius"] = m.mean_radius;
  summary["gap_tolerance"] = m.gap_tolerance;
  summary["face_layer_thickness"] = m.face_layer_thickness;
  summary["packing_fraction_layers"] = {{"surface", m.packing_fraction_layers.surface},
                                        {"bulk", m.packing_fraction_layers.bulk},
                                        {"depth", m.packing_fraction_layers.depth}};
  const MemoryFootprint& used = r.memory;
  summary["memory"] = {
      {"model_bytes", used.total()},
      {"particles_bytes", used.particles},
      {"bonds_bytes", used.bonds},
      {"incidence_bytes", used.incidence},
      {"springs_bytes", used.springs},
      {"model_bytes_per_particle", static_cast<double>(used.total()) / static_cast<double>(m.particles)},
      {"model_bytes_per_bond",
       static_cast<double>(used.total()) / static_cast<double>(std::max<std::size_t>(m.bonds, 1))},
      {"rss_before_loop_bytes", r.rss_before_loop_bytes},
      {"peak_rss_bytes", r.peak_rss_bytes}};
}

json final_json(const FinalState& f) {
  json j;
  j["temperature_change"] = f.temperature_change;
  j["kinetic_energy"] = f.kinetic_energy;
  j["elastic_energy"] = f.elastic_energy;
  for (std::size_t k = 0; k < 6; ++k) {
    j["face_displacement"][std::string(face_names[k])] = f.face_displacement[k];
    j["reaction"][std::string(face_names[k])] = f.reaction[k];
  }
  return j;
}

json materials_json(const std::vector<Material>& materials) {
  json j;
  for (const Material& m : materials) {
    json e = {{"youngs_modulus_micro", m.youngs_modulus_micro},
              {"radius_ratio", m.radius_ratio},
              {"poisson_ratio_micro", m.poisson_ratio_micro},
              {"cte", m.cte},
              {"density", m.density}};
    if (m.youngs_modulus) e["youngs_modulus"] = *m.youngs_modulus;
    if (m.poisson_ratio) e["poisson_ratio"] = *m.poisson_ratio;
    if (m.conductivity_micro) e["conductivity_micro"] = *m.conductivity_micro;
    if (m.conductivity) e["conductivity"] = *m.conductivity;
    if (m.specific_heat) e["specific_heat"] = *m.specific_heat;
    j[m.name] = e;
  }
  return j;
}

json mixing_json(const MixingRules& m) {
  const char* stiffness = m.stiffness == StiffnessMixing::harmonic     ? "harmonic"
                          : m.stiffness == StiffnessMixing::arithmetic ? "arithmetic"
                          : m.stiffness == StiffnessMixing::matrix     ? "matrix"
                          : m.stiffness == StiffnessMixing::rigidity   ? "rigidity"
                                                                       : "geometric";
  const char* cte = m.cte == CteMixing::series       ? "series"
                    : m.cte == CteMixing::arithmetic ? "arithmetic"
                    : m.cte == CteMixing::matrix     ? "matrix"
                                                     : "geometric";
  return {{"stiffness", stiffness}, {"cte", cte}};
}

}  // namespace

json crack_record(const DamageResult& d) {
  json crack = crack_analysis_json(d.cracks, d.crack_options);
  crack["interface_radius"] = d.cracks.axis.radius;
  crack["axis_from_inclusion"] = d.axis_from_inclusion;
  return crack;
}

json summary_json(const RunResults& r) {
  json summary;
  summary["version"] = COBEAM_VERSION;
  summary["git_commit"] = COBEAM_GIT_COMMIT;
  summary["cte"] = vec_json(r.cte);
  summary["cte_relative_to_bond"] = vec_json(r.cte / r.matrix_cte);
  if (r.fibre) {
    summary["axial_axis"] = std::string(1, "xyz"[r.fibre->axis]);
    summary["cte_axial"] = r.fibre->axial;
    summary["cte_transverse"] = r.fibre->transverse;
    summary["cte_axial_relative"] = r.fibre->axial_relative;
    summary["cte_transverse_relative"] = r.fibre->transverse_relative;
    if (r.fibre->analytic) summary["analytic"] = analytic_json(*r.fibre->analytic);
  }
  summary["phases"] = phases_json(r.phases);
  if (r.energy) summary["energy"] = energy_json(*r.energy);
  if (r.damage) summary["damage"] = damage_json(*r.damage);
  summary["stress_volume"] = r.stress_volume == StressVolume::sample ? "sample" : "layered";
  for (const ProbeResult& p : r.probes) {
    json j = probe_json(p.value);
    j["position"] = {p.position.x(), p.position.y(), p.position.z()};
    j["radius_diameters"] = p.radius_diameters;
    for (const auto& [radius, value] : p.at_radius) j["at_radius"][fmt::format("{:g}", radius)] = probe_json(value);
    summary["probes"][p.name] = j;
  }
  if (r.slice)
    summary["slice"] = {{"normal", std::string(1, "xyz"[r.slice->axis])},
                        {"position", r.slice->position},
                        {"thickness", r.slice->thickness},
                        {"folder", "slices"}};
  add_model(summary, r);
  summary["gauge_length"] = vec_json(r.gauge_length);
  if (r.static_run) {
    summary["solver"] = "static";
    summary["static"] = static_json(*r.static_run);
    summary["increments"] = r.steps;
  }
  if (r.cell) summary["periodic_cell"] = cell_json(*r.cell);
  if (r.fibre_array) {
    const FibreArray& a = *r.fibre_array;
    json centres = json::array();
    for (const Vec3& c : a.centre) centres.push_back({c.x(), c.y(), c.z()});
    summary["fibre_array"] = {{"axis", std::string(1, static_cast<char>('x' + a.axis))},
                              {"radius", a.radius},
                              {"count", a.centre.size()},
                              {"smallest_gap", a.smallest_gap},
                              {"acceptance", a.acceptance},
                              {"centres", centres}};
  }
  if (r.explicit_run) {
    summary["solver"] = "explicit";
    add_explicit(summary, *r.explicit_run, r);
  }
  summary["simulated_time"] = r.simulated_time;
  summary["threads"] = r.threads;
  summary["wall_seconds"] = r.wall_seconds;
  summary["loop_seconds"] = r.loop_seconds;
  summary["final"] = final_json(r.final_state);
  summary["materials"] = materials_json(r.materials);
  summary["mixing"] = mixing_json(r.mixing);
  if (!r.calibration.is_null()) summary["calibration"] = r.calibration;
  summary["case"] = r.resolved_case;
  return summary;
}

void write_summary(const std::filesystem::path& path, const RunResults& results) {
  write_json_atomically(path, summary_json(results));
}

}  // namespace cobeam::io
