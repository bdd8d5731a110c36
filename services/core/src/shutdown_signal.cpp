#include "showme/core/shutdown_signal.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>

#include "showme/core/error.hpp"

namespace showme {
namespace {

// A signal handler may only touch lock-free atomics.
std::atomic<int> g_signal{0};
std::atomic<bool> g_installed{false};
struct sigaction g_previous_interrupt {};
struct sigaction g_previous_terminate {};

extern "C" void record_signal(int number) { g_signal.store(number); }

}  // namespace

ShutdownSignal::ShutdownSignal() {
  if (g_installed.exchange(true)) throw Error("a ShutdownSignal is already installed in this process");
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a blocking call returns EINTR so the loop gets to look at requested().
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &g_previous_interrupt);
  sigaction(SIGTERM, &action, &g_previous_terminate);
}

ShutdownSignal::~ShutdownSignal() {
  sigaction(SIGINT, &g_previous_interrupt, nullptr);
  sigaction(SIGTERM, &g_previous_terminate, nullptr);
  g_installed.store(false);
}

bool ShutdownSignal::requested() const noexcept { return g_signal.load() != 0; }
int ShutdownSignal::signal_number() const noexcept { return g_signal.load(); }

const char* ShutdownSignal::signal_name() const noexcept {
  switch (g_signal.load()) {
    case 0:
      return "";
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

void ShutdownSignal::throw_if_requested(const std::string& while_doing) const {
  if (requested()) {
    throw InterruptedError(fmt::format("interrupted by {} {}", signal_name(), while_doing), signal_number());
  }
}

}  // namespace showme
