#include "pipeline/lib/heap.hpp"

#include <cstdint>
#include <cstring>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#include "pipeline/lib/sanitized.hpp"

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14
#endif
#ifndef MADV_HUGEPAGE
#define MADV_HUGEPAGE 14  // Linux 2.6.38
#endif

namespace quadwalk {

#if defined(__GLIBC__) && defined(__linux__) && !defined(QUADWALK_SANITIZED_BUILD)

bool heap_tuning_supported() {
  return true;
}

namespace {

// The free top of the heap right after prepare_heap grew it. populate_heap trusts the free top
// only while it lies inside this range and the heap's end has not moved since.
std::uintptr_t g_grown_begin = 0;
std::uintptr_t g_grown_end = 0;

std::uintptr_t page_size() {
  return static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
}

std::uintptr_t heap_end() {
  return reinterpret_cast<std::uintptr_t>(::sbrk(0));
}

// The page-aligned inside of the main arena's free top chunk, [begin, end), when it is the
// range prepare_heap grew (or part of it). glibc keeps the top chunk's header (prev_size,
// size) in its first 16 bytes and nothing else in it, so whole pages past the header hold no
// data. The size field is checked against mallinfo2's keepcost before anything is touched.
bool free_top(std::uintptr_t& begin, std::uintptr_t& end) {
  if (g_grown_end == 0 || heap_end() != g_grown_end) return false;
  const std::size_t keepcost = ::mallinfo2().keepcost;
  if (keepcost == 0 || keepcost > g_grown_end - g_grown_begin) return false;
  const std::uintptr_t top = g_grown_end - keepcost;
  std::size_t size_field = 0;
  std::memcpy(&size_field, reinterpret_cast<const void*>(top + sizeof(std::size_t)),
              sizeof size_field);
  if ((size_field & ~std::size_t{7}) != keepcost) return false;
  const std::uintptr_t page = page_size();
  begin = (top + 2 * sizeof(std::size_t) + page - 1) & ~(page - 1);
  end = g_grown_end & ~(page - 1);
  return end > begin;
}

}  // namespace

bool prepare_heap(const HeapOptions& options) {
  if (options.reserve_bytes == 0 || options.reserve_bytes > (std::size_t{1} << 30)) return false;
  std::uintptr_t begin = 0, end = 0;
  if (free_top(begin, end) && end - begin >= options.reserve_bytes / 2) return true;  // again
  const int pad = static_cast<int>(options.reserve_bytes);
  // Grow by `pad` at a time, keep up to twice that at the top rather than giving it back
  // after each trial, and serve blocks up to `pad` from the heap (by default blocks over
  // 128 KiB get a mapping of their own, faulted in afresh each time).
  if (::mallopt(M_TOP_PAD, pad) == 0 || ::mallopt(M_TRIM_THRESHOLD, 2 * pad) == 0 ||
      ::mallopt(M_MMAP_THRESHOLD, pad) == 0) {
    return false;
  }
  // Grow the heap now (address space only; populate_heap brings the pages in): a block just
  // larger than the free top makes malloc extend the heap by the block plus `pad`.
  // (volatile: the compiler may drop a block that is freed unused.)
  const std::uintptr_t before = heap_end();
  void* volatile grow = ::malloc(::mallinfo2().keepcost + 1);
  ::free(grow);
  const std::uintptr_t after = heap_end();
  if (grow == nullptr || after < before + options.reserve_bytes) return false;  // not by brk
  g_grown_end = after;
  // The main arena grew by brk, so its top chunk ends at the heap's end.
  g_grown_begin = after - ::mallinfo2().keepcost;
  if (options.huge_pages) {
    // The main arena is one contiguous brk heap of mallinfo2().arena bytes ending at `after`.
    // Failure (a kernel without transparent huge pages: EINVAL) leaves ordinary pages.
    const std::uintptr_t page = page_size();
    const std::uintptr_t heap_begin = (after - ::mallinfo2().arena + page - 1) & ~(page - 1);
    if (heap_begin < after) {
      (void)::madvise(reinterpret_cast<void*>(heap_begin), after - heap_begin, MADV_HUGEPAGE);
    }
  }
  return free_top(begin, end);
}

bool populate_heap() {
  std::uintptr_t begin = 0, end = 0;
  if (!free_top(begin, end)) return false;
  void* p = reinterpret_cast<void*>(begin);
  // Drop whatever the free top still maps (it holds no data; in a forked worker these pages
  // are shared with the parent copy-on-write), then populate private pages in one call.
  if (::madvise(p, end - begin, MADV_DONTNEED) != 0) return false;
  return ::madvise(p, end - begin, MADV_POPULATE_WRITE) == 0;
}

#else

bool heap_tuning_supported() {
  return false;
}
bool prepare_heap(const HeapOptions&) {
  return false;
}
bool populate_heap() {
  return false;
}

#endif

}  // namespace quadwalk
