#pragma once
// damage/interface_springs.csv: one row per DDZM interface spring at the end of a run, so a user
// can see which springs broke, when, and what the survivors carry (orientation to the interface,
// openings, damage).
#include <filesystem>
#include <vector>

#include "cobeam/damage/crack_analysis.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

/// `break_temperature`: per spring, the dT at which it broke (NaN: intact). `axis`: the fibre axis
/// for the radial distance and the bond's alignment with the radial direction (|cos|, 1 = radial).
void write_interface_springs_csv(const std::filesystem::path& path, const Model& model,
                                 const std::vector<double>& break_temperature, const CylinderAxis& axis);

}  // namespace cobeam
