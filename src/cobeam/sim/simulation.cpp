#include "cobeam/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>
#include <optional>
#include <utility>

#include <fmt/format.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/analytic/effective_properties.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/damage/crack_analysis.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/damage/interface_setup.hpp"
#include "cobeam/damage/spring_report.hpp"
#include "cobeam/io/atomic_file.hpp"
#include "cobeam/io/csv_writer.hpp"
#include "cobeam/io/vtu_writer.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/measure/probes.hpp"
#include "cobeam/measure/slice.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/memory_footprint.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "cobeam/thermal/uniform_history.hpp"

namespace cobeam {
namespace fs = std::filesystem;
namespace {

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

std::vector<std::string> series_header(bool energy_ledger, bool damage) {
  std::vector<std::string> h{"step", "time_s", "temperature_change_K"};
  for (auto f : face_names) h.push_back(fmt::format("displacement_{}_m", f));
  for (auto f : face_names) h.push_back(fmt::format("reaction_{}_N", f));
  for (auto a : {"x", "y", "z"}) h.push_back(fmt::format("cte_{}_per_K", a));
  h.insert(h.end(), {"kinetic_energy_J", "elastic_energy_J"});
  if (energy_ledger)
    h.insert(h.end(), {"thermal_work_J", "damping_dissipation_J", "interface_dissipation_J", "breakage_energy_J",
                       "removal_energy_J", "energy_balance_error_J"});
  if (damage)
    h.insert(h.end(), {"removed_particles", "orphan_particles", "removed_mass_fraction", "broken_bonds",
                       "interface_springs_damaged", "interface_springs_broken"});
  return h;
}

// Largest damage D of the interface springs at each particle (0 without springs), for the VTU frames.
std::vector<double> particle_interface_damage(const Model& m) {
  std::vector<double> d(m.particles.size(), 0.0);
  for (std::size_t q = 0; q < m.springs.size(); ++q) {
    const std::uint32_t k = m.springs.bond[q];
    const double value = m.bonds.broken[k] ? 1.0 : m.springs.state[q].damage;
    d[m.bonds.i[k]] = std::max(d[m.bonds.i[k]], value);
    d[m.bonds.j[k]] = std::max(d[m.bonds.j[k]], value);
  }
  return d;
}

// The axis of the first cylinder inclusion, or (without one) the box's x axis through its centre
// with radius 0, about which the crack analysis measures.
CylinderAxis crack_axis(const std::vector<Inclusion>& inclusions, const Box& box, bool& from_inclusion) {
  for (const Inclusion& inc : inclusions)
    if (inc.shape.kind == ShapeKind::cylinder) {
      from_inclusion = true;
      return {inc.shape.centre, inc.shape.axis.normalized(), inc.shape.radius};
    }
  from_inclusion = false;
  return {0.5 * (box.lo + box.hi), Vec3::UnitX(), 0.0};
}

class FrameWriter {
 public:
  FrameWriter(const fs::path& out, std::optional<SliceSettings> slice, StressVolume volume)
      : dir_(out / "vtu"),
        slice_dir_(out / "slices"),
        series_((out / "particles.pvd").string()),
        slice_(slice),
        volume_(volume) {
    fs::create_directories(dir_);
    if (slice_) fs::create_directories(slice_dir_);
  }
  void write(const Model& m, std::int64_t step, double time, double temperature_change) {
    const Particles& p = m.particles;
    displacement_.resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) displacement_[k] = p.position[k] - p.initial_position[k];
    const ParticleStress stress = zhou_particle_stress(m, volume_);
    interface_damage_ = particle_interface_damage(m);
    if (slice_)
      write_slice_csv(slice_dir_ / fmt::format("slice_{:06d}.csv", frames_), *slice_, p, stress,
                      {step, time, temperature_change});
    const std::string name = fmt::format("particles_{:06d}.vtu", frames_++);
    io::write_particles_vtu(
        (dir_ / name).string(), p.position,
        {io::PointField::vector("displacement", displacement_), io::PointField::vector("velocity", p.velocity),
         io::PointField::vector("angular_velocity", p.angular_velocity), io::PointField::vector("net_force", p.force),
         io::PointField::tensor("stress", stress.tensor), io::PointField::scalar("stress_mean", stress.mean),
         io::PointField::scalar("stress_first_invariant", stress.first_invariant),
         io::PointField::scalar("stress_von_mises", stress.von_mises), io::PointField::scalar("radius", p.radius),
         io::PointField::uint8("phase", p.phase), io::PointField::uint8("alive", p.alive),
         io::PointField::scalar("interface_damage", interface_damage_)});
    series_.add_frame(time, "vtu/" + name);
    last_step_ = step;
  }
  std::int64_t last_step() const { return last_step_; }

