#pragma once
// The process keeps the memory it frees for its next allocations
// (doc/decisions/0032-keep-freed-heap-memory.md).
//
// A solver step allocates its work arrays anew (neighbour lists, sparse rows, Krylov vectors,
// coarse matrices) and frees them at the end of the step. glibc's malloc returns the free top of
// the heap to the kernel once it exceeds M_TRIM_THRESHOLD (128 kB by default) and serves
// requests above M_MMAP_THRESHOLD from fresh mappings that it unmaps on free; either way the next
// step's arrays come back as new pages, and the kernel zero-fills each on first touch. Measured,
// Group A a = 0.6 at dx = 1 mm, Coulomb, one thread, 0.03 s of flow: 62 800 minor page faults,
// 0.36 s of system time and 4.57 s of user time with glibc's defaults, against 5 000 faults,
// 0.05 s and 4.15 s when the heap keeps its free memory (the page faults were 6 % of a profile).
//
// keep_freed_heap_memory() sets M_TRIM_THRESHOLD to 1 GiB (a free top of the heap is returned to
// the kernel only beyond that) and M_MMAP_THRESHOLD to 32 MiB, the largest that glibc accepts on
// a 64-bit machine (requests above it still get their own mappings). It changes where memory
// comes from, never what is computed; the resident size stays at the run's peak instead of
// falling between steps. Call it once, at the start of main. Without glibc it does nothing.

namespace runout::common {

// true if the allocator accepted both settings.
bool keep_freed_heap_memory();

}  // namespace runout::common
