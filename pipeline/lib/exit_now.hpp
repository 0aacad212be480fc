#pragma once

// Ending the process without the C++ and HDF5 tear-down.
//
// Returning from main runs every static destructor and HDF5's atexit handler, which walks and
// frees its ID tables and free lists: ~2 ms of every run on the benchmark machine, after all
// work is done and every file is closed (docs/performance.md). exit_now flushes the C and C++
// streams and ends the process at once. Sanitizer builds exit normally, so that
// LeakSanitizer still checks at exit.

namespace quadwalk {

// Call only when every file quadwalk wrote is closed (the commands close theirs before they
// return). Flushes std::cout, std::cerr, std::clog and every C stdio stream, then ends the
// process with `code`.
[[noreturn]] void exit_now(int code);

// True in sanitizer builds, where exit_now runs the normal exit (static destructors, atexit
// handlers, LeakSanitizer's check).
bool exit_now_runs_teardown();

}  // namespace quadwalk