 private:
  fs::path dir_, slice_dir_;
  io::PvdSeries series_;
  std::optional<SliceSettings> slice_;
  StressVolume volume_;
  std::vector<Vec3> displacement_;
  std::vector<double> interface_damage_;
  int frames_ = 0;
  std::int64_t last_step_ = -1;
};

nlohmann::json vec_json(const Vec3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

// The time at which every load table (temperature, prescribed displacements) has reached its final,
// held value: where a static run evaluates its loads by default.
double final_load_time(const RunSettings& s) {
  double end = s.temperature_change.end_time();
  for (const FaceSettings& f : s.faces)
    if (f.kind == FaceKind::prescribed_displacement) end = std::max(end, f.displacement.end_time());
  return end;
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

// Per phase: particle count, volume fraction by particle volume (of the bonded model), and the
// geometric fraction of its inclusion shapes in the box (the matrix: one minus the others).
nlohmann::json phase_report(const Model& model, const RunSettings& s) {
  const Particles& p = model.particles;
  std::vector<double> volume(s.materials.size(), 0.0);
  std::vector<std::size_t> count(s.materials.size(), 0);
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = std::pow(p.radius[i], 3);
    volume[p.phase[i]] += v;
    ++count[p.phase[i]];
    total += v;
  }
  std::vector<double> geometric(s.materials.size(), 0.0);
  bool exact = true;
  for (const Inclusion& inc : s.inclusions) {
    const GeometricFraction g = geometric_volume_fraction(inc.shape, model.box);
    geometric[inc.phase] += g.value;
    exact = exact && g.exact;
  }
  geometric[0] = 1.0 - std::accumulate(geometric.begin() + 1, geometric.end(), 0.0);
  nlohmann::json j;
  for (std::size_t ph = 0; ph < s.materials.size(); ++ph) {
    j[s.materials[ph].name] = {{"index", ph},
                               {"particles", count[ph]},
                               {"volume_fraction", total > 0 ? volume[ph] / total : 0.0},
                               {"geometric_volume_fraction", geometric[ph]},
                               {"geometric_fraction_exact", exact}};
    log::info("phase {} ({}): {} particles, volume fraction {:.4f} by particle volume, {:.4f} geometric", ph,
              s.materials[ph].name, count[ph], total > 0 ? volume[ph] / total : 0.0, geometric[ph]);
    if (ph > 0 && count[ph] == 0)
      log::warn("phase {} has no particle: its inclusions are smaller than the particles or outside the box",
                s.materials[ph].name);
  }
  return j;
}

// Closed-form references for a two-phase composite whose cylinders share one box axis, when both
// materials state their macroscopic E and nu (docs/theory/composite_analytic.md). Uses the
// geometric fibre fraction.
nlohmann::json analytic_references(const RunSettings& s, const nlohmann::json& phases) {
  if (s.materials.size() != 2) return nullptr;
  const Material& m = s.materials[0];
  const Material& f = s.materials[1];
  if (!m.youngs_modulus || !m.poisson_ratio || !f.youngs_modulus || !f.poisson_ratio) return nullptr;
  const analytic::Phase matrix{*m.youngs_modulus, *m.poisson_ratio, m.cte};
  const analytic::Phase fibre{*f.youngs_modulus, *f.poisson_ratio, f.cte};
  const double fraction = phases[f.name]["geometric_volume_fraction"].get<double>();
  const analytic::UdCteResult ud = analytic::ud_composite_cte(matrix, fibre, fraction);
  const analytic::Bounds hs = analytic::hashin_shtrikman_cte_bounds(matrix, fibre, fraction);
  return {{"contrast", f.cte / m.cte},
          {"matrix_cte", m.cte},
          {"inclusion_fraction", fraction},
          {"cca_axial", ud.axial},
          {"cca_transverse", ud.transverse},
          {"ud_axial_lower", ud.axial_bounds.lower},
          {"ud_axial_upper", ud.axial_bounds.upper},
          {"ud_transverse_lower", ud.transverse_bounds.lower},
          {"ud_transverse_upper", ud.transverse_bounds.upper},
          {"hs_lower", hs.lower},
          {"hs_upper", hs.upper},
          {"schapery_axial", ud.schapery.axial},
          {"schapery_transverse", ud.schapery.transverse}};
}

nlohmann::json probe_json(const ProbeValue& v) {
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

}  // namespace

RunOutput run_simulation(const RunSettings& s, const std::string& out_dir, const nlohmann::json& resolved_case,
                         const nlohmann::json& calibration) {
  const auto wall_start = std::chrono::steady_clock::now();
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create output folder '{}': {}", out_dir, ec.message()));
  // A previous result in this folder would look like this run's: remove it (and its frames) first.
  fs::remove(out / "summary.json");
  fs::remove(out / "particles.pvd");
  fs::remove(out / "damage" / "removals.csv");
  fs::remove(out / "damage" / "crack_analysis.json");
  fs::remove(out / "damage" / "interface_springs.csv");
  for (const auto& [folder, prefix] : {std::pair{"vtu", "particles_"}, std::pair{"slices", "slice_"}})
    if (fs::is_directory(out / folder))
      for (const auto& entry : fs::directory_iterator(out / folder))
        if (entry.path().filename().string().starts_with(prefix)) fs::remove(entry.path());

  // Model.
  const Packing packing = make_packing(s.packing);
  ModelBuildOptions build =
      model_build_options(packing, s.bonding, s.correct_density_for_packing_fraction, s.density_scale);
  build.mixing = s.mixing;
  Model model = build_model(packing, s.materials, assign_phases(packing, s.inclusions), build);
  const nlohmann::json phases = phase_report(model, s);
  const BondingStats stats = bonding_stats(model);
  log::info("packing: {} particles in [{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}] m, packing fraction {:.4f}",
            packing.size(), packing.box.lo.x(), packing.box.hi.x(), packing.box.lo.y(), packing.box.hi.y(),
            packing.box.lo.z(), packing.box.hi.z(), model.packing_fraction);
  log::info("bonds: {} (gap tolerance {:.3g} m), mean coordination {:.3f}", stats.bonds, build.gap_tolerance,
            stats.coordination);
  if (model.dropped_unbonded > 0)
    log::warn("{} packing particles have no bond within the gap tolerance and are left out", model.dropped_unbonded);
  if (stats.bonds == 0) throw UserError("no bonds were created: increase bonding.gap_tolerance");
  nlohmann::json interface_json;
  if (s.damage.interface.enabled) {
    const InterfaceSetupReport r = make_interface_springs(model, s.damage.interface, s.inclusions);
    interface_json = {{"springs", r.springs},
                      {"interface_area", r.interface_area},
                      {"tributary_area", r.area_source},
                      {"mean_area", r.mean_area},
                      {"mean_stiffness", r.mean_stiffness},
                      {"mean_critical_opening", r.mean_critical_opening},
                      {"mean_peak_force", r.mean_peak_force},
                      {"total_fracture_work", r.total_fracture_work}};
    if (r.springs == 0)
      log::warn("damage.interface: no bond joins two phases, so there is no interface spring");
    else
      log::info(
          "interface: {} DDZM springs, mean K0 {:.4g} N/m, mean u_c {:.4g} m (peak force {:.4g} N), A_s {:.4g} m^2 "
          "({}), work to break them all {:.4g} J",
          r.springs, r.mean_stiffness, r.mean_critical_opening, r.mean_peak_force, r.mean_area, r.area_source,
          r.total_fracture_work);
  }

  // Boundary conditions.
  const double thickness = s.layer_thickness.value_or(2.0 * model.particles.mean_radius());
  const FaceLayers layers = find_face_layers(model.particles, model.box, thickness);
  Constraints constraints(s.faces, layers, model.particles.size());
  nlohmann::json layer_json;
  for (int f = 0; f < 6; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    layer_json[std::string(face_names[fi])] = layers.members[fi].size();
    if (layers.members[fi].empty())
      log::warn("face layer {} is empty (thickness {:g} m): its measurements are meaningless", face_names[fi],
                thickness);
  }
  log::info("face layers (thickness {:.4g} m): {}", thickness, layer_json.dump());

  // Observers.
  const bool explicit_run = s.solver == SolverKind::explicit_dynamics;
  const bool with_damage = explicit_run && s.damage.any();
  const bool with_ledger = explicit_run && (with_damage || s.energy_balance);
  io::CsvWriter series((out / "series.csv").string(), series_header(with_ledger, with_damage));
  std::function<void(std::vector<double>&)> extra_columns;  // the explicit run's ledger and damage counts
  std::optional<SliceSettings> slice;
  if (s.slice.enabled) {
    const int a = s.slice.axis;
    slice = SliceSettings{true, a, s.slice.position.value_or(0.5 * (model.box.lo[a] + model.box.hi[a])),
                          s.slice.thickness.value_or(2.0 * model.particles.mean_radius())};
  }
  FrameWriter frames(out, slice, s.stress_volume);
  FaceMeasures faces{};
  Vec3 cte = Vec3::Zero();
  double kinetic = 0, elastic = 0, time = 0, temperature = 0;
  // Call with the bond loads of the current state in the particles (reactions recorded).
  auto observe = [&](std::int64_t step) {
    faces = measure_faces(model.particles, layers);
    cte = macro_cte(faces, temperature);
    std::vector<double> row{static_cast<double>(step), time, temperature};
    for (double u : faces.mean_displacement) row.push_back(u);
    for (int f = 0; f < 6; ++f) row.push_back(constraints.reactions()[static_cast<std::size_t>(f)][face_axis(f)]);
    for (int a = 0; a < 3; ++a) row.push_back(cte[a]);
    row.push_back(kinetic);
    row.push_back(elastic);
    if (extra_columns) extra_columns(row);
    series.row(row);
  };

  // The model's own arrays against the process's memory (the rest is set-up left-overs, the
  // packing, and output buffers to come).
  const MemoryFootprint footprint = memory_footprint(model);
  const std::size_t rss_before_loop = current_rss_bytes();
  log::info("memory: model {:.1f} MiB ({:.0f} B per particle, {:.0f} B per bond), process {:.1f} MiB now",
            static_cast<double>(footprint.total()) / 1048576.0,
            static_cast<double>(footprint.total()) / static_cast<double>(model.particles.size()),
            static_cast<double>(footprint.total()) / static_cast<double>(std::max<std::size_t>(stats.bonds, 1)),
            static_cast<double>(rss_before_loop) / 1048576.0);

  // Where the loop's time goes: steps, series rows (energies, face measures), VTU frames.
  double step_seconds = 0, series_seconds = 0, frame_seconds = 0;
  auto timed = [](double& total, auto&& work) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  nlohmann::json loading;  // solver-specific part of summary.json
  std::optional<DamageProcess> damage;
  EnergyLedger ledger;
  double initial_energy = 0;
  std::int64_t steps = 0;
  double loop_seconds = 0;
  const auto loop_start = std::chrono::steady_clock::now();
  if (s.solver == SolverKind::static_equilibrium) {
    // A sequence of equilibria at evenly spaced load times up to the end of the load tables.
    const double end = s.static_solver.load_time.value_or(final_load_time(s));
    const int increments = s.static_solver.increments;
    log::info("solver: static, {} increment{} up to the loads at t = {:g} s", increments, increments > 1 ? "s" : "",
              end);
    frames.write(model, 0, 0.0, s.temperature_change.value(0.0));
    temperature = s.temperature_change.value(0.0);
    observe(0);
    for (int k = 1; k <= increments; ++k) {
      time = end * k / increments;
      UniformHistory(s.temperature_change).apply(time, model.particles);
      temperature = model.particles.temperature.mean();
      const StaticResult r = solve_static(model, constraints, time, s.static_solver.options);
      compute_bond_loads(model.particles, model.bonds, {true});
      elastic = total_bond_energy(model.bonds);
      gather_bond_loads(model.bonds, model.incidence, model.particles);
      constraints.record_reactions(model.particles);
      observe(k);
      frames.write(model, k, time, temperature);
      log::info(
          "increment {}/{}: dT = {:g} K, {} Newton and {} CG iterations, residual {:.3g} (moments {:.3g}), "
          "{:.2f} s set-up, {:.2f} s solve",
          k, increments, temperature, r.newton_iterations, r.linear_iterations, r.residual, r.moment_residual,
          r.setup_seconds, r.solve_seconds);
      if (!r.converged)
        throw UserError(
            fmt::format("static solver: increment {} did not converge (residual {:.3g} > tolerance {:.3g} "
                        "after {} Newton iterations); raise static.max_newton_iterations or "
                        "static.max_linear_iterations, or check the constraints",
                        k, std::max(r.residual, r.moment_residual), s.static_solver.options.residual_tolerance,
                        r.newton_iterations));
      loading["increments"].push_back({{"time", time},
                                       {"temperature_change", temperature},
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
    }
    steps = increments;
    loading["solver"] = "static";
    loading["residual_tolerance"] = s.static_solver.options.residual_tolerance;
  } else {
    // Time step.
    const TimeStepEstimate est = estimate_critical_time_step(model, s.power_iterations);
    double dt = s.dt.value_or(s.safety_factor * est.critical);
    if (s.dt && *s.dt > est.critical && !s.allow_unstable_dt)
      throw UserError(
          fmt::format("dynamics.dt = {:g} s exceeds the critical time step estimate {:g} s "
                      "(2 / omega_max by power iteration); use a smaller dt, dt = \"auto\", "
                      "or set dynamics.allow_unstable_dt = true to accept the risk",
                      *s.dt, est.critical));
    const std::int64_t planned = s.steps > 0 ? s.steps : static_cast<std::int64_t>(std::ceil(s.duration / dt - 1e-9));
    const bool truncated = s.max_steps > 0 && s.max_steps < planned;
    steps = truncated ? s.max_steps : planned;
    if (truncated) log::warn("--max-steps {}: stopping after {} of the {} planned steps", s.max_steps, steps, planned);
    log::info("time step: {:.4g} s (critical estimate {:.4g} s, sqrt(m/k_n) {:.4g} s); {} steps, {:.4g} s simulated",
              dt, est.critical, est.characteristic, steps, static_cast<double>(steps) * dt);

    PiecewiseLinear temperature_table = s.temperature_change;
    if (s.temperature_ramp_per_step) {
      const RunSettings::StepRamp& r = *s.temperature_ramp_per_step;
      const double ramp_steps = std::abs(r.to) / r.per_step;
      temperature_table = PiecewiseLinear({0.0, ramp_steps * dt}, {0.0, r.to});
      log::info("temperature: ramp of {:g} K per step to {:g} K, reached after {:.0f} steps ({:.4g} s), then held",
                r.per_step, r.to, ramp_steps, ramp_steps * dt);
      if (static_cast<double>(steps) < ramp_steps)
        log::info("the run stops after {} steps, at dT = {:.4g} K", steps,
                  temperature_table.value(static_cast<double>(steps) * dt));
    }
    VerletIntegrator integrator(model, constraints, s.damping, temperature_table, dt);
    integrator.track_energy(with_ledger);
    if (with_damage) {
      damage.emplace(model, s.damage, s.stress_volume, integrator.ledger());
      integrator.observe_bond_virials(s.damage.removal.enabled);  // RDEF's particle stresses
      integrator.set_after_loads([&](std::int64_t step) {
        return damage->after_loads(step, integrator.time(), integrator.temperature_change());
      });
    }
    DamageCounts logged{};
    if (with_ledger || with_damage)
      extra_columns = [&](std::vector<double>& row) {
        if (with_ledger) {
          const EnergyLedger& l = integrator.ledger();
          row.insert(row.end(),
                     {l.thermal_work, l.damping_dissipation, l.interface_dissipation, l.breakage_energy,
                      l.removal_energy, initial_energy + l.thermal_work - (elastic + kinetic + l.dissipated())});
        }
        if (with_damage) {
          const DamageCounts c = damage->counts();
          row.insert(row.end(), {static_cast<double>(c.removed_particles), static_cast<double>(c.orphan_particles),
                                 c.removed_mass_fraction, static_cast<double>(c.broken_bonds),
                                 static_cast<double>(c.springs_damaged), static_cast<double>(c.springs_broken)});
          if (c.removed_particles != logged.removed_particles || c.broken_bonds != logged.broken_bonds ||
              c.springs_damaged != logged.springs_damaged || c.springs_broken != logged.springs_broken)
            log::info(
                "damage at step {:.0f}, dT = {:.5g} K: {} particles removed ({} orphans, mass fraction {:.3g}), "
                "{} bonds broken, interface springs {} damaged / {} broken of {}",
                row[0], temperature, c.removed_particles, c.orphan_particles, c.removed_mass_fraction, c.broken_bonds,
                c.springs_damaged, c.springs_broken, c.springs_total);
          logged = c;
        }
      };
    integrator.initialise();
    auto observe_dynamics = [&](std::int64_t step) {
      time = integrator.time();
      temperature = integrator.temperature_change();
      kinetic = integrator.kinetic_energy();
      elastic = integrator.elastic_energy();
      observe(step);
    };
    initial_energy = integrator.kinetic_energy() + integrator.elastic_energy();
    observe_dynamics(0);
    frames.write(model, 0, 0.0, integrator.temperature_change());
    Progress progress(steps, s.progress);
    for (std::int64_t step = 1; step <= steps; ++step) {
      const bool series_due = step % s.series_every == 0 || step == steps;
      const bool frame_due =
          ((s.vtu_every > 0 && step % s.vtu_every == 0) || step == steps) && frames.last_step() != step;
      // Between two unobserved steps the integrator may run the next first kick early (same bits).
      timed(step_seconds, [&] { integrator.step(series_due || frame_due); });
      if (series_due) timed(series_seconds, [&] { observe_dynamics(step); });
      if (frame_due)
        timed(frame_seconds, [&] { frames.write(model, step, integrator.time(), integrator.temperature_change()); });
      progress.update(step, integrator.time());
    }
    ledger = integrator.ledger();
    extra_columns = nullptr;
    loading = {{"solver", "explicit"},
               {"dt", dt},
               {"dt_critical_estimate", est.critical},
               {"dt_characteristic", est.characteristic},
               {"dt_estimate_iterations", est.iterations},
               {"planned_steps", planned},
               {"truncated", truncated}};
  }
  loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["version"] = COBEAM_VERSION;
  summary["git_commit"] = COBEAM_GIT_COMMIT;
  const Material& matrix = s.materials.front();
  summary["cte"] = vec_json(cte);
  summary["cte_relative_to_bond"] = vec_json(cte / matrix.cte);
  if (const int axial = fibre_axis(s.inclusions); axial >= 0) {
    const double along = cte[axial];
    const double across = 0.5 * (cte[(axial + 1) % 3] + cte[(axial + 2) % 3]);
    summary["axial_axis"] = std::string(1, "xyz"[axial]);
    summary["cte_axial"] = along;
    summary["cte_transverse"] = across;
    summary["cte_axial_relative"] = along / matrix.cte;
    summary["cte_transverse_relative"] = across / matrix.cte;
    if (auto a = analytic_references(s, phases); !a.is_null()) summary["analytic"] = a;
  }
  summary["phases"] = phases;
  auto optional_json = [](const auto& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  if (with_ledger) {
    const double balance = initial_energy + ledger.thermal_work - (elastic + kinetic + ledger.dissipated());
    const double scale = std::max(std::abs(initial_energy + ledger.thermal_work), 1e-300);
    summary["energy"] = {{"initial", initial_energy},
                         {"thermal_work", ledger.thermal_work},
                         {"elastic", elastic},
                         {"kinetic", kinetic},
                         {"damping_dissipation", ledger.damping_dissipation},
                         {"interface_dissipation", ledger.interface_dissipation},
                         {"breakage_energy", ledger.breakage_energy},
                         {"removal_energy", ledger.removal_energy},
                         {"balance_error", balance},
                         {"balance_error_relative", balance / scale}};
    log::info(
        "energy: thermal work {:.6g} J = elastic {:.6g} + kinetic {:.6g} + damping {:.6g} + interface {:.6g} + "
        "breakage {:.6g} + removal {:.6g} J; balance error {:.3g} J ({:.3g} relative)",
        ledger.thermal_work, elastic, kinetic, ledger.damping_dissipation, ledger.interface_dissipation,
        ledger.breakage_energy, ledger.removal_energy, balance, balance / scale);
  }
  if (with_damage) {
    const DamageCounts c = damage->counts();
    bool from_inclusion = false;
    const CylinderAxis axis = crack_axis(s.inclusions, model.box, from_inclusion);
    CrackAnalysisOptions crack_options;
    crack_options.mean_diameter = 2.0 * model.particles.mean_radius();
    const CrackAnalysis cracks = analyse_cracks(damage->removals(), axis, crack_options);
    fs::create_directories(out / "damage");
    write_removals_csv(out / "damage" / "removals.csv", damage->removals(), cracks);
    nlohmann::json crack_json = crack_analysis_json(cracks, crack_options);
    crack_json["interface_radius"] = axis.radius;
    crack_json["axis_from_inclusion"] = from_inclusion;
    io::write_json_atomically(out / "damage" / "crack_analysis.json", crack_json);
    nlohmann::json files = {"damage/removals.csv", "damage/crack_analysis.json"};
    if (!model.springs.empty()) {
      write_interface_springs_csv(out / "damage" / "interface_springs.csv", model, damage->spring_break_temperatures(),
                                  axis);
      files.push_back("damage/interface_springs.csv");
    }
    const double first = cracks.first_removal_interface_distance;
    nlohmann::json d = {
        {"removed_particles", c.removed_particles},
        {"orphan_particles", c.orphan_particles},
        {"removed_mass_fraction", c.removed_mass_fraction},
        {"first_removal_interface_distance", std::isnan(first) ? nlohmann::json(nullptr) : nlohmann::json(first)},
        {"radial_branches", cracks.branches.size()},
        {"broken_bonds", c.broken_bonds},
        {"interface_springs_total", c.springs_total},
        {"interface_springs_damaged", c.springs_damaged},
        {"interface_springs_broken", c.springs_broken},
        {"full_debond_delta_T", optional_json(damage->full_debond_temperature())},
        {"full_debond_step", optional_json(damage->full_debond_step())},
        {"separation_delta_T", optional_json(damage->separation_temperature())},
        {"separation_step", optional_json(damage->separation_step())},
        {"first_removal_delta_T", optional_json(damage->first_removal_temperature())},
        {"first_matrix_failure_delta_T", optional_json(damage->first_matrix_failure_temperature())},
        {"first_spring_damage_delta_T", optional_json(damage->first_spring_damage_temperature())},
        {"crack_analysis", crack_json},
        {"files", files}};
    if (!interface_json.is_null()) d["interface"] = interface_json;
    if (!model.springs.empty())
      for (std::size_t f = 0; f < DamageProcess::debond_fractions.size(); ++f)
        d["debond_delta_T"][fmt::format("{:g}", DamageProcess::debond_fractions[f])] =
            optional_json(damage->debond_temperatures()[f]);
    summary["damage"] = d;
  }
  summary["stress_volume"] = s.stress_volume == StressVolume::sample ? "sample" : "layered";
  const LayeredPackingFraction zones = layered_packing_fraction(model);
  summary["packing_fraction_layers"] = {{"surface", zones.surface}, {"bulk", zones.bulk}, {"depth", zones.depth}};
  if (!s.probes.empty()) {
    const ParticleStress stress = zhou_particle_stress(model, s.stress_volume);
    const double diameter = 2.0 * model.particles.mean_radius();
    for (const ProbeSettings& probe : s.probes) {
      nlohmann::json j =
          probe_json(probe_stress(model.particles, stress, probe.position, probe.radius_diameters * diameter));
      j["position"] = {probe.position.x(), probe.position.y(), probe.position.z()};
      j["radius_diameters"] = probe.radius_diameters;
      for (double r : {2.0, 3.0, 5.0})
        j["at_radius"][fmt::format("{:g}", r)] =
            probe_json(probe_stress(model.particles, stress, probe.position, r * diameter));
      summary["probes"][probe.name] = j;
    }
  }
  if (slice)
    summary["slice"] = {{"normal", std::string(1, "xyz"[slice->axis])},
                        {"position", slice->position},
                        {"thickness", slice->thickness},
                        {"folder", "slices"}};
  summary["counts"] = {{"particles", model.particles.size()},
                       {"bonds", stats.bonds},
                       {"packing_particles", packing.size()},
                       {"dropped_unbonded", model.dropped_unbonded},
                       {"face_layers", layer_json}};
  summary["coordination"] = stats.coordination;
  summary["packing_fraction"] = model.packing_fraction;
  summary["packing_hash"] = packing_hash(packing);
  summary["box"] = {{"lo", {packing.box.lo.x(), packing.box.lo.y(), packing.box.lo.z()}},
                    {"hi", {packing.box.hi.x(), packing.box.hi.y(), packing.box.hi.z()}}};
  summary["mean_radius"] = packing.mean_radius();
  summary["gap_tolerance"] = build.gap_tolerance;
  summary["face_layer_thickness"] = thickness;
  summary["gauge_length"] = vec_json(faces.gauge_length);
  summary["solver"] = loading["solver"];
  if (s.solver == SolverKind::static_equilibrium) {
    summary["static"] = loading;
    summary["increments"] = steps;
  } else {
    for (const char* key :
         {"dt", "dt_critical_estimate", "dt_characteristic", "dt_estimate_iterations", "planned_steps", "truncated"})
      summary[key] = loading[key];
    summary["steps"] = steps;
  }
  summary["simulated_time"] = time;
  summary["threads"] = thread_count();
  summary["wall_seconds"] = wall;
  summary["loop_seconds"] = loop_seconds;
  // The model's arrays as the run left them: the buffers that only some evaluations fill (the
  // energies, the bond observations of a damage run) exist by now, unlike at the set-up's line.
  const MemoryFootprint used = memory_footprint(model);
  summary["memory"] = {
      {"model_bytes", used.total()},
      {"particles_bytes", used.particles},
      {"bonds_bytes", used.bonds},
      {"incidence_bytes", used.incidence},
      {"springs_bytes", used.springs},
      {"model_bytes_per_particle", static_cast<double>(used.total()) / static_cast<double>(model.particles.size())},
      {"model_bytes_per_bond",
       static_cast<double>(used.total()) / static_cast<double>(std::max<std::size_t>(stats.bonds, 1))},
      {"rss_before_loop_bytes", rss_before_loop},
      {"peak_rss_bytes", peak_rss_bytes()}};
  if (s.solver == SolverKind::explicit_dynamics) {
    // Time in the loop's parts (the loop's other seconds: the time-step estimate, set-up of the
    // integrator, the first frame).
    const double in_loop = step_seconds + series_seconds + frame_seconds;
    const double output_fraction = in_loop > 0 ? (series_seconds + frame_seconds) / in_loop : 0.0;
    summary["loop_timing"] = {{"step_seconds", step_seconds},
                              {"series_seconds", series_seconds},
                              {"frame_seconds", frame_seconds},
                              {"output_fraction", output_fraction}};
    summary["steps_per_second"] = loop_seconds > 0 ? static_cast<double>(steps) / loop_seconds : 0.0;
    summary["bond_steps_per_second"] =
        loop_seconds > 0 ? static_cast<double>(steps) * static_cast<double>(stats.bonds) / loop_seconds : 0.0;
    log::info("loop: {:.2f} s in steps, {:.2f} s in series rows, {:.2f} s in VTU frames ({:.1f} % output)",
              step_seconds, series_seconds, frame_seconds, 100.0 * output_fraction);
  }
  nlohmann::json final_state;
  final_state["temperature_change"] = temperature;
  final_state["kinetic_energy"] = kinetic;
  final_state["elastic_energy"] = elastic;
  for (int f = 0; f < 6; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    final_state["face_displacement"][std::string(face_names[fi])] = faces.mean_displacement[fi];
    final_state["reaction"][std::string(face_names[fi])] = constraints.reactions()[fi][face_axis(f)];
  }
  summary["final"] = final_state;
  for (const Material& m : s.materials) {
    nlohmann::json j = {{"youngs_modulus_micro", m.youngs_modulus_micro},
                        {"radius_ratio", m.radius_ratio},
                        {"poisson_ratio_micro", m.poisson_ratio_micro},
                        {"cte", m.cte},
                        {"density", m.density}};
    if (m.youngs_modulus) j["youngs_modulus"] = *m.youngs_modulus;
    if (m.poisson_ratio) j["poisson_ratio"] = *m.poisson_ratio;
    summary["materials"][m.name] = j;
  }
  summary["mixing"] = {{"stiffness", s.mixing.stiffness == StiffnessMixing::harmonic     ? "harmonic"
                                     : s.mixing.stiffness == StiffnessMixing::arithmetic ? "arithmetic"
                                                                                         : "matrix"},
                       {"cte", s.mixing.cte == CteMixing::series       ? "series"
                               : s.mixing.cte == CteMixing::arithmetic ? "arithmetic"
                                                                       : "matrix"}};
  if (!calibration.is_null()) summary["calibration"] = calibration;
  summary["case"] = resolved_case;
  io::write_json_atomically(out / "summary.json", summary);
  return {summary};
}

}  // namespace cobeam
