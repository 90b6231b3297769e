// Counts heap allocations made through the global operator new, so that a test can assert
// that a hot loop (forward kinematics, a collision check) allocates nothing. Include it in
// exactly one source file of a test program: it replaces the global operator new.
#pragma once

#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_THREAD__)
#define MBM_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define MBM_THREAD_SANITIZER 1
#endif
#endif

namespace mbm::test {
inline std::atomic<long> g_allocations{0};
inline long allocationCount() { return g_allocations.load(); }
/// False under ThreadSanitizer, whose runtime defines operator new itself (tests skip their
/// allocation counts then).
#ifdef MBM_THREAD_SANITIZER
inline constexpr bool kCountsAllocations = false;
#else
inline constexpr bool kCountsAllocations = true;
#endif
}  // namespace mbm::test

#ifndef MBM_THREAD_SANITIZER

void* operator new(std::size_t n) {
  ++mbm::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++mbm::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's buffer), so that every new of this program is
// paired with the delete above (otherwise ASan's nothrow new meets this free: a mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++mbm::test::g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++mbm::test::g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif  // MBM_THREAD_SANITIZER
