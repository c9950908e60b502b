#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run's time loop: while an InterruptGuard lives, the first
// such signal only raises a flag, which the loop reads after each step (it then writes a
// checkpoint and stops); the handler also restores the default action, so a second signal stops
// the process at once, as usual. The guard clears the flag when it starts and gives back the
// handlers it found when it ends (an embedding interpreter keeps its own Ctrl-C).
namespace cobeam {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

/// The signal that asked to stop (0: none yet).
int interrupt_signal();
/// Raises the flag as a signal would (tests, and a step budget such as --stop-at-step).
void request_interrupt(int signal_number);
void clear_interrupt();

}  // namespace cobeam
