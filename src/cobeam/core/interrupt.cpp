#include "cobeam/core/interrupt.hpp"

#include <csignal>

namespace cobeam {
namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void on_signal(int signal_number) {
  requested = signal_number;
  std::signal(signal_number, SIG_DFL);  // a second one stops the process
}

}  // namespace

InterruptGuard::InterruptGuard() {
  requested = 0;
  previous_int_ = std::signal(SIGINT, on_signal);
  previous_term_ = std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_ == SIG_ERR ? SIG_DFL : previous_int_);
  std::signal(SIGTERM, previous_term_ == SIG_ERR ? SIG_DFL : previous_term_);
}

int interrupt_signal() { return requested; }
void request_interrupt(int signal_number) { requested = signal_number; }
void clear_interrupt() { requested = 0; }

}  // namespace cobeam
