#include "orfield/core/allocator.hpp"

#include <malloc.h>

namespace orfield::core {

bool configureAllocator() {
  constexpr int kMmapThreshold = 64 << 20;   // blocks up to 64 MiB come from the heap
  constexpr int kTrimThreshold = 256 << 20;  // keep up to 256 MiB of freed heap
  const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_ok = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return mmap_ok && trim_ok;
}

}  // namespace orfield::core
