// Counts every heap allocation (malloc, calloc, realloc, operator new) made while armed, for
// the tests proving that a periodic path does not touch the heap (the component's, the CAN
// network's). It replaces the C allocator entry points and the global operator new/delete of
// the test binary: include it in exactly ONE source file of that binary. Counting covers
// every thread of the process while armed.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);

namespace binloc_test {
inline std::atomic<bool> g_armed{false};
inline std::atomic<long> g_mallocs{0}, g_news{0};

// Counts the allocations made while `body()` runs.
template <class Body>
long countAllocations(Body&& body) {
  g_mallocs = 0;
  g_news = 0;
  g_armed = true;
  body();
  g_armed = false;
  return g_mallocs + g_news;
}
}  // namespace binloc_test

extern "C" void* malloc(std::size_t n) {
  if (binloc_test::g_armed.load(std::memory_order_relaxed))
    binloc_test::g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  if (binloc_test::g_armed.load(std::memory_order_relaxed))
    binloc_test::g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (binloc_test::g_armed.load(std::memory_order_relaxed))
    binloc_test::g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
extern "C" void free(void* p) { __libc_free(p); }

void* operator new(std::size_t n) {
  if (binloc_test::g_armed.load(std::memory_order_relaxed)) binloc_test::g_news.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
