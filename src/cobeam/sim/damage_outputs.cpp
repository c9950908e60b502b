#include "cobeam/sim/damage_outputs.hpp"

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/damage/crack_analysis.hpp"
#include "cobeam/damage/spring_report.hpp"
#include "cobeam/io/summary_json.hpp"

namespace cobeam {
namespace fs = std::filesystem;
namespace {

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

}  // namespace

DamageResult finish_damage(const DamageProcess& damage, const Model& model, const RunSettings& s, const fs::path& out) {
  DamageResult d;
  d.counts = damage.counts();
  d.full_debond_delta_t = damage.full_debond_temperature();
  d.full_debond_step = damage.full_debond_step();
  d.separation_delta_t = damage.separation_temperature();
  d.separation_step = damage.separation_step();
  d.first_removal_delta_t = damage.first_removal_temperature();
  d.first_matrix_failure_delta_t = damage.first_matrix_failure_temperature();
  d.first_spring_damage_delta_t = damage.first_spring_damage_temperature();
  if (!model.springs.empty())
    for (std::size_t f = 0; f < DamageProcess::debond_fractions.size(); ++f)
      d.debond_delta_t.emplace_back(DamageProcess::debond_fractions[f], damage.debond_temperatures()[f]);
  const CylinderAxis axis = crack_axis(s.inclusions, model.box, d.axis_from_inclusion);
  d.crack_options.mean_diameter = 2.0 * model.particles.mean_radius();
  d.cracks = analyse_cracks(damage.removals(), axis, d.crack_options);

  fs::create_directories(out / "damage");
  write_removals_csv(out / "damage" / "removals.csv", damage.removals(), d.cracks);
  write_json_atomically(out / "damage" / "crack_analysis.json", io::crack_record(d));
  d.files = {"damage/removals.csv", "damage/crack_analysis.json"};
  if (!model.springs.empty()) {
    write_interface_springs_csv(out / "damage" / "interface_springs.csv", model, damage.spring_break_temperatures(),
                                axis);
    d.files.push_back("damage/interface_springs.csv");
  }
  return d;
}

}  // namespace cobeam
