#include "core/signals.hpp"

#include <csignal>

namespace sslkit {
namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }
}  // namespace

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking reads return EINTR so loops can stop
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}
bool stop_requested() { return g_stop != 0; }
void request_stop() { g_stop = 1; }
void reset_stop() { g_stop = 0; }

}  // namespace sslkit
