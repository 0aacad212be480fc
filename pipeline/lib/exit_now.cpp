#include "pipeline/lib/exit_now.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "pipeline/lib/sanitized.hpp"

namespace quadwalk {

bool exit_now_runs_teardown() {
#if defined(QUADWALK_SANITIZED_BUILD)
  return true;
#else
  return false;
#endif
}

void exit_now(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::clog.flush();
  std::fflush(nullptr);
#if defined(QUADWALK_SANITIZED_BUILD)
  std::exit(code);  // keep LeakSanitizer's check at exit
#else
  std::_Exit(code);
#endif
}

}  // namespace quadwalk
