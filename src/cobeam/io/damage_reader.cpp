#include "cobeam/io/damage_reader.hpp"

#include "cobeam/core/case_values.hpp"

#include <fmt/format.h>

namespace cobeam::io {

using namespace config;

void add_damage_keys(Schema& s) {
  s.add(table("damage.removal",
              "RDEF (paper section 4.3): a live particle whose stress measure exceeds the limit is "
              "removed with all its bonds; present = on"));
  s.add(choice("damage.removal.measure", {"trace", "mean"},
               "trace = tr(sigma), what the paper calls hydrostatic stress; mean = tr(sigma)/3")
            .default_value("trace"));
  s.add(real("damage.removal.limit", "Pa", "Stress limit (the paper: 200e6 on the trace)").required().positive());
  s.add(integer("damage.removal.check_every", "steps", "Steps between checks").default_value(1).min(1));
  s.add(table("damage.rankine",
              "Rankine bond failure: a beam breaks alone when its peak tensile fibre stress exceeds "
              "the strength of its bond type; present = on"));
  s.add(real("damage.rankine.strength.*", "Pa",
             "Strength of the beams inside the material of this name, or of those between phases (key "
             "\"interface\"); a bond type without a strength does not fail")
            .optional()
            .positive());
  s.add(integer("damage.rankine.check_every", "steps", "Steps between checks").default_value(1).min(1));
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
  if (c.has("damage.removal")) {
    d.removal.enabled = true;
    d.removal.measure = choose<StressMeasure>(
        c, "damage.removal.measure", {{"trace", StressMeasure::first_invariant}, {"mean", StressMeasure::mean}});
    d.removal.limit = c.real("damage.removal.limit");
    d.removal.check_every = c.integer("damage.removal.check_every");
  }
  if (c.has("damage.rankine")) {
    d.rankine.enabled = true;
    d.rankine.check_every = c.integer("damage.rankine.check_every");
    d.rankine.strength_within.assign(materials.size(), std::nullopt);
    for (const std::string& name : c.names("damage.rankine.strength")) {
      const std::string key = "damage.rankine.strength." + name;
      if (name == "interface") {
        d.rankine.strength_between = c.real(key);
        continue;
      }
      bool found = false;
      for (std::size_t m = 0; m < materials.size(); ++m)
        if (materials[m].name == name) {
          d.rankine.strength_within[m] = c.real(key);
          found = true;
        }
      if (!found) {
        std::string known = "\"interface\"";
        for (const Material& m : materials) known += ", \"" + m.name + "\"";
        problems.add(c.where(key), key,
                     fmt::format("no phase uses a material named '{}' (expected one of {})", name, known));
      }
    }
    if (c.names("damage.rankine.strength").empty())
      problems.add(c.where("damage.rankine"), "damage.rankine.strength",
                   "Rankine failure needs at least one strength (damage.rankine.strength.MATERIAL or .interface)");
  }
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
