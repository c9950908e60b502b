#include "case_text.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "cobeam/core/error.hpp"

namespace cobeam::python {
namespace {

void put(toml::table& table, const std::string& key, const nlohmann::json& value, const std::string& where);

toml::array to_array(const nlohmann::json& array, const std::string& where) {
  toml::array out;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const nlohmann::json& v = array[k];
    const std::string at = fmt::format("{}[{}]", where, k);
    if (v.is_array()) {
      out.push_back(to_array(v, at));
    } else if (v.is_object()) {
      toml::table t;
      for (const auto& [key, item] : v.items()) put(t, key, item, at + "." + key);
      out.push_back(std::move(t));
    } else {
      toml::table holder;
      put(holder, "v", v, at);
      out.push_back(*holder.get("v"));
    }
  }
  return out;
}

void put(toml::table& table, const std::string& key, const nlohmann::json& value, const std::string& where) {
  if (value.is_object()) {
    toml::table t;
    for (const auto& [k, item] : value.items()) put(t, k, item, where + "." + k);
    table.insert_or_assign(key, std::move(t));
  } else if (value.is_array()) {
    table.insert_or_assign(key, to_array(value, where));
  } else if (value.is_boolean()) {
    table.insert_or_assign(key, value.get<bool>());
  } else if (value.is_number_integer()) {
    table.insert_or_assign(key, value.get<std::int64_t>());
  } else if (value.is_number()) {
    table.insert_or_assign(key, value.get<double>());
  } else if (value.is_string()) {
    table.insert_or_assign(key, value.get<std::string>());
  } else {
    throw UserError(fmt::format("{}: None has no TOML value (leave the key out to take its default)", where));
  }
}

}  // namespace

std::string toml_document(const nlohmann::json& table) {
  if (!table.is_object()) throw UserError("a case is a dict of tables and keys");
  toml::table root;
  for (const auto& [key, value] : table.items()) put(root, key, value, key);
  std::ostringstream out;
  out << root;
  return out.str();
}

std::string toml_literal(const nlohmann::json& value) {
  if (value.is_number_float()) {
    const double v = value.get<double>();
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::string text = fmt::format("{}", v);  // the shortest text that reads back to the same double
    if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a float stays one (and -0.0 keeps its sign)
    return text;
  }
  toml::table holder;
  put(holder, "v", value, "value");
  std::ostringstream out;
  out << holder;  // "v = <literal>"
  std::string text = out.str();
  const std::size_t eq = text.find('=');
  std::string_view literal = std::string_view(text).substr(eq + 1);
  while (!literal.empty() && (literal.front() == ' ')) literal.remove_prefix(1);
  while (!literal.empty() && (literal.back() == '\n' || literal.back() == ' ')) literal.remove_suffix(1);
  return std::string(literal);
}

}  // namespace cobeam::python
