#pragma once
// Error classes. UserError is a mistake in the input (case file, packing file, CLI); it is caught in
// app/cobeam.cpp, printed without a stack trace, and gives exit code 2. COBEAM_VERIFY guards
// internal invariants (always on) and names the function, file and line.
#include <sstream>
#include <stdexcept>
#include <string>

namespace cobeam {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped by a signal (or --stop-at-step) after writing a checkpoint: exit code 4.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace cobeam

#define COBEAM_VERIFY(cond, msg)                                                            \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::ostringstream cobeam_verify_os_;                                                 \
      cobeam_verify_os_ << "internal check failed: " #cond ": " << msg << " (in "           \
                        << __func__ << ", " << __FILE__ << ":" << __LINE__ << ")";          \
      throw ::cobeam::InternalError(cobeam_verify_os_.str());                               \
    }                                                                                       \
  } while (false)
