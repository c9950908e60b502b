#pragma once
// Values of a case file that need more than the schema's checks: time histories and file paths.
#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/piecewise_linear.hpp"

namespace cobeam {

/// A real_table [[t0, v0], [t1, v1], ...] as a PiecewiseLinear. Empty (with a problem added at the
/// key) unless the times start at 0 or later and increase strictly.
std::optional<PiecewiseLinear> read_history(const config::Config& c, const std::string& key,
                                            config::Problems& problems);

/// The value that a choice key's name maps to. The map must name every choice the schema allows
/// for the key, and only those (else an InternalError at the first read, in any test that reads
/// the key): a name is never taken for another.
template <class T>
T choose(const config::Config& c, const std::string& key, std::initializer_list<std::pair<std::string_view, T>> map) {
  const config::Entry* entry = c.schema().find(key);
  COBEAM_VERIFY(entry != nullptr && entry->kind == config::Kind::choice, key << " is no choice key");
  COBEAM_VERIFY(entry->choices.size() == map.size(),
                key << ": " << map.size() << " mapped of " << entry->choices.size() << " choices");
  for (const std::string& name : entry->choices)
    COBEAM_VERIFY(std::any_of(map.begin(), map.end(), [&](const auto& m) { return m.first == name; }),
                  key << ": choice '" << name << "' has no mapping");
  const std::string& value = c.string(key);
  for (const auto& [name, mapped] : map)
    if (name == value) return mapped;
  throw InternalError("unreachable: the schema checked " + key);
}

/// A path given in the case, relative to the case file's folder unless absolute.
std::string relative_to_case(const config::Config& c, const std::string& path);

}  // namespace cobeam
