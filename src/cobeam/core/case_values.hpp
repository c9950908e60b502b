#pragma once
// Values of a case file that need more than the schema's checks: time histories and file paths.
#include <optional>
#include <string>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/piecewise_linear.hpp"

namespace cobeam {

/// A real_table [[t0, v0], [t1, v1], ...] as a PiecewiseLinear. Empty (with a problem added at the
/// key) unless the times start at 0 or later and increase strictly.
std::optional<PiecewiseLinear> read_history(const config::Config& c, const std::string& key,
                                            config::Problems& problems);

/// A path given in the case, relative to the case file's folder unless absolute.
std::string relative_to_case(const config::Config& c, const std::string& path);

}  // namespace cobeam
