#include "inundate/tools/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <mutex>

namespace inundate::tools {
namespace {

// The process-level state documented in interrupt.hpp: 0 = no request, -1 = request_interrupt(),
// otherwise the signal number.
// A lock-free atomic rather than `volatile sig_atomic_t`: it is also read by the worker threads of a batch.
std::atomic<int> g_request{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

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
// Guards alive (any thread); the handlers are installed while it is > 0. Never touched by the handler.
std::mutex g_guard_mutex;
int g_guards = 0;

}  // namespace

InterruptGuard::InterruptGuard() {
  const std::lock_guard<std::mutex> lock(g_guard_mutex);
  if (g_guards++ > 0) return;  // nested or concurrent: the outermost guard's handlers serve this one too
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
  const std::lock_guard<std::mutex> lock(g_guard_mutex);
  if (--g_guards > 0) return;
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

bool interrupt_requested() { return g_request != 0; }
int interrupt_signal() {
  const int r = g_request;
  return r > 0 ? r : 0;
}
void request_interrupt() {
  int none = 0;
  g_request.compare_exchange_strong(none, -1);
}
void clear_interrupt() { g_request = 0; }

}  // namespace inundate::tools
