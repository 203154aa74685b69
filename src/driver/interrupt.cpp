#include "grainshock/driver/interrupt.hpp"

#include <csignal>

namespace grainshock {

namespace {

volatile std::sig_atomic_t g_pending = 0;

extern "C" void request_stop(int signal) {
  g_pending = signal;
  std::signal(signal, SIG_DFL);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

int pending_interrupt() { return static_cast<int>(g_pending); }

}  // namespace grainshock
