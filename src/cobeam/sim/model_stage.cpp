#include "cobeam/sim/model_stage.hpp"

#include <cmath>
#include <numeric>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace cobeam {
namespace {

// Per phase: particle count, volume fraction by particle volume (of the bonded model), and the
// geometric fraction of its inclusion shapes in the box (the matrix: one minus the others).
std::vector<PhaseResult> phase_report(const Model& model, const RunSettings& s) {
  const Particles& p = model.particles;
  const std::size_t phases = s.materials.size();
  std::vector<double> volume(phases, 0.0);
  std::vector<std::size_t> count(phases, 0);
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = std::pow(p.radius[i], 3);
    volume[p.phase[i]] += v;
    ++count[p.phase[i]];
    total += v;
  }
  std::vector<double> geometric(phases, 0.0);
  bool exact = true;
  for (const Inclusion& inc : s.inclusions) {
    const GeometricFraction g = geometric_volume_fraction(inc.shape, model.box);
    geometric[inc.phase] += g.value;
    exact = exact && g.exact;
  }
  geometric[0] = 1.0 - std::accumulate(geometric.begin() + 1, geometric.end(), 0.0);
  std::vector<PhaseResult> report;
  for (std::size_t ph = 0; ph < phases; ++ph) {
    const std::string& name = s.materials[ph].name;
    const double fraction = total > 0 ? volume[ph] / total : 0.0;
    report.push_back({name, count[ph], fraction, geometric[ph], exact});
    log::info("phase {} ({}): {} particles, volume fraction {:.4f} by particle volume, {:.4f} geometric", ph, name,
              count[ph], fraction, geometric[ph]);
    if (ph > 0 && count[ph] == 0)
      log::warn("phase {} has no particle: its inclusions are smaller than the particles or outside the box", name);
  }
  return report;
}

InterfaceSetupReport add_interface_springs(Model& model, const RunSettings& s) {
  const InterfaceSetupReport r = make_interface_springs(model, s.damage.interface, s.inclusions);
  if (r.springs == 0)
    log::warn("damage.interface: no bond joins two phases, so there is no interface spring");
  else
    log::info(
        "interface: {} DDZM springs, mean K0 {:.4g} N/m, mean u_c {:.4g} m (peak force {:.4g} N), A_s {:.4g} m^2 "
        "({}), work to break them all {:.4g} J",
        r.springs, r.mean_stiffness, r.mean_critical_opening, r.mean_peak_force, r.mean_area, r.area_source,
        r.total_fracture_work);
  return r;
}

}  // namespace

RunModel build_run_model(const RunSettings& s) {
  RunModel r;
  if (s.fibre_array)
    log::info("fibre array: {} fibres of radius {:.4g} m along {}, smallest gap {:.3g} m, {:.0f} % of the Monte Carlo "
              "moves kept",
              s.fibre_array->centre.size(), s.fibre_array->radius, static_cast<char>('x' + s.fibre_array->axis),
              s.fibre_array->smallest_gap, 100.0 * s.fibre_array->acceptance);
  r.packing = make_packing(s.packing);
  r.build = model_build_options(r.packing, s.bonding, s.correct_density_for_packing_fraction, s.density_scale);
  r.build.mixing = s.mixing;
  r.build.inclusions = s.inclusions;
  const std::vector<std::uint8_t> phases =
      s.phase_by_volume ? assign_phases_by_volume(r.packing, s.inclusions) : assign_phases(r.packing, s.inclusions);
  r.model = build_model(r.packing, s.materials, phases, r.build);
  r.phases = phase_report(r.model, s);
  r.stats = bonding_stats(r.model);
  const Packing& packing = r.packing;
  log::info("packing: {} particles in [{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}] m, packing fraction {:.4f}",
            packing.size(), packing.box.lo.x(), packing.box.hi.x(), packing.box.lo.y(), packing.box.hi.y(),
            packing.box.lo.z(), packing.box.hi.z(), r.model.packing_fraction);
  log::info("bonds: {} (gap tolerance {:.3g} m), mean coordination {:.3f}", r.stats.bonds, r.build.gap_tolerance,
            r.stats.coordination);
  if (r.model.dropped_unbonded > 0)
    log::warn("{} packing particles have no bond within the gap tolerance and are left out", r.model.dropped_unbonded);
  if (r.stats.bonds == 0) throw UserError("no bonds were created: increase bonding.gap_tolerance");
  if (s.damage.interface.enabled) r.interface = add_interface_springs(r.model, s);
  return r;
}

}  // namespace cobeam
