// Freed heap memory is kept for the next allocations (runout/common/heap_reuse.hpp).

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "runout/common/heap_reuse.hpp"

namespace runout::common {
namespace {

long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// The pattern of a solver step: many work arrays of 64 kB (below the mmap threshold, so from the
// heap), 8 MiB in all, written, then all freed. With glibc's defaults the free top of the heap
// (8 MiB > 128 kB) goes back to the kernel and every later step faults its 2048 pages in again
// (measured on Debian 12: about 2000 faults a step). Once the heap keeps its free memory, the later
// steps fault nothing in. Run in a child process, so that no earlier test has moved glibc's
// dynamic thresholds.
TEST(HeapReuse, LaterStepsFaultNoPagesIn) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!keep_freed_heap_memory()) _exit(2);
    constexpr std::size_t block = 64 * 1024, blocks = 128;  // 8 MiB = 2048 pages of 4 kB
    std::vector<char*> arrays;
    arrays.reserve(blocks);
    long later_faults = 0;
    for (int step = 0; step < 5; ++step) {
      const long before = minor_page_faults();
      for (std::size_t i = 0; i < blocks; ++i) {
        arrays.push_back(static_cast<char*>(std::malloc(block)));
        std::memset(arrays.back(), 1, block);
      }
      if (step > 0) later_faults += minor_page_faults() - before;
      for (char* array : arrays) std::free(array);
      arrays.clear();
    }
    // 4 later steps of 2048 pages each: allow 1 % of them (the allocator's own bookkeeping).
    _exit(later_faults <= 80 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 2) << "mallopt refused the settings";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the later steps faulted their pages in again";
}

}  // namespace
}  // namespace runout::common
