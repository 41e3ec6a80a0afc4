// Linked into every benchmark: the allocator settings the orfield CLI uses (core/allocator.hpp),
// applied before main() so that the benchmarks time what a run of the CLI does.
#include "orfield/core/allocator.hpp"

namespace {
[[maybe_unused]] const bool kAllocatorConfigured = orfield::core::configureAllocator();
}  // namespace
