// pipeline/lib/heap: the heap warm-up must leave every allocation usable, populate the pages
// it says it does (checked with mincore), and in a forked worker replace only free memory.

#include "pipeline/lib/heap.hpp"

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace quadwalk {
namespace {

constexpr std::size_t kReserve = std::size_t{4} << 20;

// Pages of [p, p + n) the kernel has in memory, by mincore(2): an independent check of
// what madvise(MADV_POPULATE_WRITE) did.
std::size_t resident_pages(std::uintptr_t p, std::size_t n) {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (p + page - 1) & ~(page - 1);
  const std::uintptr_t end = (p + n) & ~(page - 1);
  if (end <= begin) return 0;
  std::vector<unsigned char> in((end - begin) / page);
  if (::mincore(reinterpret_cast<void*>(begin), end - begin, in.data()) != 0) return 0;
  std::size_t k = 0;
  for (unsigned char c : in) k += c & 1;
  return k;
}

TEST(Heap, ZeroReserveChangesNothing) {
  EXPECT_FALSE(prepare_heap({.reserve_bytes = 0}));
}

#if defined(__GLIBC__)
TEST(Heap, ReservesAndPopulatesTheFreeTopWhereSupported) {
  const bool done = prepare_heap({.reserve_bytes = kReserve});
  EXPECT_EQ(done, heap_tuning_supported());
  EXPECT_EQ(populate_heap(), heap_tuning_supported());
  if (!heap_tuning_supported()) return;  // sanitizer build: its allocator, nothing to check
  const std::size_t keepcost = ::mallinfo2().keepcost;
  ASSERT_GE(keepcost, kReserve);
  const auto end = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  // All pages of the free top past its header are in memory.
  EXPECT_GE(resident_pages(end - keepcost, keepcost), keepcost / page - 1);
  // A 1 MiB block now comes from the heap (below its end), not from a mapping of its own.
  std::vector<char> block(std::size_t{1} << 20, 'q');
  const auto at = reinterpret_cast<std::uintptr_t>(block.data());
  EXPECT_LT(at, end);
  EXPECT_GE(at, end - keepcost);
  EXPECT_EQ(block[12345], 'q');
}

TEST(Heap, WorkerHeapKeepsLiveDataAndPopulatesPrivatePages) {
  const bool done = prepare_heap({.reserve_bytes = kReserve});
  ASSERT_EQ(done, heap_tuning_supported());
  // Live data below the free top, written before the fork.
  std::vector<double> live(50000);
  for (std::size_t i = 0; i < live.size(); ++i) live[i] = static_cast<double>(i) * 0.5;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const bool prepared = populate_heap();
    int bad = prepared == heap_tuning_supported() ? 0 : 1;
    for (std::size_t i = 0; i < live.size(); ++i) {
      if (live[i] != static_cast<double>(i) * 0.5) bad |= 2;
    }
#if defined(__GLIBC__)
    if (prepared) {
      const std::size_t keepcost = ::mallinfo2().keepcost;
      const auto end = reinterpret_cast<std::uintptr_t>(::sbrk(0));
      const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
      if (resident_pages(end - keepcost, keepcost) + 1 < keepcost / page) bad |= 4;
    }
#endif
    // The worker's own allocations land in the replaced pages and work.
    std::vector<double> mine(200000, 3.25);
    double sum = 0;
    for (double x : mine) sum += x;
    if (sum != 3.25 * 200000) bad |= 8;
    ::_exit(bad);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: populate_heap's result, 2: live data changed, "
                                       "4: pages not populated, 8: allocation broken";
  // The parent's data is untouched by the child's madvise.
  for (std::size_t i = 0; i < live.size(); i += 997)
    EXPECT_EQ(live[i], static_cast<double>(i) * 0.5);
}
#endif

#if defined(__GLIBC__)
// The VmFlags line of the /proc/self/smaps entry holding address `a` ("" if none).
std::string vm_flags_at(std::uintptr_t a) {
  std::FILE* f = std::fopen("/proc/self/smaps", "r");
  if (f == nullptr) return "";
  char line[512];
  bool inside = false;
  std::string flags;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    unsigned long lo = 0, hi = 0;
    if (std::sscanf(line, "%lx-%lx ", &lo, &hi) == 2 && std::strchr(line, '-') < line + 20) {
      inside = a >= lo && a < hi;
    } else if (inside && std::strncmp(line, "VmFlags:", 8) == 0) {
      flags = line + 8;
      break;
    }
  }
  std::fclose(f);
  return flags;
}

TEST(Heap, AsksForTransparentHugePagesForTheHeapWhereTheKernelHasThem) {
  const bool done = prepare_heap({.reserve_bytes = kReserve});
  ASSERT_EQ(done, heap_tuning_supported());
  if (!heap_tuning_supported()) return;  // sanitizer build: its allocator, nothing to check
  // A kernel with transparent huge pages has this file (whatever its mode); madvise then
  // marks the heap's mapping "hg" (smaps VmFlags), else it fails and nothing is marked.
  const bool kernel_has_thp = ::access("/sys/kernel/mm/transparent_hugepage/enabled", F_OK) == 0;
  const auto last = reinterpret_cast<std::uintptr_t>(::sbrk(0)) - 1;
  const std::string flags = vm_flags_at(last);
  ASSERT_FALSE(flags.empty()) << "no smaps entry for the heap's last byte";
  EXPECT_EQ(flags.find(" hg") != std::string::npos, kernel_has_thp) << "VmFlags:" << flags;
}
#endif

TEST(Heap, WorkerHeapWithoutPreparedHeapDoesNothingHarmful) {
  // In a fresh child whose heap end has moved since (a large block by brk), the worker call
  // must refuse rather than guess where the free top is.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    void* volatile moved = ::sbrk(1 << 16);
    const bool prepared = populate_heap();
    ::_exit(moved != reinterpret_cast<void*>(-1) && !prepared ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace quadwalk
