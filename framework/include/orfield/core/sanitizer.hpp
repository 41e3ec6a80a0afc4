// Sanitized build: whether this code is compiled with AddressSanitizer (the asan preset,
// docs/reliability.md). Instrumented code runs about three times slower, and ASan reserves
// terabytes of address space for its shadow memory at start, so time-budget checks widen their
// slack and address-space limits (RLIMIT_AS) cannot be set under it.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define ORFIELD_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ORFIELD_ADDRESS_SANITIZER 1
#endif
#endif

namespace orfield::core {
#ifdef ORFIELD_ADDRESS_SANITIZER
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
}  // namespace orfield::core
