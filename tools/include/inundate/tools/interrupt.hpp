#pragma once
// SIGINT / SIGTERM as a stop request that the run loop polls between steps.
//
// The request flag is the one piece of process-level state in tools/: a signal handler can only talk to
// the program through a global `volatile std::sig_atomic_t`. Only one InterruptGuard should be alive at a
// time (run_scenario() holds one for the length of a run); it is not meant for concurrent runs.
namespace inundate::tools {

// Installs handlers for SIGINT and SIGTERM and clears any earlier request; the destructor puts the
// previous handlers back. A signal that was ignored at that point (nohup, a background job of a script)
// stays ignored. A second signal while a request is pending gets the default action (the process ends at
// once), so a run that does not stop can still be killed with a second Ctrl-C.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

bool interrupt_requested();
// The signal that asked to stop (SIGINT or SIGTERM); 0 when none did (or request_interrupt() was used).
int interrupt_signal();
// The same as receiving a signal, without one (for embedders and tests).
void request_interrupt();
void clear_interrupt();

}  // namespace inundate::tools
