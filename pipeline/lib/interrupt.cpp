#include "pipeline/lib/interrupt.hpp"

#include <csignal>

namespace quadwalk {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void record_signal(int sig) {
  // The first signal wins: a second Ctrl-C while cleaning up changes nothing.
  if (g_signal == 0) g_signal = sig;
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = record_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() {
  return g_signal;
}

void throw_if_interrupted() {
  if (const int sig = g_signal) throw Interrupted{sig};
}

int interrupted_exit_status(int signal) {
  return 128 + signal;
}

}  // namespace quadwalk
