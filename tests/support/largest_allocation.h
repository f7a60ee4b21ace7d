#pragma once
// The largest single allocation of a test program, for tests that a loader fails before
// allocating what a file merely claims: the global operator new and delete are replaced.
// Include this header in exactly ONE source file of a test executable (the replacements
// are definitions, and a program holds one of each).
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace sgrl::test {
/// Largest size passed to operator new since it was last set to 0.
inline std::atomic<std::size_t> largestAllocation{0};
}  // namespace sgrl::test

void* operator new(std::size_t size) {
  std::atomic<std::size_t>& largest = sgrl::test::largestAllocation;
  std::size_t seen = largest.load(std::memory_order_relaxed);
  while (size > seen && !largest.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// gcc cannot see that these pair with the operator new above (it was replaced too).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
