// A MovingAI header that claims more cells than its rows hold must fail before the grid
// is allocated: fuzz_movingai found a 50-byte file ("height 2", "width 134217728", two
// short rows) that made the parser allocate and clear 256 MB. The largest single
// allocation is tracked by replacing the global operator new in this test program.
#include <gtest/gtest.h>

#include <string>

#include "import/movingai_import.h"
#include "largest_allocation.h"  // replaces operator new: in this file only

namespace sgrl::tools {
namespace {

using test::largestAllocation;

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
