// Keep freed heap memory for the next allocations (see heap_reuse.hpp).

#include "runout/common/heap_reuse.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc (through <features.h>)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace runout::common {

bool keep_freed_heap_memory() {
#if defined(__GLIBC__)
  constexpr int trim_threshold = 1 << 30;           // [bytes] 1 GiB
  constexpr int mmap_threshold = 32 * 1024 * 1024;  // [bytes] glibc's largest on 64-bit
  const bool trim = mallopt(M_TRIM_THRESHOLD, trim_threshold) == 1;
  const bool mmap = mallopt(M_MMAP_THRESHOLD, mmap_threshold) == 1;
  return trim && mmap;
#else
  return false;
#endif
}

}  // namespace runout::common
