#pragma once
// Runs, packings and calibrations for the Python module: the GIL released while they compute, a
// Python progress callback heard at most every `interval` seconds, and Ctrl-C: an explicit run
// stops at a checkpoint (RunInterrupted), a static run after its increment.
#include <pybind11/pybind11.h>

#include "cobeam/core/error.hpp"

namespace cobeam::python {

/// A problem in a case (the schema's or the cross-field checks'): Python's cobeam.CaseError.
class CaseError : public UserError {
 public:
  using UserError::UserError;
};

/// `read()` (a case reader), its UserError thrown on as the CaseError it is.
template <class Read>
auto as_case_error(Read&& read) {
  try {
    return read();
  } catch (const UserError& e) {
    throw CaseError(e.what());
  }
}

void bind_runs(pybind11::module_& m);

}  // namespace cobeam::python
