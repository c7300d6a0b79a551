#pragma once
// SIGINT / SIGTERM as a stop request that the run loop polls between steps.
//
// The request flag is the one piece of process-level state in tools/: a signal handler can only talk to
// the program through a global `volatile std::sig_atomic_t`. Guards nest and may be held by several
// threads at once (concurrent run_scenario() calls of `inundate batch`): the outermost guard installs the
// handlers and clears any earlier request, inner guards only share the one flag, and the last guard to go
// puts the previous handlers back. A batch holds a guard for its whole length, so that a signal during the
// batch stops every running case and is not cleared by a case that starts afterwards.
namespace inundate::tools {

// The outermost guard installs handlers for SIGINT and SIGTERM and clears any earlier request; the
// destructor of the last guard puts the previous handlers back. A signal that was ignored at that point (nohup, a background job of a script)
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
