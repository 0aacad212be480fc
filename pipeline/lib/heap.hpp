#pragma once

// Heap warm-up for batch runs.
//
// On the virtual machines this tool is benchmarked on, a page fault costs 10-14 us (shadow page
// tables), so a process that touches a few MB of fresh heap pays more for the faults than for
// the work: the bundled 35-trial study took ~1,700 faults (~20 ms) in one process and ~3,500
// with two workers. Populating the heap in one madvise(MADV_POPULATE_WRITE) call costs ~1 us per
// page instead. Even a populated 4 KiB page costs ~7 us the first time a new process touches it
// (the hypervisor's shadow entry), so the heap is also backed by transparent huge pages where
// the kernel allows (MADV_HUGEPAGE): one entry per 2 MiB. docs/performance.md has the
// measurements.
//
// Use: prepare_heap() once at start-up; populate_heap() in each process that is about to
// process trials (the batch in process, each forked worker, `quadwalk trial`), not in a parent
// that only hands out work.

#include <cstddef>

namespace quadwalk {

struct HeapOptions {
  // Bytes the heap grows by whenever it grows (glibc M_TOP_PAD), the free top populate_heap
  // brings in at once. 0 leaves the allocator as it is.
  std::size_t reserve_bytes = std::size_t{8} << 20;
  // Ask for transparent huge pages for the heap as it is after growing (madvise MADV_HUGEPAGE;
  // honoured when /sys/kernel/mm/transparent_hugepage/enabled is `always` or `madvise`). What
  // the heap grows by later gets ordinary pages.
  bool huge_pages = true;
};

// True where prepare_heap and populate_heap can do anything: glibc on Linux, no
// sanitizer (which brings its own allocator).
bool heap_tuning_supported();

// Sets the allocator up to grow in large steps and never give memory back between trials,
// grows the heap by `reserve_bytes` (address space; no page is touched) and, with
// `huge_pages`, asks for huge pages for the whole heap. Call at start-up.
// Returns false where it is not supported (see heap_tuning_supported) or the heap cannot grow
// by brk, in which case populate_heap does nothing (the allocator settings may stay changed);
// memory stays usable whatever it returns. Single-threaded start-up only. populate_heap needs
// Linux 5.14 (MADV_POPULATE_WRITE) and returns false before it.
bool prepare_heap(const HeapOptions& options = {});

// Populates the free top of the heap in one call, as private pages (huge ones where the
// kernel gives them): in a forked worker the pages it would otherwise share with its parent
// copy-on-write are dropped first (a copy-on-write fault costs ~14 us here). Does nothing (returns
// false) unless the heap is still the one prepare_heap grew. Not while other threads allocate.
bool populate_heap();

}  // namespace quadwalk
