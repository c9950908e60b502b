#pragma once
// The table of the implementations of one kind of component (a face condition, a packing source,
// a temperature source, ...). Each implementation declares itself next to its code: its name as
// the case file spells it, one paragraph for the docs, its own case keys, and how it reads them
// into something the run can use. The kind's choice key lists the table's names, so the schema
// refuses a name the table does not know (with a did-you-mean), and nothing falls back to a
// default implementation. Adding an implementation: one file, and its line in the kind's table.
#include <algorithm>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {

/// One implementation. `Made` is what reading its keys gives: a settings value or a factory.
/// `declare_keys(schema, table)` adds the implementation's own keys under `table` (a dotted path
/// such as "boundary.x_min"); `read(config, table, problems)` reads them from a validated case,
/// adding a problem (file, line, key) for each cross-field error.
template <class Made>
struct Component {
  std::string name;
  std::string description;
  std::function<void(config::Schema&, const std::string& table)> declare_keys;
  std::function<Made(const config::Config&, const std::string& table, config::Problems&)> read;
};

template <class Made>
class ComponentTable {
 public:
  /// What a case that gives keys of an implementation it did not choose gets: an error, or (where
  /// one case file commonly serves several implementations through --set, as the packing
  /// sources) a warning in the log that names the keys.
  enum class OtherKeys { error, warn };

  /// `kind` names the kind in messages ("face condition"); `choice_key` is the key (relative to a
  /// table) that chooses the implementation ("type", "source").
  ComponentTable(std::string kind, std::string choice_key, std::vector<Component<Made>> items,
                 OtherKeys other_keys = OtherKeys::error)
      : kind_(std::move(kind)), choice_key_(std::move(choice_key)), items_(std::move(items)), other_keys_(other_keys) {
    for (std::size_t a = 0; a < items_.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        COBEAM_VERIFY(items_[a].name != items_[b].name, kind_ << " '" << items_[a].name << "' registered twice");
  }

  const std::string& kind() const { return kind_; }
  const std::vector<Component<Made>>& items() const { return items_; }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& c : items_) n.push_back(c.name);
    return n;
  }

  /// The choice key `table.choice_key` (listing every name) and every implementation's keys.
  void declare(config::Schema& schema, const std::string& table, const std::string& doc,
               const std::string& default_name) const {
    schema.add(config::choice(table + "." + choice_key_, names(), doc + " (" + describe_choices() + ")")
                   .default_value(default_name));
    keys_.assign(items_.size(), {});
    for (std::size_t k = 0; k < items_.size(); ++k) {
      if (!items_[k].declare_keys) continue;
      const std::size_t before = schema.entries().size();
      items_[k].declare_keys(schema, table);
      for (std::size_t e = before; e < schema.entries().size(); ++e)
        keys_[k].push_back(schema.entries()[e].path.substr(table.size() + 1));
    }
  }

  /// Reads the chosen implementation's keys under `table`. The schema has checked the name. A key
  /// that only another implementation reads, given in the case, is a problem: it would be ignored.
  Made read(const config::Config& c, const std::string& table, config::Problems& problems) const {
    const std::string choice = table + "." + choice_key_;
    const std::string& chosen = c.string(choice);
    std::size_t index = items_.size();
    for (std::size_t k = 0; k < items_.size(); ++k)
      if (items_[k].name == chosen) index = k;
    COBEAM_VERIFY(index < items_.size(), kind_ << " '" << chosen << "' passed the schema but is not in the table");
    for (std::size_t k = 0; k < keys_.size(); ++k)
      for (const std::string& key : k == index ? std::vector<std::string>{} : keys_[k]) {
        const std::string path = table + "." + key;
        if (!c.has(path) || c.where(path).file == "default") continue;
        const std::string why =
            "read only by " + kind_ + " '" + items_[k].name + "', and " + choice + " is '" + chosen + "'";
        if (other_keys_ == OtherKeys::error)
          problems.add(c.where(path), path, why);
        else
          log::warn("{}: {}: {}: not used", c.where(path).to_string(), path, why);
      }
    return items_[index].read(c, table, problems);
  }

 private:
  std::string describe_choices() const {
    std::string s;
    for (const auto& c : items_) s += (s.empty() ? "" : "; ") + c.name + ": " + c.description;
    return s;
  }

  std::string kind_, choice_key_;
  std::vector<Component<Made>> items_;
  OtherKeys other_keys_;
  // Per implementation, the keys it declared (relative to the table), from declare(). The same
  // for every table the kind is declared under (the six faces).
  mutable std::vector<std::vector<std::string>> keys_;
};

}  // namespace cobeam
