#include "train/stop_request.hpp"

#include <csignal>

namespace vn::host {
namespace {

volatile std::sig_atomic_t g_signal = 0;

void on_signal(int signal) { g_signal = signal; }

}  // namespace

void watch_for_stop_signals(bool interrupt_waits) {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | (interrupt_waits ? 0 : SA_RESTART);  // a second signal: its default action
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stop_signal() { return g_signal; }

}  // namespace vn::host
