#include "cobeam/io/damage_reader.hpp"

#include "cobeam/core/case_values.hpp"
#include "cobeam/damage/damage_criterion.hpp"

#include <fmt/format.h>

namespace cobeam::io {

using namespace config;

void add_damage_keys(Schema& s) {
  for (const DamageCriterionEntry& criterion : damage_criteria()) criterion.declare_keys(s);
  s.add(table("damage.interface",
              "DDZM (paper eq. 10): every bond joining two phases is a damaging normal spring; "
              "present = on"));
  s.add(real_or_auto("damage.interface.stiffness", "N/m", "K0; \"auto\" = axial stiffness k_n of the beam it replaces")
            .default_value("auto")
            .positive());
  s.add(real("damage.interface.critical_opening", "m", "u_c (give it, or strength)").optional().positive());
  s.add(real("damage.interface.strength", "Pa", "Interface strength sigma_G: u_c = sigma_G A_s / K0")
            .optional()
            .positive());
  s.add(real("damage.interface.fracture_energy", "J/m^2",
             "With strength: u_c = G_c / (2.5 sigma_G) and K0 = 2.5 sigma_G^2 A_s / G_c (stiffness must stay auto)")
            .optional()
            .positive());
  s.add(choice("damage.interface.tributary_area", {"interface", "beam", "given"},
               "A_s per spring: inclusion surface / number of springs, the beam section pi a^2, or area")
            .default_value("interface"));
  s.add(real("damage.interface.area", "m^2", "A_s when tributary_area = \"given\"").optional().positive());
  s.add(real("damage.interface.decay_ratio", "", "u_d / u_c of the exponential softening D = 1 - exp(-(u-u_c)/u_d)")
            .default_value(1.0)
            .positive());
  s.add(real("damage.interface.break_ratio", "", "The spring breaks past this many u_c (the paper: 15)")
            .default_value(15.0)
            .min_exclusive(1.0));
  s.add(choice("damage.interface.shear", {"degraded", "mixed", "none"},
               "Tangential stiffness K0 k_t/k_n degraded by D (degraded), D driven by sqrt(<u>^2 + u_s^2) (mixed), "
               "or normal-only springs (none, as eq. 10)")
            .default_value("degraded"));
}

DamageSettings read_damage(const Config& c, const std::vector<Material>& materials, Problems& problems) {
  DamageSettings d;
  for (const DamageCriterionEntry& criterion : damage_criteria())
    if (c.has(criterion.table)) criterion.read(c, materials, d, problems);
  if (c.has("damage.interface")) {
    InterfaceSpringSettings& s = d.interface;
    s.enabled = true;
    if (!c.is_auto("damage.interface.stiffness")) s.stiffness = c.real("damage.interface.stiffness");
    if (c.has("damage.interface.critical_opening")) s.critical_opening = c.real("damage.interface.critical_opening");
    if (c.has("damage.interface.strength")) s.strength = c.real("damage.interface.strength");
    if (c.has("damage.interface.fracture_energy")) s.fracture_energy = c.real("damage.interface.fracture_energy");
    if (s.critical_opening.has_value() == s.strength.has_value())
      problems.add(c.where("damage.interface"), "damage.interface",
                   "give exactly one of critical_opening and strength (with an optional fracture_energy)");
    if (s.fracture_energy && !s.strength)
      problems.add(c.where("damage.interface.fracture_energy"), "damage.interface.fracture_energy",
                   "a fracture energy needs damage.interface.strength");
    if (s.fracture_energy && s.stiffness)
      problems.add(
          c.where("damage.interface.stiffness"), "damage.interface.stiffness",
          "with strength and fracture_energy the stiffness follows (K0 = 2.5 sigma^2 A_s / G_c): leave it \"auto\"");
    using Area = InterfaceSpringSettings::Area;
    s.area = choose<Area>(c, "damage.interface.tributary_area",
                          {{"interface", Area::automatic}, {"beam", Area::beam}, {"given", Area::given}});
    if ((s.area == InterfaceSpringSettings::Area::given) != c.has("damage.interface.area"))
      problems.add(c.where("damage.interface"), "damage.interface.area",
                   "damage.interface.area is given exactly when tributary_area = \"given\"");
    if (c.has("damage.interface.area")) s.area_value = c.real("damage.interface.area");
    s.decay_ratio = c.real("damage.interface.decay_ratio");
    s.break_ratio = c.real("damage.interface.break_ratio");
    s.shear = choose<InterfaceShear>(
        c, "damage.interface.shear",
        {{"degraded", InterfaceShear::degraded}, {"mixed", InterfaceShear::mixed}, {"none", InterfaceShear::none}});
    if (materials.size() < 2)
      problems.add(c.where("damage.interface"), "damage.interface",
                   "interface springs join two phases, but the case has one (add [[phases.inclusions]])");
  }
  return d;
}

}  // namespace cobeam::io
