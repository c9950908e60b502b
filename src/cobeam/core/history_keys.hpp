#pragma once
// A time history given in a case file as a real_table [[t0, v0], [t1, v1], ...]: read into a
// PiecewiseLinear, with the check that the times start at 0 or later and increase strictly.
#include <optional>
#include <string>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/piecewise_linear.hpp"

namespace cobeam {

/// Empty (with a problem added at the key) when the times are out of order.
std::optional<PiecewiseLinear> read_history(const config::Config& c, const std::string& key,
                                            config::Problems& problems);

}  // namespace cobeam
