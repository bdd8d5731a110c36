// SIGINT and SIGTERM as a request to stop: a service's loop asks requested() and finishes its
// current step (publishes what it has, marks the end of a stream) instead of dying mid-write.
// The process has one owner, which passes it to whatever loop has to look at it.
#pragma once

#include <string>

#include "showme/core/error.hpp"

namespace showme {

// A signal asked the program to stop and it did, keeping only what was complete. A main exits
// with 128 + the signal's number: 130 for Ctrl-C (SIGINT), 143 for SIGTERM.
class InterruptedError : public Error {
 public:
  InterruptedError(const std::string& what, int signal_number) : Error(what), signal_number_(signal_number) {}
  [[nodiscard]] int signal_number() const noexcept { return signal_number_; }
  [[nodiscard]] int exit_status() const noexcept { return 128 + signal_number_; }

 private:
  int signal_number_;
};

// Installs the handlers when constructed and restores the previous ones when destroyed. One at a
// time per process (constructing a second throws showme::Error).
class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  [[nodiscard]] bool requested() const noexcept;
  // The signal that asked (SIGINT or SIGTERM), 0 when none did.
  [[nodiscard]] int signal_number() const noexcept;
  // "SIGINT" or "SIGTERM" for messages; empty when none asked.
  [[nodiscard]] const char* signal_name() const noexcept;
  // Throws InterruptedError "interrupted by <signal> <while>" when a signal asked; call it
  // between the steps of a job that must not go on.
  void throw_if_requested(const std::string& while_doing) const;
};

}  // namespace showme
