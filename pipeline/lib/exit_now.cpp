#include "pipeline/lib/exit_now.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#if defined(__SANITIZE_ADDRESS__)
#define QUADWALK_SANITIZED_EXIT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define QUADWALK_SANITIZED_EXIT 1
#endif
#endif

namespace quadwalk {

bool exit_now_runs_teardown() {
#if defined(QUADWALK_SANITIZED_EXIT)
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
#if defined(QUADWALK_SANITIZED_EXIT)
  std::exit(code);  // keep LeakSanitizer's check at exit
#else
  std::_Exit(code);
#endif
}

}  // namespace quadwalk
