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
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

int interrupt_signal() { return requested; }
void request_interrupt(int signal_number) { requested = signal_number; }
void clear_interrupt() { requested = 0; }

}  // namespace cobeam
