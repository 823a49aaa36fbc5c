// Whether this test build is instrumented by AddressSanitizer (the `sanitize` preset), where the
// code runs 5-20x slower. A few brute-force tests then check a share of their random cases (the
// same generator, so a prefix of them): the Release run checks them all, and the instrumented run
// is there for memory safety and undefined behaviour, which the first cases already exercise.
#pragma once

namespace smoothbench::testing {

#if defined(__SANITIZE_ADDRESS__)  // GCC
inline constexpr bool kUnderSanitizers = true;
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderSanitizers = true;
#else
inline constexpr bool kUnderSanitizers = false;
#endif
#else
inline constexpr bool kUnderSanitizers = false;
#endif

/// `full` in optimized builds, `instrumented` under the sanitizers.
constexpr int casesToCheck(int full, int instrumented) {
  return kUnderSanitizers ? instrumented : full;
}

}  // namespace smoothbench::testing
