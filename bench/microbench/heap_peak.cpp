#include "heap_peak.hpp"

#include <malloc.h>

#include <atomic>
#include <cstddef>

// glibc's own allocator entry points: the replacements below forward to them (glibc documents
// replacing malloc, free, calloc and realloc, plus the aligned variants, this way). Everything
// allocates through these — operator new, std::vector, Eigen's aligned blocks — so the count sees
// every heap byte of the measured code.
extern "C" {
void* __libc_malloc(std::size_t size);
void __libc_free(void* p);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

// Under AddressSanitizer (the debug preset) the sanitizer owns malloc: no replacement then, and
// HeapPeak::bytes() stays 0.
#if defined(__SANITIZE_ADDRESS__)
#define SMOOTHBENCH_HEAP_PEAK_REPLACES_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SMOOTHBENCH_HEAP_PEAK_REPLACES_MALLOC 0
#endif
#endif
#ifndef SMOOTHBENCH_HEAP_PEAK_REPLACES_MALLOC
#define SMOOTHBENCH_HEAP_PEAK_REPLACES_MALLOC 1
#endif

namespace {

std::atomic<bool> g_measuring{false};
std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_peak{0};

[[maybe_unused]] void counted(void* p) {
  if (p == nullptr || !g_measuring.load(std::memory_order_relaxed)) return;
  const std::size_t size = malloc_usable_size(p);
  const std::size_t live = g_live.fetch_add(size, std::memory_order_relaxed) + size;
  if (live > g_peak.load(std::memory_order_relaxed)) g_peak.store(live, std::memory_order_relaxed);
}

[[maybe_unused]] void uncounted(void* p) {
  if (p == nullptr || !g_measuring.load(std::memory_order_relaxed)) return;
  // Blocks allocated before the measurement started are not in g_live: never go below 0.
  const std::size_t size = malloc_usable_size(p);
  const std::size_t live = g_live.load(std::memory_order_relaxed);
  g_live.store(live > size ? live - size : 0, std::memory_order_relaxed);
}

}  // namespace

#if SMOOTHBENCH_HEAP_PEAK_REPLACES_MALLOC
extern "C" {

void* malloc(std::size_t size) {
  void* p = __libc_malloc(size);
  counted(p);
  return p;
}

void free(void* p) {
  uncounted(p);
  __libc_free(p);
}

void* calloc(std::size_t count, std::size_t size) {
  void* p = __libc_calloc(count, size);
  counted(p);
  return p;
}

void* realloc(void* p, std::size_t size) {
  uncounted(p);
  void* q = __libc_realloc(p, size);
  counted(q != nullptr ? q : (size == 0 ? nullptr : p));
  return q;
}

void* memalign(std::size_t alignment, std::size_t size) {
  void* p = __libc_memalign(alignment, size);
  counted(p);
  return p;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  void* p = memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}

}  // extern "C"
#endif

namespace smoothbench {

HeapPeak::HeapPeak() {
  g_live.store(0, std::memory_order_relaxed);
  g_peak.store(0, std::memory_order_relaxed);
  g_measuring.store(true, std::memory_order_relaxed);
}

HeapPeak::~HeapPeak() {
  g_measuring.store(false, std::memory_order_relaxed);
}

std::size_t HeapPeak::bytes() const {
  return g_peak.load(std::memory_order_relaxed);
}

}  // namespace smoothbench
