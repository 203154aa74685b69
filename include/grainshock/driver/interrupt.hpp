#pragma once
// SIGINT and SIGTERM ask the run to stop between steps, so that no output
// file is cut in the middle; a second signal ends the process at once.
#include "grainshock/core/error.hpp"

namespace grainshock {

void install_interrupt_handlers();
// The signal that asked the run to stop, or 0.
int pending_interrupt();

// Thrown by the run loop when a signal asked it to stop.
class Interrupted : public RunError {
 public:
  Interrupted(int signal, const std::string& message) : RunError(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace grainshock
