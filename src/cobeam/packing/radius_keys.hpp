#pragma once
// The radius keys both generators read, each under its own table (packing.ls, packing.fb), so
// that every key names the one generator that reads it.
#include <string>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/case_values.hpp"

namespace cobeam {

/// `label` starts each description, `distribution_note` ends the distribution's.
inline void declare_radius_keys(config::Schema& s, const std::string& table, const std::string& label,
                                const std::string& distribution_note) {
  using namespace config;
  s.add(integer(table + ".particles", "", label + ": number of spheres").default_value(5000).range(2, 100000000));
  s.add(choice(table + ".distribution", {"uniform", "monodisperse", "lognormal"},
               label + ": radius distribution (" + distribution_note + ")")
            .default_value("uniform"));
  s.add(real(table + ".spread", "", label + ": uniform half-width, or sigma of ln R for lognormal")
            .default_value(0.2)
            .range_closed_open(0.0, 1.0));
  s.add(real(table + ".target_fraction", "", label + ": stop at this packing fraction")
            .default_value(0.6)
            .range_open(0.0, 0.74));
}

/// Those keys into a generator's settings (LsSettings or FbSettings).
template <class GeneratorSettings>
void read_radius_keys(const config::Config& c, const std::string& table, GeneratorSettings& out) {
  out.particles = static_cast<std::size_t>(c.integer(table + ".particles"));
  out.distribution = choose<RadiusDistribution>(c, table + ".distribution",
                                                {{"uniform", RadiusDistribution::uniform},
                                                 {"monodisperse", RadiusDistribution::monodisperse},
                                                 {"lognormal", RadiusDistribution::lognormal}});
  out.spread = c.real(table + ".spread");
  out.target_fraction = c.real(table + ".target_fraction");
}

}  // namespace cobeam
