#pragma once
// Case text for the Python module: a case held as a dict becomes a TOML document, and a value
// given to Case.set becomes the TOML literal of a --set override. JSON is the bridge (Python's
// json module on one side, nlohmann::json on the other), so integers stay integers.
#include <string>

#include <nlohmann/json.hpp>

namespace cobeam::python {

/// A TOML document of a JSON object (tables, arrays of tables, arrays, numbers, booleans, strings).
/// UserError for what TOML cannot hold (null, a non-object at the top, mixed arrays of tables).
std::string toml_document(const nlohmann::json& table);

/// One value as TOML writes it in `key=value`: 30000, 1e-05, "file", [0, 1], {a = 1}.
std::string toml_literal(const nlohmann::json& value);

}  // namespace cobeam::python
