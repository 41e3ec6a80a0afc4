// Allocator settings for processes that allocate and free grid-sized buffers every frame (the
// CLI, benchmarks). glibc returns large freed blocks to the OS, so every new 400 x 400 grid pays
// its page faults again (about 2 ms per 640 KiB grid on the 2-core development VM);
// configureAllocator() keeps freed memory in the process instead. Call it once, at start-up.
#pragma once

#include "orfield/export.hpp"

namespace orfield::core {

// Large blocks from the heap (not mmap) and no trimming below 256 MiB. Idempotent; returns
// false when the C library refused a setting (the process runs on with its defaults).
ORFIELD_API bool configureAllocator();

}  // namespace orfield::core
