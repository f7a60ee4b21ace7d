// A MovingAI header that claims more cells than its rows hold must fail before the grid
// is allocated: fuzz_movingai found a 50-byte file ("height 2", "width 134217728", two
// short rows) that made the parser allocate and clear 256 MB. The largest single
// allocation is tracked by replacing the global operator new in this test program.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "import/movingai_import.h"

namespace {
std::atomic<std::size_t> largestAllocation{0};
}  // namespace

void* operator new(std::size_t size) {
  std::size_t seen = largestAllocation.load(std::memory_order_relaxed);
  while (size > seen && !largestAllocation.compare_exchange_weak(seen, size, std::memory_order_relaxed)) {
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

namespace sgrl::tools {
namespace {

TEST(MovingAiAllocation, ShortRowsFailBeforeTheGridIsAllocated) {
  const std::string wide = "type octile\nheight 2\nwidth 134217728\nmap\n..\n..\n";
  largestAllocation = 0;
  const auto parsed = parseMovingAiMap(wide, "wide.map");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.message().find("expected width 134217728"), std::string::npos) << parsed.message();
  EXPECT_LT(largestAllocation.load(), std::size_t{1} << 20);
}

// The tracker sees the grid: a real 1000 x 1000 map allocates its million cells.
TEST(MovingAiAllocation, TrackerSeesTheGridOfAValidMap) {
  std::string text = "type octile\nheight 1000\nwidth 1000\nmap\n";
  for (int r = 0; r < 1000; ++r) text += std::string(1000, '.') + "\n";
  largestAllocation = 0;
  const auto parsed = parseMovingAiMap(text, "big.map");
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  EXPECT_GE(largestAllocation.load(), std::size_t{1000} * 1000);
}

}  // namespace
}  // namespace sgrl::tools
