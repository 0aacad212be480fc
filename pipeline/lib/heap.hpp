#pragma once

// Heap warm-up for batch runs.
//
// On the virtual machines this tool is benchmarked on, a page fault costs 10-14 us (shadow page
// tables), so a process that touches a few MB of fresh heap pays more for the faults than for
// the work: the bundled 35-trial study took ~1,700 faults (~20 ms) in one process and ~3,500
// with two workers. Populating the heap in one madvise(MADV_POPULATE_WRITE) call costs ~1 us per
// page instead. docs/performance.md has the measurements.

#include <cstddef>

namespace quadwalk {

struct HeapOptions {
  // Bytes the heap grows by whenever it grows (glibc M_TOP_PAD) and that are populated at
  // once. 0 leaves the allocator as it is.
  std::size_t reserve_bytes = std::size_t{8} << 20;
};

// True where prepare_heap and prepare_worker_heap can do anything: glibc on Linux, no
// sanitizer (which brings its own allocator).
bool heap_tuning_supported();

// Sets the allocator up to grow in large steps and never give memory back between trials, and
// populates the free top of the heap. Call once at start-up. Returns false (and changes
// nothing) where it is not supported (see heap_tuning_supported; also Linux before 5.14, or a
// heap that cannot grow by brk). Memory stays usable whatever it returns. Single-threaded
// start-up only.
bool prepare_heap(const HeapOptions& options = {});

// In a freshly forked worker: replaces the free top of the heap, which it shares with its
// parent copy-on-write, by private pages populated at once (a copy-on-write fault costs
// ~14 us here). Does nothing (returns false) unless the heap is still the one prepare_heap
// grew. Call before the worker starts any thread.
bool prepare_worker_heap();

}  // namespace quadwalk
