// The compiled half of the Python package `cobeam` (python/cobeam/ is the other): reading and
// checking cases, their TOML text, and the bindings of python_run.cpp. JSON text carries dicts both
// ways (Python's json module and nlohmann::json), so the module needs no converter of its own.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "case_text.hpp"
#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/io/case_reader.hpp"
#include "python_run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace cobeam::python {
namespace {

// The name a case given as text (from a dict) carries in its messages; without a '/' in it, its
// relative paths are read from the working directory.
constexpr const char* kDictCaseName = "case (dict)";

// The case, read from its file or its text, with the overrides: its schema only (types, ranges,
// names), or also the cross-field checks and the translation a run does (full).
config::Config read_case(const std::optional<std::string>& file, const std::optional<std::string>& text,
                         const std::vector<std::string>& overrides, bool full) {
  return as_case_error([&] {
    if (full)
      return file ? io::read_run_case(*file, overrides).config
                  : io::read_run_case_string(*text, kDictCaseName, overrides).config;
    return file ? config::parse_case_file(*file, io::run_case_schema(), overrides)
                : config::parse_case_string(*text, kDictCaseName, io::run_case_schema(), overrides);
  });
}

// The case as a file that reads the same from any folder: every path relative to the case file
// (given, or a default that applies) made absolute from `base`, the folder it was relative to.
void write_standalone_case(const std::string& text, const std::vector<std::string>& overrides,
                           const std::string& base, const std::string& out_path) {
  const config::Config c = read_case(std::nullopt, text, overrides, false);
  const nlohmann::json& resolved = c.resolved();
  nlohmann::json given = c.given();
  for (const config::Entry& e : io::run_case_schema().entries()) {
    if (!e.file_path) continue;
    COBEAM_VERIFY(e.path.find('*') == std::string::npos && e.path.find("[]") == std::string::npos,
                  "a file path key inside a named table: " << e.path);
    std::string pointer = "/" + e.path;
    for (char& ch : pointer)
      if (ch == '.') ch = '/';
    const nlohmann::json::json_pointer at(pointer);
    if (resolved.contains(at) && resolved[at].is_string()) {
      const fs::path p(resolved[at].get<std::string>());
      given[at] = p.is_relative() ? (fs::absolute(base) / p).lexically_normal().string() : p.string();
    }
  }
  write_file_atomically(out_path, toml_document(given));
}

}  // namespace
}  // namespace cobeam::python

PYBIND11_MODULE(_cobeam, m) {
  using namespace cobeam::python;
  m.doc() = "cobeam's compiled core; use the package `cobeam`, not this module";
  m.attr("__version__") = COBEAM_VERSION;
  m.attr("git_commit") = COBEAM_GIT_COMMIT;

  static py::exception<cobeam::UserError> error(m, "Error", PyExc_RuntimeError);
  static py::exception<CaseError> case_error(m, "CaseError", error.ptr());
  static py::exception<cobeam::RunInterrupted> interrupted(m, "RunInterrupted", PyExc_KeyboardInterrupt);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CaseError& e) {
      PyErr_SetString(case_error.ptr(), e.what());
    } catch (const cobeam::UserError& e) {
      PyErr_SetString(error.ptr(), e.what());
    } catch (const cobeam::RunInterrupted& e) {
      PyErr_SetString(interrupted.ptr(), e.what());
    }
  });

  m.def(
      "resolved_case",
      [](std::optional<std::string> file, std::optional<std::string> text, const std::vector<std::string>& overrides,
         bool full, bool defaults) {
        const cobeam::config::Config c = read_case(file, text, overrides, full);
        return (defaults ? c.resolved() : c.given()).dump();
      },
      py::arg("file"), py::arg("text"), py::arg("overrides"), py::arg("full"), py::arg("defaults"),
      "The case as given (or with every default applied), as JSON text; CaseError lists every problem");
  m.def(
      "toml_document",
      [](const std::string& json) { return as_case_error([&] { return toml_document(nlohmann::json::parse(json)); }); },
      "TOML text of a case given as JSON text");
  m.def(
      "toml_literal", [](const std::string& json) { return toml_literal(nlohmann::json::parse(json)); },
      "The TOML literal of one value given as JSON text, as --set takes it");
  m.def("write_standalone_case", &write_standalone_case, py::arg("text"), py::arg("overrides"), py::arg("base"),
        py::arg("out_path"), "Writes the case (text and overrides) as a file that reads the same from any folder");
  bind_runs(m);
}
