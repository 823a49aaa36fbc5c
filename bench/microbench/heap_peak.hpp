// Peak heap use of a piece of code in the microbenchmark executable: malloc, free and their
// relatives are replaced (heap_peak.cpp, forwarding to glibc's __libc_* functions) to keep the live
// byte count (malloc_usable_size of every block) and its maximum while a HeapPeak is measuring.
// One measurement at a time, on one thread (the benchmarks run single-threaded); when none is
// measuring the replacement costs one relaxed load per call. Under AddressSanitizer (which owns
// malloc) nothing is replaced and bytes() is 0.
#pragma once

#include <cstddef>

namespace smoothbench {

class HeapPeak {
 public:
  /// Starts measuring: the peak is reset to the current live bytes.
  HeapPeak();
  ~HeapPeak();
  HeapPeak(const HeapPeak&) = delete;
  HeapPeak& operator=(const HeapPeak&) = delete;

  /// Largest number of bytes live at once, since construction, in blocks allocated since
  /// construction (freeing an older block does not count against them).
  std::size_t bytes() const;
};

}  // namespace smoothbench
