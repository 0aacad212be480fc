#pragma once
// SIGINT and SIGTERM: the handler only records the signal; the work notices it at safe points
// (between trials and stages, while waiting for a worker or a child program) and unwinds with
// Interrupted, so every temporary is removed by its owner's destructor on the way out and
// main() returns 128 + the signal (130, 143). No exit() below main (DEVELOPERS.md).

namespace quadwalk {

// Thrown at a safe point after SIGINT or SIGTERM. Deliberately not a std::exception: the
// handlers that turn a fault into a failed trial (`catch (const std::exception&)`) must let it
// through, and every `catch (...)` rethrows it.
struct Interrupted {
  int signal = 0;
};

// Installs the recording handler for SIGINT and SIGTERM (SA_RESTART: a file write is never cut
// short by it; poll() still returns EINTR, which is where the waiting loops look).
void install_interrupt_handlers();

// The signal received (SIGINT or SIGTERM), or 0.
int interrupt_signal();

// Throws Interrupted when a signal was received.
void throw_if_interrupted();

// The exit status of a process stopped by `signal`: 128 + signal, as a shell reports it.
int interrupted_exit_status(int signal);

}  // namespace quadwalk
