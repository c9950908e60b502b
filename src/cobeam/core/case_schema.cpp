#include "cobeam/core/case_schema.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <tuple>
#include <utility>

#include "cobeam/core/error.hpp"

namespace cobeam::config {
namespace {

constexpr std::size_t npos = Schema::npos;
constexpr std::string_view kCommandLine = "command line --set";
constexpr std::string_view kDefault = "default";

// --- small string helpers ---------------------------------------------------------------------

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    out.emplace_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return out;
}

std::string join(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<std::size_t> parse_index(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  out += '"';
  return out;
}

std::string num(double v) { return fmt::format("{}", v); }

// A float as the user would recognise it: 2.0 stays "2.0", not "2".
std::string float_text(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

template <typename Range, typename F>
std::string join_list(const Range& items, std::string_view sep, F&& item_text) {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += sep;
    first = false;
    out += item_text(item);
  }
  return out;
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// The closest candidate within edit distance 2 (case-insensitive), if any.
std::optional<std::string> closest(std::string_view key,
                                   const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  const std::string lkey = lower(key);
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(lkey, lower(c));
    if (d < best_distance && d < key.size()) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

// --- describing entries and values --------------------------------------------------------------

bool is_number_kind(Kind k) {
  return k == Kind::real || k == Kind::integer || k == Kind::real_or_auto ||
         k == Kind::real_array || k == Kind::real_table;
}

// "(0, 1]", ">= 0", "" ...
std::string range_text(const Entry& e) {
  if (e.lower && e.upper) {
    return fmt::format("{}{}, {}{}", e.lower->inclusive ? '[' : '(', num(e.lower->value),
                       num(e.upper->value), e.upper->inclusive ? ']' : ')');
  }
  if (e.lower) return fmt::format("{} {}", e.lower->inclusive ? ">=" : ">", num(e.lower->value));
  if (e.upper) return fmt::format("{} {}", e.upper->inclusive ? "<=" : "<", num(e.upper->value));
  return {};
}

std::string range_suffix(const Entry& e) {
  const std::string r = range_text(e);
  if (r.empty()) return {};
  return (e.lower && e.upper ? " in " : " ") + r;
}

std::string choices_text(const Entry& e) {
  return join_list(e.choices, ", ", [](const std::string& c) { return quote(c); });
}

bool in_range(const Entry& e, double x) {
  if (e.lower && (e.lower->inclusive ? x < e.lower->value : x <= e.lower->value)) return false;
  if (e.upper && (e.upper->inclusive ? x > e.upper->value : x >= e.upper->value)) return false;
  return true;
}

// What a value entry expects, as the end of "expected ...".
std::string expected_text(const Entry& e) {
  switch (e.kind) {
    case Kind::real:
      return "a number" + range_suffix(e);
    case Kind::integer:
      return "an integer" + range_suffix(e);
    case Kind::boolean:
      return "true or false";
    case Kind::string:
      return "a string";
    case Kind::choice:
      return "one of " + choices_text(e);
    case Kind::real_or_auto:
      return "a number" + range_suffix(e) + " or \"auto\"";
    case Kind::real_array: {
      std::string s = "an array of ";
      if (e.exact_length) s += fmt::format("{} ", *e.exact_length);
      s += "numbers" + range_suffix(e);
      if (e.least_length) s += fmt::format(" (at least {})", *e.least_length);
      return s;
    }
    case Kind::real_table: {
      std::string s = "an array of ";
      if (e.exact_length) s += fmt::format("{} ", *e.exact_length);
      s += "rows of ";
      if (e.row_len) s += fmt::format("{} ", *e.row_len);
      s += "numbers" + range_suffix(e);
      if (e.least_length) s += fmt::format(" (at least {} rows)", *e.least_length);
      return s;
    }
    case Kind::table:
      return "a table";
  }
  return {};
}

std::string found_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: {
      // A long value (a 300-digit number that no integer holds) is shown by its ends and length.
      const std::string_view s = n.as_string()->get();
      if (s.size() <= 40) return "string " + quote(s);
      const bool digits = s.find_first_not_of("+-0123456789") == std::string_view::npos;
      return fmt::format("{} {}...{} ({} characters{})", digits ? "a number too large for an integer," : "string",
                         quote(s.substr(0, 16)), quote(s.substr(s.size() - 8)), s.size(),
                         digits ? "; write it with an exponent, e.g. 1e300" : "");
    }
    case toml::node_type::integer:
      return fmt::format("integer {}", n.as_integer()->get());
    case toml::node_type::floating_point:
      return "number " + float_text(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return fmt::format("boolean {}", n.as_boolean()->get());
    case toml::node_type::array: {
      const std::size_t size = n.as_array()->size();
      if (size == 0) return "an empty array";
      if (n.as_array()->is_array_of_tables())
        return "an array of " + plural(size, "table", "tables");
      return "an array of " + plural(size, "element", "elements");
    }
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::optional<double> as_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

// The plain value in "found 1.5" of a range message.
std::string number_text(const toml::node& n) {
  if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
  return float_text(n.as_floating_point()->get());
}

// Checks one number against the entry's range; `what` prefixes the message ("element 2: ").
bool check_number(const Entry& e, const toml::node& n, std::string_view what,
                  std::vector<std::string>& messages) {
  const std::optional<double> x = as_number(n);
  if (!x) {
    messages.push_back(
        fmt::format("{}expected a number{}, found {}", what, range_suffix(e), found_text(n)));
    return false;
  }
  if (!std::isfinite(*x)) {
    messages.push_back(fmt::format("{}expected a finite number{}, found {}", what, range_suffix(e),
                                   number_text(n)));
    return false;
  }
  if (!in_range(e, *x)) {
    messages.push_back(
        fmt::format("{}expected a number{}, found {}", what, range_suffix(e), number_text(n)));
    return false;
  }
  return true;
}

std::string expected_found(const Entry& e, const toml::node& n) {
  return fmt::format("expected {}, found {}", expected_text(e), found_text(n));
}

// Validates a value node against a value entry. Returns the value, or nothing after adding one or
// more messages (without location or path).
std::optional<Value> check_value(const Entry& e, const toml::node& n,
                                 std::vector<std::string>& messages) {
  const std::size_t before = messages.size();
  switch (e.kind) {
    case Kind::real: {
      if (!n.is_number()) break;
      if (!check_number(e, n, "", messages)) return std::nullopt;
      return Value{*as_number(n)};
    }
    case Kind::integer: {
      if (const auto* i = n.as_integer()) {
        if (!in_range(e, static_cast<double>(i->get()))) {
          messages.push_back(fmt::format("expected {}, found {}", expected_text(e), i->get()));
          return std::nullopt;
        }
        return Value{i->get()};
      }
      if (const auto* f = n.as_floating_point()) {
        const double x = f->get();
        const bool integral = std::isfinite(x) && std::floor(x) == x;
        messages.push_back(
            expected_found(e, n) +
            (integral ? " (an integer is written without a decimal point or exponent)" : ""));
        return std::nullopt;
      }
      break;
    }
    case Kind::boolean:
      if (const auto* b = n.as_boolean()) return Value{b->get()};
      break;
    case Kind::string:
      if (const auto* s = n.as_string()) return Value{s->get()};
      break;
    case Kind::choice: {
      const auto* s = n.as_string();
      if (!s) break;
      if (std::find(e.choices.begin(), e.choices.end(), s->get()) != e.choices.end())
        return Value{s->get()};
      std::string message =
          fmt::format("expected one of {}, found {}", choices_text(e), quote(s->get()));
      if (auto best = closest(s->get(), e.choices))
        message += fmt::format("; did you mean {}?", quote(*best));
      messages.push_back(std::move(message));
      return std::nullopt;
    }
    case Kind::real_or_auto: {
      if (const auto* s = n.as_string()) {
        if (s->get() == "auto") return Value{std::string("auto")};
        break;
      }
      if (!n.is_number()) break;
      if (!as_number(n) || !std::isfinite(*as_number(n)) || !in_range(e, *as_number(n))) {
        messages.push_back(fmt::format("expected {}, found {}", expected_text(e), number_text(n)));
        return std::nullopt;
      }
      return Value{*as_number(n)};
    }
    case Kind::real_array: {
      const auto* a = n.as_array();
      if (!a) break;
      std::vector<double> values;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string what = fmt::format("element {} of {}: ", i + 1, a->size());
        if (check_number(e, *a->get(i), what, messages)) values.push_back(*as_number(*a->get(i)));
      }
      if ((e.exact_length && a->size() != *e.exact_length) ||
          (e.least_length && a->size() < *e.least_length)) {
        messages.push_back(fmt::format("expected {}, found {}", expected_text(e),
                                       plural(a->size(), "element", "elements")));
      }
      if (messages.size() != before) return std::nullopt;
      return Value{std::move(values)};
    }
    case Kind::real_table: {
      const auto* a = n.as_array();
      if (!a) break;
      std::vector<std::vector<double>> rows;
      for (std::size_t r = 0; r < a->size(); ++r) {
        const auto* row = a->get(r)->as_array();
        if (!row) {
          messages.push_back(fmt::format("row {} of {}: expected an array of numbers, found {}",
                                         r + 1, a->size(), found_text(*a->get(r))));
          continue;
        }
        if (e.row_len && row->size() != *e.row_len) {
          messages.push_back(fmt::format("row {} of {}: expected {}, found {}", r + 1, a->size(),
                                         plural(*e.row_len, "number", "numbers"),
                                         plural(row->size(), "element", "elements")));
          continue;
        }
        std::vector<double> values;
        for (std::size_t c = 0; c < row->size(); ++c) {
          const std::string what = fmt::format("row {}, column {}: ", r + 1, c + 1);
          if (check_number(e, *row->get(c), what, messages))
            values.push_back(*as_number(*row->get(c)));
        }
        rows.push_back(std::move(values));
      }
      if ((e.exact_length && a->size() != *e.exact_length) ||
          (e.least_length && a->size() < *e.least_length)) {
        messages.push_back(fmt::format("expected {}, found {}", expected_text(e),
                                       plural(a->size(), "row", "rows")));
      }
      if (messages.size() != before) return std::nullopt;
      return Value{std::move(rows)};
    }
    case Kind::table:
      COBEAM_VERIFY(false, "check_value called for the table entry '" << e.path << "'");
  }
  messages.push_back(expected_found(e, n));
  return std::nullopt;
}

std::string value_text(const Value& v) {
  struct Visitor {
    std::string operator()(double x) const { return num(x); }
    std::string operator()(std::int64_t x) const { return fmt::format("{}", x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return quote(x); }
    std::string operator()(const std::vector<double>& x) const {
      return "[" + join_list(x, ", ", [](double y) { return num(y); }) + "]";
    }
    std::string operator()(const std::vector<std::vector<double>>& x) const {
      return "[" +
             join_list(x, ", ", [this](const std::vector<double>& row) { return (*this)(row); }) +
             "]";
    }
  };
  return std::visit(Visitor{}, v);
}

nlohmann::json to_json(const Value& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

// A default value as a TOML node, so that defaults go through the same checks as user input.
void insert_value(toml::table& holder, const std::string& key, const Value& v) {
  struct Visitor {
    toml::table& t;
    const std::string& k;
    void operator()(double x) const { t.insert_or_assign(k, x); }
    void operator()(std::int64_t x) const { t.insert_or_assign(k, x); }
    void operator()(bool x) const { t.insert_or_assign(k, x); }
    void operator()(const std::string& x) const { t.insert_or_assign(k, x); }
    void operator()(const std::vector<double>& x) const {
      toml::array a;
      for (const double y : x) a.push_back(y);
      t.insert_or_assign(k, std::move(a));
    }
    void operator()(const std::vector<std::vector<double>>& x) const {
      toml::array a;
      for (const auto& row : x) {
        toml::array r;
        for (const double y : row) r.push_back(y);
        a.push_back(std::move(r));
      }
      t.insert_or_assign(k, std::move(a));
    }
  };
  std::visit(Visitor{holder, key}, v);
}

std::string escape_cell(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

// --- Kind, Entry ------------------------------------------------------------------------------

std::string_view to_string(Kind kind) {
  switch (kind) {
    case Kind::real:
      return "real";
    case Kind::integer:
      return "integer";
    case Kind::boolean:
      return "boolean";
    case Kind::string:
      return "string";
    case Kind::choice:
      return "choice";
    case Kind::real_array:
      return "real_array";
    case Kind::real_table:
      return "real_table";
    case Kind::real_or_auto:
      return "real_or_auto";
    case Kind::table:
      return "table";
  }
  return "?";
}

Entry& Entry::required() {
  requirement = Requirement::required;
  default_val.reset();
  return *this;
}
Entry& Entry::optional() {
  requirement = Requirement::optional;
  default_val.reset();
  return *this;
}
Entry& Entry::set_default(Value v) {
  requirement = Requirement::defaulted;
  default_val = std::move(v);
  return *this;
}
Entry& Entry::default_value(double v) { return set_default(Value{v}); }
Entry& Entry::default_value(bool v) { return set_default(Value{v}); }
Entry& Entry::default_value(const char* v) { return set_default(Value{std::string(v)}); }
Entry& Entry::default_value(std::string v) { return set_default(Value{std::move(v)}); }
Entry& Entry::default_value(std::initializer_list<double> v) {
  return set_default(Value{std::vector<double>(v)});
}
Entry& Entry::default_value(std::vector<double> v) { return set_default(Value{std::move(v)}); }
Entry& Entry::default_value(std::vector<std::vector<double>> v) {
  return set_default(Value{std::move(v)});
}

Entry& Entry::min(double v) {
  lower = Bound{v, true};
  return *this;
}
Entry& Entry::min_exclusive(double v) {
  lower = Bound{v, false};
  return *this;
}
Entry& Entry::max(double v) {
  upper = Bound{v, true};
  return *this;
}
Entry& Entry::max_exclusive(double v) {
  upper = Bound{v, false};
  return *this;
}
Entry& Entry::range(double lo, double hi) { return min(lo).max(hi); }
Entry& Entry::range_open(double lo, double hi) { return min_exclusive(lo).max_exclusive(hi); }
Entry& Entry::range_open_closed(double lo, double hi) { return min_exclusive(lo).max(hi); }
Entry& Entry::range_closed_open(double lo, double hi) { return min(lo).max_exclusive(hi); }
Entry& Entry::positive() { return min_exclusive(0.0); }
Entry& Entry::non_negative() { return min(0.0); }
Entry& Entry::length(std::size_t n) {
  exact_length = n;
  return *this;
}
Entry& Entry::min_length(std::size_t n) {
  least_length = n;
  return *this;
}
Entry& Entry::non_empty() { return min_length(1); }
Entry& Entry::relative_to_case_file() {
  file_path = true;
  return *this;
}
Entry& Entry::row_length(std::size_t n) {
  row_len = n;
  return *this;
}

namespace {
Entry make(std::string path, Kind kind, std::string unit, std::string doc) {
  Entry e;
  e.path = std::move(path);
  e.kind = kind;
  e.unit = std::move(unit);
  e.doc = std::move(doc);
  return e;
}
}  // namespace

Entry real(std::string path, std::string unit, std::string doc) {
  return make(std::move(path), Kind::real, std::move(unit), std::move(doc));
}
Entry integer(std::string path, std::string unit, std::string doc) {
  return make(std::move(path), Kind::integer, std::move(unit), std::move(doc));
}
Entry boolean(std::string path, std::string doc) {
  return make(std::move(path), Kind::boolean, "", std::move(doc));
}
Entry string(std::string path, std::string doc) {
  return make(std::move(path), Kind::string, "", std::move(doc));
}
Entry choice(std::string path, std::vector<std::string> choices, std::string doc) {
  Entry e = make(std::move(path), Kind::choice, "", std::move(doc));
  e.choices = std::move(choices);
  return e;
}
Entry real_array(std::string path, std::string unit, std::string doc) {
  return make(std::move(path), Kind::real_array, std::move(unit), std::move(doc));
}
Entry real_table(std::string path, std::string unit, std::string doc) {
  return make(std::move(path), Kind::real_table, std::move(unit), std::move(doc));
}
Entry real_or_auto(std::string path, std::string unit, std::string doc) {
  return make(std::move(path), Kind::real_or_auto, std::move(unit), std::move(doc));
}
Entry table(std::string path, std::string doc) {
  Entry e = make(std::move(path), Kind::table, "", std::move(doc));
  e.requirement = Requirement::optional;
  return e;
}

// --- Schema -------------------------------------------------------------------------------------

Schema& Schema::add(Entry e) {
  const std::string& p = e.path;
  COBEAM_VERIFY(!p.empty(), "schema entry with an empty path");
  const std::vector<std::string> segments = split_path(p);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    COBEAM_VERIFY(!segments[i].empty(), "empty segment in the schema path '" << p << "'");
    if (segments[i] == "[]") {
      COBEAM_VERIFY(i > 0 && segments[i - 1] != "[]" && segments[i - 1] != "*",
                    "'[]' must follow a key name in the schema path '" << p << "'");
      COBEAM_VERIFY(i + 1 < segments.size(),
                    "the schema path '"
                        << p
                        << "' ends in '[]': declare the "
                           "array of tables as table(\"x\") and its keys as \"x.[].key\"");
    }
  }

  // The declaration itself.
  const bool is_table = e.kind == Kind::table;
  COBEAM_VERIFY(
      e.requirement != Requirement::unspecified,
      "schema entry '" << p << "' must say .required(), .optional() or .default_value(...)");
  COBEAM_VERIFY(!(is_table && e.requirement == Requirement::defaulted),
                "table entry '" << p << "' cannot have a default value");
  COBEAM_VERIFY(e.requirement == Requirement::defaulted || !e.default_val,
                "inconsistent default for '" << p << "'");
  COBEAM_VERIFY(
      is_number_kind(e.kind) || (!e.lower && !e.upper),
      "schema entry '" << p << "' of kind " << to_string(e.kind) << " cannot have a range");
  COBEAM_VERIFY(!e.lower || !e.upper || e.lower->value < e.upper->value ||
                    (e.lower->value == e.upper->value && e.lower->inclusive && e.upper->inclusive),
                "schema entry '" << p << "' has an empty range " << range_text(e));
  COBEAM_VERIFY((e.kind == Kind::choice) == !e.choices.empty(),
                "schema entry '" << p << "': choices go with (and only with) kind choice");
  for (std::size_t i = 0; i < e.choices.size(); ++i) {
    COBEAM_VERIFY(std::find(e.choices.begin() + static_cast<std::ptrdiff_t>(i) + 1, e.choices.end(),
                            e.choices[i]) == e.choices.end(),
                  "schema entry '" << p << "' lists the choice '" << e.choices[i] << "' twice");
  }
  const bool is_array = e.kind == Kind::real_array || e.kind == Kind::real_table;
  COBEAM_VERIFY(is_array || !e.exact_length,
                "schema entry '" << p << "': length() needs an array kind");
  COBEAM_VERIFY(is_array || is_table || !e.least_length,
                "schema entry '" << p << "': min_length() needs an array or table kind");
  COBEAM_VERIFY(!(e.exact_length && e.least_length),
                "schema entry '" << p << "' has both length() and min_length()");
  COBEAM_VERIFY(e.kind == Kind::real_table || !e.row_len,
                "schema entry '" << p << "': row_length() needs kind real_table");

  if (e.default_val) {
    toml::table holder;
    insert_value(holder, "default", *e.default_val);
    std::vector<std::string> messages;
    std::optional<Value> normalised = check_value(e, *holder.get("default"), messages);
    COBEAM_VERIFY(normalised,
                  "the default of schema entry '"
                      << p << "' is invalid: "
                      << join_list(messages, "; ", [](const std::string& m) { return m; }));
    e.default_val = std::move(normalised);
  }

  // The node tree. Indices, not references: nodes_ grows while we walk.
  std::size_t at = 0;
  for (const std::string& seg : segments) {
    COBEAM_VERIFY(nodes_[at].entry == npos || entries_[nodes_[at].entry].kind == Kind::table,
                  "schema path '" << p << "' lies below the value key '"
                                  << entries_[nodes_[at].entry].path << "'");
    std::size_t next = npos;
    if (seg == "*") {
      next = nodes_[at].wildcard;
    } else if (seg == "[]") {
      next = nodes_[at].element;
    } else {
      for (const auto& [key, child] : nodes_[at].children) {
        if (key == seg) next = child;
      }
    }
    if (next == npos) {
      const bool element = seg == "[]";
      const Node& here = nodes_[at];
      COBEAM_VERIFY(
          element ? (here.children.empty() && here.wildcard == npos) : here.element == npos,
          "schema path '" << p << "': a key cannot be both an array of tables ('[]') and a table");
      next = nodes_.size();
      nodes_.emplace_back();
      if (seg == "*") {
        nodes_[at].wildcard = next;
      } else if (element) {
        nodes_[at].element = next;
      } else {
        nodes_[at].children.emplace_back(seg, next);
      }
    }
    at = next;
  }
  const Node& target = nodes_[at];
  COBEAM_VERIFY(target.entry == npos, "schema entry '" << p << "' is declared twice");
  COBEAM_VERIFY(
      is_table || (target.children.empty() && target.wildcard == npos && target.element == npos),
      "schema entry '" << p << "' is a value but keys are declared below it");
  nodes_[at].entry = entries_.size();
  entries_.push_back(std::move(e));
  return *this;
}

std::size_t Schema::node_at(std::string_view path) const {
  if (path.empty()) return 0;
  std::size_t at = 0;
  for (const std::string& seg : split_path(path)) {
    const Node& n = nodes_[at];
    std::size_t next = npos;
    for (const auto& [key, child] : n.children) {
      if (key == seg) next = child;
    }
    if (next == npos && n.element != npos && (seg == "[]" || parse_index(seg))) next = n.element;
    if (next == npos && n.wildcard != npos) next = n.wildcard;
    if (next == npos) return npos;
    at = next;
  }
  return at;
}

const Entry* Schema::find(std::string_view path) const {
  const std::size_t at = node_at(path);
  if (at == npos || nodes_[at].entry == npos) return nullptr;
  return &entries_[nodes_[at].entry];
}

std::string Schema::markdown_reference() const {
  std::vector<std::string> sections;
  std::map<std::string, std::vector<const Entry*>> by_section;
  for (const Entry& e : entries_) {
    const std::vector<std::string> segments = split_path(e.path);
    const std::string section =
        segments.size() > 1 || e.kind == Kind::table ? segments.front() : "";
    if (!by_section.contains(section)) sections.push_back(section);
    by_section[section].push_back(&e);
  }
  // Top-level keys first.
  std::stable_partition(sections.begin(), sections.end(),
                        [](const std::string& s) { return s.empty(); });

  std::string out =
      "# Case file reference\n\n"
      "<!-- Generated from the schema by cobeam::config::Schema::markdown_reference(). -->\n\n"
      "Every key of a case file, by section. In a key, `*` stands for a name you choose (for "
      "example\n"
      "`materials.*.density` becomes `materials.silica.density`), and `[]` means each element of "
      "an\n"
      "array of tables (`[[...]]`). Units are SI. Unknown keys are errors.\n";
  for (const std::string& section : sections) {
    out += section.empty() ? "\n## Top-level keys\n\n" : fmt::format("\n## `[{}]`\n\n", section);
    out += "| Key | Type | Unit | Default | Allowed values | Description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const Entry* e : by_section[section]) {
      std::string type;
      std::vector<std::string> allowed;
      if (e->kind == Kind::table) {
        const Node& n = nodes_[node_at(e->path)];
        if (n.element != npos) {
          type = "array of tables";
        } else if (n.wildcard != npos) {
          type = "table of named entries";
        } else {
          type = "table";
        }
        if (e->least_length)
          allowed.push_back(
              fmt::format("at least {}", plural(*e->least_length, "entry", "entries")));
      } else {
        switch (e->kind) {
          case Kind::real_array:
            type = "array of reals";
            break;
          case Kind::real_table:
            type = "array of rows of reals";
            break;
          case Kind::real_or_auto:
            type = "real or `\"auto\"`";
            break;
          default:
            type = std::string(to_string(e->kind));
            break;
        }
        const std::string r = range_text(*e);
        if (!r.empty()) allowed.push_back(r);
        if (!e->choices.empty()) {
          allowed.push_back(join_list(e->choices, ", ", [](const std::string& c) {
            return fmt::format("`{}`", quote(c));
          }));
        }
        if (e->exact_length) {
          allowed.push_back(fmt::format("{} {}", e->kind == Kind::real_table ? "rows:" : "length",
                                        *e->exact_length));
        }
        if (e->least_length) {
          allowed.push_back(
              e->kind == Kind::real_table
                  ? fmt::format("at least {}", plural(*e->least_length, "row", "rows"))
                  : fmt::format("at least {}", plural(*e->least_length, "element", "elements")));
        }
        if (e->row_len) allowed.push_back(fmt::format("rows of {}", *e->row_len));
      }
      std::string requirement;
      switch (e->requirement) {
        case Requirement::required:
          requirement = "**required**";
          break;
        case Requirement::defaulted:
          requirement = "`" + value_text(*e->default_val) + "`";
          break;
        default:
          requirement = "optional";
          break;
      }
      out += fmt::format(
          "| `{}` | {} | {} | {} | {} | {} |\n", e->path, type,
          e->unit.empty() ? "-" : "`" + e->unit + "`", escape_cell(requirement),
          allowed.empty()
              ? "-"
              : escape_cell(join_list(allowed, "; ", [](const std::string& a) { return a; })),
          escape_cell(e->doc));
    }
  }
  return out;
}

// --- Location, Problem, Problems
// ------------------------------------------------------------------

std::string Location::to_string() const {
  if (line == 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

std::string Problem::to_string() const {
  if (path.empty()) return fmt::format("{}: {}", where.to_string(), message);
  return fmt::format("{}: {}: {}", where.to_string(), path, message);
}

void Problems::add(Location where, std::string path, std::string message) {
  items_.push_back(Problem{std::move(where), std::move(path), std::move(message)});
}

void Problems::sort_by_location() {
  const auto rank = [this](const Location& l) {
    if (l.file == file_) return l.line > 0 ? 0 : 1;
    return l.file == kCommandLine ? 2 : 3;
  };
  std::stable_sort(items_.begin(), items_.end(), [&](const Problem& a, const Problem& b) {
    return std::make_tuple(rank(a.where), a.where.line, a.where.column) <
           std::make_tuple(rank(b.where), b.where.line, b.where.column);
  });
}

std::string Problems::message() const {
  std::string out = file_.empty() ? std::string("invalid case file")
                                  : fmt::format("invalid case file '{}'", file_);
  out += fmt::format(" ({}):", plural(items_.size(), "problem", "problems"));
  for (const Problem& p : items_) {
    out += '\n';
    out += p.to_string();
  }
  return out;
}

void Problems::throw_if_any() const {
  if (!items_.empty()) throw UserError(message());
}

// --- Config
// ---------------------------------------------------------------------------------------

const Config::Stored& Config::stored(std::string_view path, std::string_view getter) const {
  const auto it = values_.find(path);
  if (it == values_.end()) {
    const Entry* e = schema_.find(path);
    COBEAM_VERIFY(e != nullptr && e->kind != Kind::table,
                  "Config::" << getter << "(\"" << path << "\"): no such key in the schema");
    COBEAM_VERIFY(
        it != values_.end(),
        "Config::" << getter << "(\"" << path
                   << "\"): the key is absent (optional and not given); check has() first");
  }
  return it->second;
}

bool Config::has(std::string_view path) const {
  COBEAM_VERIFY(schema_.node_at(path) != Schema::npos,
                "Config::has(\"" << path << "\"): no such key in the schema");
  return values_.contains(path) || tables_.contains(path);
}

double Config::real(std::string_view path) const {
  const Stored& s = stored(path, "real");
  COBEAM_VERIFY(s.kind == Kind::real || s.kind == Kind::real_or_auto,
                "Config::real(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  COBEAM_VERIFY(std::holds_alternative<double>(s.value),
                "Config::real(\"" << path << "\"): the key is \"auto\"; check is_auto() first");
  return std::get<double>(s.value);
}

std::int64_t Config::integer(std::string_view path) const {
  const Stored& s = stored(path, "integer");
  COBEAM_VERIFY(s.kind == Kind::integer,
                "Config::integer(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::get<std::int64_t>(s.value);
}

bool Config::boolean(std::string_view path) const {
  const Stored& s = stored(path, "boolean");
  COBEAM_VERIFY(s.kind == Kind::boolean,
                "Config::boolean(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::get<bool>(s.value);
}

const std::string& Config::string(std::string_view path) const {
  const Stored& s = stored(path, "string");
  COBEAM_VERIFY(s.kind == Kind::string || s.kind == Kind::choice,
                "Config::string(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::get<std::string>(s.value);
}

std::vector<double> Config::reals(std::string_view path) const {
  const Stored& s = stored(path, "reals");
  COBEAM_VERIFY(s.kind == Kind::real_array,
                "Config::reals(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::get<std::vector<double>>(s.value);
}

std::vector<std::vector<double>> Config::table(std::string_view path) const {
  const Stored& s = stored(path, "table");
  COBEAM_VERIFY(s.kind == Kind::real_table,
                "Config::table(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::get<std::vector<std::vector<double>>>(s.value);
}

bool Config::is_auto(std::string_view path) const {
  const Stored& s = stored(path, "is_auto");
  COBEAM_VERIFY(s.kind == Kind::real_or_auto,
                "Config::is_auto(\"" << path << "\"): the key is of kind " << to_string(s.kind));
  return std::holds_alternative<std::string>(s.value);
}

std::vector<std::string> Config::names(std::string_view table_path) const {
  const std::size_t at = schema_.node_at(table_path);
  COBEAM_VERIFY(at != Schema::npos && schema_.nodes()[at].wildcard != Schema::npos,
                "Config::names(\"" << table_path << "\"): the schema declares no '" << table_path
                                   << ".*' keys");
  const auto it = names_.find(table_path);
  return it == names_.end() ? std::vector<std::string>{} : it->second;
}

std::size_t Config::count(std::string_view array_path) const {
  const std::size_t at = schema_.node_at(array_path);
  COBEAM_VERIFY(at != Schema::npos && schema_.nodes()[at].element != Schema::npos,
                "Config::count(\"" << array_path << "\"): the schema declares no '" << array_path
                                   << ".[]' keys");
  const auto it = counts_.find(array_path);
  return it == counts_.end() ? 0 : it->second;
}

Location Config::where(std::string_view path) const {
  if (const auto it = values_.find(path); it != values_.end()) return it->second.where;
  std::string_view p = path;
  while (!p.empty()) {
    if (const auto it = tables_.find(p); it != tables_.end()) return it->second;
    const std::size_t dot = p.rfind('.');
    p = dot == std::string_view::npos ? std::string_view{} : p.substr(0, dot);
  }
  return Location{file_, 0, 0};
}

// --- the parser ---------------------------------------------------------------------------------

struct ConfigBuilder {
  const Schema& schema;
  Config& cfg;
  Problems& problems;
  std::vector<std::string> override_paths;

  const Entry* entry_of(std::size_t node) const {
    const std::size_t index = schema.nodes()[node].entry;
    return index == npos ? nullptr : &schema.entries()[index];
  }

  bool from_override(std::string_view path) const {
    for (const std::string& o : override_paths) {
      if (path == o || (path.size() > o.size() && path.starts_with(o) && path[o.size()] == '.'))
        return true;
      // An array one element of which was set (--set packing.box.3=...): its problems are the
      // override's.
      if (o.size() > path.size() + 1 && o.starts_with(path) && o[path.size()] == '.' &&
          o.find_first_not_of("0123456789", path.size() + 1) == std::string::npos)
        return true;
    }
    return false;
  }

  // Keys created by --set have no source position; keys replaced by --set are in override_paths.
  Location located(const toml::source_region& source, std::string_view path) const {
    if (source.begin.line == 0 || from_override(path))
      return Location{std::string(kCommandLine), 0, 0};
    return Location{cfg.file_, source.begin.line, source.begin.column};
  }

  // "a table", "an array of tables ([[x]])", "a table of named entries ([x.<name>])".
  std::string table_expected(std::size_t node, std::string_view path) const {
    const Schema::Node& n = schema.nodes()[node];
    const Entry* e = entry_of(node);
    const std::size_t least = e && e->least_length ? *e->least_length : 0;
    if (n.element != npos) {
      return least > 0 ? fmt::format("an array of at least {} ([[{}]])",
                                     plural(least, "table", "tables"), path)
                       : fmt::format("an array of tables ([[{}]])", path);
    }
    if (n.wildcard != npos) {
      return least > 0 ? fmt::format("a table with at least {} ([{}.<name>])",
                                     plural(least, "named entry", "named entries"), path)
                       : fmt::format("a table of named entries ([{}.<name>])", path);
    }
    return "a table";
  }

  void unknown_key(const Schema::Node& node, const std::string& key, const toml::node& value,
                   const std::string& path, const Location& loc) {
    std::string message =
        value.is_table() ? "unknown table"
                         : (value.is_array_of_tables() ? "unknown array of tables" : "unknown key");
    std::vector<std::string> siblings;
    for (const auto& child : node.children) siblings.push_back(child.first);
    if (const auto best = closest(key, siblings)) {
      message += fmt::format("; did you mean '{}'?", *best);
      problems.add(loc, path, std::move(message));
      return;
    }
    // The same key declared in another section (a key put in the wrong table).
    for (const Entry& e : schema.entries()) {
      const std::vector<std::string> segments = split_path(e.path);
      if (segments.back() == key && e.path != path) {
        message += fmt::format("; did you mean '{}'?", e.path);
        problems.add(loc, path, std::move(message));
        return;
      }
    }
    if (!siblings.empty()) {
      constexpr std::size_t kShown = 12;
      std::vector<std::string> shown(
          siblings.begin(),
          siblings.begin() + static_cast<std::ptrdiff_t>(std::min(kShown, siblings.size())));
      message += fmt::format("; known keys here: {}{}",
                             join_list(shown, ", ", [](const std::string& s) { return s; }),
                             siblings.size() > kShown ? ", ..." : "");
    } else if (node.wildcard == npos && node.element == npos) {
      message += "; no keys are allowed here";
    }
    problems.add(loc, path, std::move(message));
  }

  void check_count(std::size_t node, std::size_t count, const std::string& path,
                   const Location& loc) {
    const Entry* e = entry_of(node);
    if (e && e->least_length && count < *e->least_length) {
      problems.add(loc, path,
                   fmt::format("expected {}, found {}", table_expected(node, path),
                               count == 0 ? std::string("none") : std::to_string(count)));
    }
  }

  // A table the user wrote (t != nullptr) or an implicit table that is absent (t == nullptr; only
  // its defaults and required keys matter). `here` is where missing keys are reported.
  nlohmann::json walk_table(const toml::table* t, std::size_t node_index, const std::string& path,
                            const Location& here) {
    const Schema::Node& node = schema.nodes()[node_index];
    nlohmann::json object = nlohmann::json::object();
    if (t != nullptr) {
      std::vector<std::pair<const toml::key*, const toml::node*>> items;
      for (auto&& [k, v] : *t) items.emplace_back(&k, &v);
      std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
        const auto& pa = a.first->source().begin;
        const auto& pb = b.first->source().begin;
        return std::make_tuple(pa.line == 0, pa.line, pa.column) <
               std::make_tuple(pb.line == 0, pb.line, pb.column);
      });
      if (node.wildcard != npos) cfg.names_[path];  // present, even if empty
      for (const auto& [k, v] : items) {
        const std::string key(k->str());
        const std::string child_path = join(path, key);
        const Location loc = located(k->source(), child_path);
        std::size_t child = npos;
        for (const auto& [name, index] : node.children) {
          if (name == key) child = index;
        }
        const bool by_wildcard = child == npos && node.wildcard != npos;
        if (by_wildcard) child = node.wildcard;
        if (child == npos) {
          unknown_key(node, key, *v, child_path, loc);
          continue;
        }
        if (by_wildcard) {
          if (key.empty() || key.find('.') != std::string::npos) {
            problems.add(
                loc, child_path,
                fmt::format("the name {} must be non-empty and contain no '.'", quote(key)));
            continue;
          }
          cfg.names_[path].push_back(key);
        }
        if (auto j = visit(child, *v, child_path, loc)) object[key] = std::move(*j);
      }
    }
    for (const auto& [key, child] : node.children) {
      if (t != nullptr && t->contains(key)) continue;
      if (auto j = visit_absent(child, join(path, key), here)) object[key] = std::move(*j);
    }
    return object;
  }

  std::optional<nlohmann::json> visit(std::size_t node_index, const toml::node& v,
                                      const std::string& path, const Location& loc) {
    const Schema::Node& node = schema.nodes()[node_index];
    const Entry* e = entry_of(node_index);
    if (e != nullptr && e->kind != Kind::table) {
      std::vector<std::string> messages;
      std::optional<Value> value = check_value(*e, v, messages);
      for (std::string& m : messages) problems.add(loc, path, std::move(m));
      if (!value) return std::nullopt;
      nlohmann::json j = to_json(*value);
      cfg.values_[path] = Config::Stored{e->kind, std::move(*value), loc};
      return j;
    }
    if (node.element != npos) {  // an array of tables
      const toml::array* a = v.as_array();
      if (a == nullptr || !(a->empty() || a->is_array_of_tables())) {
        problems.add(
            loc, path,
            fmt::format("expected {}, found {}", table_expected(node_index, path), found_text(v)));
        return std::nullopt;
      }
      cfg.tables_[path] = loc;
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table& element = *a->get(i)->as_table();
        const std::string element_path = join(path, std::to_string(i));
        const Location element_loc = located(element.source(), element_path);
        cfg.tables_[element_path] = element_loc;
        list.push_back(walk_table(&element, node.element, element_path, element_loc));
      }
      cfg.counts_[path] = a->size();
      check_count(node_index, a->size(), path, loc);
      return list;
    }
    const toml::table* t = v.as_table();
    if (t == nullptr) {
      problems.add(
          loc, path,
          fmt::format("expected {}, found {}", table_expected(node_index, path), found_text(v)));
      return std::nullopt;
    }
    cfg.tables_[path] = loc;
    nlohmann::json object = walk_table(t, node_index, path, loc);
    if (node.wildcard != npos) check_count(node_index, cfg.names_[path].size(), path, loc);
    return object;
  }

  static Config parse(std::string_view toml_text, std::string_view display_name,
                      const Schema& schema, const std::vector<std::string>& overrides);

  std::optional<nlohmann::json> visit_absent(std::size_t node_index, const std::string& path,
                                             const Location& here) {
    const Schema::Node& node = schema.nodes()[node_index];
    const Entry* e = entry_of(node_index);
    if (e != nullptr && e->kind != Kind::table) {
      if (e->requirement == Requirement::required) {
        problems.add(here, path,
                     fmt::format("missing required key; expected {}{} ({})", expected_text(*e),
                                 e->unit.empty() ? "" : " [" + e->unit + "]", e->doc));
      } else if (e->requirement == Requirement::defaulted) {
        cfg.values_[path] =
            Config::Stored{e->kind, *e->default_val, Location{std::string(kDefault), 0, 0}};
        return to_json(*e->default_val);
      }
      return std::nullopt;
    }
    if (e != nullptr) {  // a declared table: when absent, its whole subtree is absent
      if (e->requirement == Requirement::required) {
        problems.add(here, path,
                     fmt::format("missing required table; expected {} ({})",
                                 table_expected(node_index, path), e->doc));
      }
      return std::nullopt;
    }
    if (node.element != npos) return std::nullopt;  // an implicit array of tables: no elements
    nlohmann::json object = walk_table(nullptr, node_index, path, here);
    if (object.empty()) return std::nullopt;
    return object;
  }
};

namespace {

struct Override {
  std::string text;
  std::vector<std::string> segments;
  toml::table holder;  // the value, under the key "value"
};

std::optional<Override> parse_override(const std::string& text, Problems& problems) {
  const Location here{std::string(kCommandLine), 0, 0};
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    problems.add(here, "", fmt::format("malformed override '{}': expected key.path=value", text));
    return std::nullopt;
  }
  const std::string_view key = trim(std::string_view(text).substr(0, eq));
  const std::string_view value = trim(std::string_view(text).substr(eq + 1));
  if (key.empty()) {
    problems.add(here, "", fmt::format("malformed override '{}': the key is empty", text));
    return std::nullopt;
  }
  Override o;
  o.text = text;
  for (const std::string& seg : split_path(key)) {
    const std::string_view s = trim(seg);
    if (s.empty()) {
      problems.add(here, std::string(key),
                   fmt::format("malformed override '{}': empty part in the key", text));
      return std::nullopt;
    }
    o.segments.emplace_back(s);
  }
  if (value.empty()) {
    problems.add(
        here, std::string(key),
        fmt::format(
            "malformed override '{}': the value is empty (write key=\"\" for an empty string)",
            text));
    return std::nullopt;
  }
  bool parsed = false;
  try {
    const std::string document = fmt::format("value = {}", value);
    toml::table t = toml::parse(std::string_view(document), std::string_view("--set"));
    if (t.size() == 1 && t.contains("value")) {
      o.holder = std::move(t);
      parsed = true;
    }
  } catch (const toml::parse_error&) {
    parsed = false;
  }
  if (!parsed) o.holder.insert_or_assign("value", std::string(value));
  return o;
}

std::string joined(const std::vector<std::string>& segments, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out = join(out, segments[i]);
  return out;
}

void apply_override(toml::table& root, const Override& o, Problems& problems) {
  const Location here{std::string(kCommandLine), 0, 0};
  const std::string key = joined(o.segments, o.segments.size());
  const toml::node& value = *o.holder.get("value");
  toml::node* at = &root;
  for (std::size_t i = 0; i < o.segments.size(); ++i) {
    const std::string& seg = o.segments[i];
    const bool last = i + 1 == o.segments.size();
    if (toml::table* t = at->as_table()) {
      if (last) {
        value.visit([&](const auto& v) { t->insert_or_assign(seg, v); });
        return;
      }
      toml::node* child = t->get(seg);
      if (child == nullptr) child = &t->insert(seg, toml::table{}).first->second;
      at = child;
    } else if (toml::array* a = at->as_array(); a != nullptr && parse_index(seg)) {
      const std::size_t index = *parse_index(seg);
      if (index >= a->size()) {
        problems.add(here, key,
                     fmt::format("cannot set '{}': '{}' has {}", o.text, joined(o.segments, i),
                                 plural(a->size(), "element", "elements")));
        return;
      }
      if (last) {
        value.visit([&](const auto& v) {
          a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(index), v);
        });
        return;
      }
      at = a->get(index);
    } else {
      problems.add(here, key,
                   fmt::format("cannot set '{}': '{}' is {}, not a table", o.text,
                               joined(o.segments, i), found_text(*at)));
      return;
    }
  }
}

// A TOML node as JSON (the kinds a case holds: tables, arrays, numbers, booleans, strings).
nlohmann::json node_json(const toml::node& node) {
  if (const toml::table* t = node.as_table()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, value] : *t) j[std::string(key.str())] = node_json(value);
    return j;
  }
  if (const toml::array* a = node.as_array()) {
    nlohmann::json j = nlohmann::json::array();
    for (const toml::node& value : *a) j.push_back(node_json(value));
    return j;
  }
  if (auto v = node.value_exact<std::int64_t>()) return *v;
  if (auto v = node.value_exact<double>()) return *v;
  if (auto v = node.value_exact<bool>()) return *v;
  if (auto v = node.value_exact<std::string>()) return *v;
  return nlohmann::json();  // dates and times: no case key takes one
}

}  // namespace

Config parse_case_string(std::string_view toml_text, std::string_view display_name,
                         const Schema& schema, const std::vector<std::string>& overrides) {
  return ConfigBuilder::parse(toml_text, display_name, schema, overrides);
}

Config ConfigBuilder::parse(std::string_view toml_text, std::string_view display_name,
                            const Schema& schema, const std::vector<std::string>& overrides) {
  Problems problems{std::string(display_name)};
  Config cfg;
  cfg.schema_ = schema;
  cfg.file_ = std::string(display_name);

  toml::table document;
  bool syntax_ok = true;
  try {
    document = toml::parse(toml_text, display_name);
  } catch (const toml::parse_error& err) {
    syntax_ok = false;
    problems.add(Location{cfg.file_, err.source().begin.line, err.source().begin.column}, "",
                 fmt::format("TOML syntax error: {}", err.description()));
  }

  std::vector<Override> parsed;
  for (const std::string& text : overrides) {
    if (auto o = parse_override(text, problems)) parsed.push_back(std::move(*o));
  }
  if (!syntax_ok) problems.throw_if_any();

  ConfigBuilder builder{schema, cfg, problems, {}};
  for (const Override& o : parsed) {
    apply_override(document, o, problems);
    builder.override_paths.push_back(joined(o.segments, o.segments.size()));
  }
  cfg.resolved_ = builder.walk_table(&document, 0, "", Location{cfg.file_, 0, 0});
  cfg.given_ = node_json(document);
  problems.sort_by_location();
  problems.throw_if_any();
  return cfg;
}

Config parse_case_file(const std::string& path, const Schema& schema,
                       const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw UserError(
        fmt::format("cannot read case file '{}': {}", path,
                    std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw UserError(fmt::format("cannot read case file '{}'", path));
  return parse_case_string(text.str(), path, schema, overrides);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

}  // namespace cobeam::config
