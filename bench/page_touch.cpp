// bench_page_touch: what memory costs a fresh process on this machine, the measurement behind
// pipeline/lib/heap.hpp (docs/performance.md, fixes 13 and 22). Not a Google Benchmark: each
// number is a first touch, which cannot be repeated in one process.
//
//   build-bench/bench/bench_page_touch [MiB]      (default 16)
//
// For ordinary 4 KiB pages and for transparent huge pages (madvise MADV_HUGEPAGE), in a fresh
// anonymous mapping: the time of one madvise(MADV_POPULATE_WRITE) over it, of the first memset
// after that, of a second memset; then, in a forked child, the first memset (copy-on-write)
// and a read of one byte per page. On a machine where page tables are shadowed by the
// hypervisor, the first touch of each 4 KiB page in a new address space costs microseconds even
// when the page is populated; one 2 MiB page costs about as much as one 4 KiB page.
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int probe(std::size_t bytes, bool huge) {
  const std::size_t align = std::size_t{2} << 20;
  void* raw =
      ::mmap(nullptr, bytes + align, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) {
    std::perror("mmap");
    return 1;
  }
  char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(raw) + align - 1) &
                                    ~(static_cast<std::uintptr_t>(align) - 1));
  if (huge && ::madvise(p, bytes, MADV_HUGEPAGE) != 0) std::perror("madvise(MADV_HUGEPAGE)");
  auto t = std::chrono::steady_clock::now();
  const int populated = ::madvise(p, bytes, MADV_POPULATE_WRITE);
  const double populate_ms = ms_since(t);
  t = std::chrono::steady_clock::now();
  std::memset(p, 1, bytes);
  const double first_ms = ms_since(t);
  t = std::chrono::steady_clock::now();
  std::memset(p, 2, bytes);
  const double second_ms = ms_since(t);
  const double pages = static_cast<double>(bytes) / 4096.0;
  std::printf(
      "%-22s populate %7.2f ms%s  first memset %7.2f ms (%5.2f us per 4 KiB)  second "
      "%6.2f ms\n",
      huge ? "transparent huge pages" : "4 KiB pages", populate_ms,
      populated == 0 ? "" : " (failed)", first_ms, 1e3 * first_ms / pages, second_ms);
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    t = std::chrono::steady_clock::now();
    volatile char sink = 0;
    for (std::size_t i = 0; i < bytes; i += 4096) sink = static_cast<char>(sink + p[i]);
    const double read_ms = ms_since(t);
    t = std::chrono::steady_clock::now();
    std::memset(p, 3, bytes);
    const double cow_ms = ms_since(t);
    std::printf(
        "%-22s   forked child: read a byte per page %7.2f ms (%5.2f us per 4 KiB), then "
        "memset (copy-on-write) %7.2f ms (%5.2f us per 4 KiB)\n",
        "", read_ms, 1e3 * read_ms / pages, cow_ms, 1e3 * cow_ms / pages);
    std::fflush(stdout);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::munmap(raw, bytes + align);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const long mib = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 16;
  if (mib < 2 || mib > 4096) {
    std::fprintf(stderr, "usage: bench_page_touch [MiB, 2-4096]\n");
    return 2;
  }
  const std::size_t bytes = static_cast<std::size_t>(mib) << 20;
  std::printf("bench_page_touch: %ld MiB per mapping\n", mib);
  return probe(bytes, false) | probe(bytes, true);
}
