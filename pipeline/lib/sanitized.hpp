#pragma once
// QUADWALK_SANITIZED_BUILD is defined when the code is built with a sanitizer that brings its own
// allocator or checks at exit (GCC defines __SANITIZE_*, clang answers __has_feature). The heap
// warm-up and exit_now step aside in such builds.

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define QUADWALK_SANITIZED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define QUADWALK_SANITIZED_BUILD 1
#endif
#endif
