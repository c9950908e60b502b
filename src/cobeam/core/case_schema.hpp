#pragma once
// Declare, then parse: a generic, schema-driven reader for TOML case files.
//
// A Schema is a list of Entries. Each entry has a dotted key path, a kind, an SI unit (for the
// docs only), one doc sentence, a requirement (required, optional, or a default value) and
// optional checks (numeric range, allowed choices, array lengths). The same schema drives
// validation, the generated Markdown reference (docs/input.md) and the resolved case written
// back out. This file knows nothing about DEM physics; cobeam's keys are declared elsewhere.
//
// Path segments: a literal key, "*" (any key of a table: user-named entries such as
// "materials.*.density"), or "[]" (each element of an array of tables:
// "phases.inclusions.[].radius"). Concrete paths, as used by Config, spell the name or the 0-based
// index instead: "materials.silica.density", "phases.inclusions.0.radius".
//
// Parsing collects every problem (syntax, unknown key, wrong type, missing key, out of range,
// wrong length) and throws one cobeam::UserError that lists them all, one per line:
//   invalid case file 'case.toml' (2 problems):
//   case.toml:12:3: dynamics.safety_factor: expected a number in (0, 1], found 1.5
//   case.toml:14:1: dynamcs: unknown table; did you mean 'dynamics'?
//
// Tables. A table that no entry declares is implicit: it may be absent, its defaults still apply
// and its required keys are still required. A table declared with table(...) is optional unless
// marked required(); when an optional declared table is absent its whole subtree is absent (no
// defaults, no required keys). For a wildcard table or an array of tables, min_length(n) on its
// table(...) entry asks for at least n named entries or elements.
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace cobeam::config {

enum class Kind {
  real,          // a number; a TOML integer is accepted
  integer,       // a TOML integer; a float is an error
  boolean,       // true or false
  string,        // any string
  choice,        // one of a fixed list of strings
  real_array,    // an array of numbers
  real_table,    // an array of arrays of numbers, e.g. [[0, 0], [1e-3, 10]]
  real_or_auto,  // a number (range-checked) or exactly the string "auto"
  // A table, a wildcard table ("x.*...") or an array of tables ("x.[]..."): documents it, and
  // can make it required or ask for a minimum number of entries.
  table,
};

std::string_view to_string(Kind kind);

// A value as stored in a Config or given as a default. Reals are double, integers std::int64_t;
// real_or_auto holds a double or the string "auto".
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                           std::vector<std::vector<double>>>;

struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

enum class Requirement { unspecified, required, optional, defaulted };

struct Entry {
  std::string path;
  Kind kind = Kind::real;
  std::string unit;  // SI unit, documentation only ("s", "Pa", "1/K", "" for none)
  std::string doc;   // one sentence
  Requirement requirement = Requirement::unspecified;  // Schema::add refuses unspecified
  std::optional<Value> default_val;
  std::optional<Bound> lower, upper;        // numbers; for arrays and tables: every element
  std::vector<std::string> choices;         // choice only
  std::optional<std::size_t> exact_length;  // real_array, real_table (rows)
  std::optional<std::size_t> least_length;  // real_array, real_table (rows); table: entries
  std::optional<std::size_t> row_len;       // real_table only
  bool file_path = false;                   // string: a file, relative to the case file's folder

  // --- builders (each returns *this) ---
  Entry& required();
  Entry& optional();  // optional without default: Config::has() tells whether it was given
  Entry& default_value(double v);
  template <std::integral T>
  requires(!std::same_as<T, bool>) Entry& default_value(T v) {
    return set_default(Value{static_cast<std::int64_t>(v)});
  }
  Entry& default_value(bool v);
  Entry& default_value(const char* v);
  Entry& default_value(std::string v);
  Entry& default_value(std::initializer_list<double> v);
  Entry& default_value(std::vector<double> v);
  Entry& default_value(std::vector<std::vector<double>> v);

  Entry& min(double v);                            // v <= x
  Entry& min_exclusive(double v);                  // v <  x
  Entry& max(double v);                            // x <= v
  Entry& max_exclusive(double v);                  // x <  v
  Entry& range(double lo, double hi);              // [lo, hi]
  Entry& range_open(double lo, double hi);         // (lo, hi)
  Entry& range_open_closed(double lo, double hi);  // (lo, hi]
  Entry& range_closed_open(double lo, double hi);  // [lo, hi)
  Entry& positive();                               // (0, inf)
  Entry& non_negative();                           // [0, inf)

  Entry& length(std::size_t n);      // arrays: exactly n elements; real_table: exactly n rows
  Entry& min_length(std::size_t n);  // arrays/real_table: at least n; table: at least n entries
  Entry& non_empty();                // min_length(1)
  Entry& row_length(std::size_t n);  // real_table: every row has n numbers
  Entry& relative_to_case_file();    // string: a file path, read relative to the case file

 private:
  Entry& set_default(Value v);
};

// --- entry factories ---
Entry real(std::string path, std::string unit, std::string doc);
Entry integer(std::string path, std::string unit, std::string doc);
Entry boolean(std::string path, std::string doc);
Entry string(std::string path, std::string doc);
Entry choice(std::string path, std::vector<std::string> choices, std::string doc);
Entry real_array(std::string path, std::string unit, std::string doc);
Entry real_table(std::string path, std::string unit, std::string doc);
Entry real_or_auto(std::string path, std::string unit, std::string doc);
Entry table(std::string path, std::string doc);

class Schema {
 public:
  // Adds one entry. A malformed declaration (bad path, duplicate, no requirement, default of the
  // wrong kind or outside the range, range on a non-number...) is a cobeam::InternalError.
  Schema& add(Entry entry);

  // The entry that governs `path`. `path` may be concrete ("materials.silica.density",
  // "phases.inclusions.0.radius") or a pattern ("materials.*.density"). Literal keys take
  // precedence over "*". nullptr when no entry matches (implicit tables included).
  const Entry* find(std::string_view path) const;

  const std::vector<Entry>& entries() const { return entries_; }

  // Every entry as Markdown tables, one per top-level section (docs/input.md).
  std::string markdown_reference() const;

  // Implementation detail, public only for the parser in case_schema.cpp.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  struct Node {
    std::size_t entry = npos;  // index into entries_, or npos for an implicit table
    std::vector<std::pair<std::string, std::size_t>> children;  // literal key -> node index
    std::size_t wildcard = npos;                                // "*" child
    std::size_t element = npos;                                 // "[]" child
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  // Node for a concrete or pattern path; npos if none. Node 0 is the root.
  std::size_t node_at(std::string_view path) const;

 private:
  std::vector<Entry> entries_;
  std::vector<Node> nodes_{Node{}};
};

struct Location {
  std::string file;      // display name; "command line --set"; "default"
  std::size_t line = 0;  // 1-based; 0 when there is no position (whole file, default, --set)
  std::size_t column = 0;
  // "case.toml:12:3", or just the file (or "default", "command line --set") without a line.
  std::string to_string() const;
};

struct Problem {
  Location where;
  std::string path;  // may be empty
  std::string message;
  std::string to_string() const;  // "case.toml:12:3: dynamics.dt: expected ..., found ..."
};

// Collects problems and throws them as one UserError. Used by the parser and by cross-field checks
// after parsing: Problems p(config.file()); p.add(config.where(k), k, "..."); p.throw_if_any();
class Problems {
 public:
  Problems() = default;
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(Location where, std::string path, std::string message);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Problem>& items() const { return items_; }
  // Orders the problems as a reader of the file meets them: by line and column in the file, then
  // those about the whole file, then those from the command line; otherwise in the order added.
  void sort_by_location();
  // "invalid case file 'case.toml' (2 problems):" followed by one problem per line.
  std::string message() const;
  void throw_if_any() const;  // throws cobeam::UserError(message()) unless empty

 private:
  std::string file_;
  std::vector<Problem> items_;
};

// The validated case. Paths are concrete. Getters for a key that is absent, undeclared or of
// another kind throw cobeam::InternalError: that is a bug in the caller, not in the input.
class Config {
 public:
  Config() = default;

  // Given by the user or defaulted (keys), or present (tables, array elements).
  bool has(std::string_view path) const;

  double real(std::string_view path) const;  // real; real_or_auto when not "auto"
  std::int64_t integer(std::string_view path) const;
  bool boolean(std::string_view path) const;
  const std::string& string(std::string_view path) const;               // string and choice
  std::vector<double> reals(std::string_view path) const;               // real_array
  std::vector<std::vector<double>> table(std::string_view path) const;  // real_table
  bool is_auto(std::string_view path) const;                            // real_or_auto only

  // Keys of a wildcard table in file order (keys set only by --set come last); empty if absent.
  std::vector<std::string> names(std::string_view table_path) const;
  // Number of elements of an array of tables; 0 if absent.
  std::size_t count(std::string_view array_path) const;

  // Where a key (or table) was set: file:line:column, "command line --set" or "default". For an
  // absent key, the location of the nearest enclosing table that is present (or the file).
  Location where(std::string_view path) const;

  // The whole case with every default applied, as nested JSON objects; arrays of tables are
  // JSON arrays, real_or_auto keys hold a number or "auto".
  const nlohmann::json& resolved() const { return resolved_; }
  // The values as written, with the overrides applied and no defaults: a case file of the same
  // meaning (resolved() also holds the defaults of components the case does not choose).
  const nlohmann::json& given() const { return given_; }
  const std::string& file() const { return file_; }
  const Schema& schema() const { return schema_; }

 private:
  friend struct ConfigBuilder;
  struct Stored {
    Kind kind = Kind::real;
    Value value;
    Location where;
  };
  const Stored& stored(std::string_view path, std::string_view getter) const;

  Schema schema_;
  std::string file_;
  std::map<std::string, Stored, std::less<>> values_;
  std::map<std::string, Location, std::less<>> tables_;
  std::map<std::string, std::vector<std::string>, std::less<>> names_;
  std::map<std::string, std::size_t, std::less<>> counts_;
  nlohmann::json resolved_ = nlohmann::json::object();
  nlohmann::json given_ = nlohmann::json::object();
};

// Reads and validates a case file. `overrides` are "key.path=value" strings from --set; the value
// is read as a TOML value (unquoted text that is no TOML value is taken as a string) and replaces
// or inserts the key before validation. Throws cobeam::UserError listing every problem.
Config parse_case_file(const std::string& path, const Schema& schema,
                       const std::vector<std::string>& overrides = {});
Config parse_case_string(std::string_view toml_text, std::string_view display_name,
                         const Schema& schema, const std::vector<std::string>& overrides = {});

// Optimal-string-alignment edit distance (a swap of two neighbours counts as one edit).
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace cobeam::config
