#include "inundate/tools/interrupt.hpp"

#include <csignal>

namespace inundate::tools {
namespace {

// The process-level state documented in interrupt.hpp: 0 = no request, -1 = request_interrupt(),
// otherwise the signal number.
volatile std::sig_atomic_t g_request = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_request != 0) {  // second request: give up on the orderly stop
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_request = sig;
}

struct sigaction g_previous_int;
struct sigaction g_previous_term;

}  // namespace

InterruptGuard::InterruptGuard() {
  g_request = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART needed: the loop polls the flag between steps
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
  // A signal ignored when we started (nohup, a background job of a script) stays ignored.
  if (g_previous_int.sa_handler == SIG_IGN) sigaction(SIGINT, &g_previous_int, nullptr);
  if (g_previous_term.sa_handler == SIG_IGN) sigaction(SIGTERM, &g_previous_term, nullptr);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

bool interrupt_requested() { return g_request != 0; }
int interrupt_signal() { return g_request > 0 ? static_cast<int>(g_request) : 0; }
void request_interrupt() {
  if (g_request == 0) g_request = -1;
}
void clear_interrupt() { g_request = 0; }

}  // namespace inundate::tools
