#pragma once
// The [damage] section of a run case: the interface springs' keys and those of every damage
// criterion (each declared in the criterion's own file, damage/damage_criteria.cpp), and their
// translation into DamageSettings, with the cross-field checks.
#include <vector>

#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/core/case_schema.hpp"
#include "cobeam/model/material.hpp"

namespace cobeam::io {

void add_damage_keys(config::Schema& schema);

/// `materials` in phase order (for the Rankine strengths keyed by material name).
DamageSettings read_damage(const config::Config& c, const std::vector<Material>& materials, config::Problems& problems);

}  // namespace cobeam::io
