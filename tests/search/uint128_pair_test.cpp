// The standard fallback of sgrl/detail/portability.h, UInt128Pair, against the compiler's
// 128-bit integer (where there is one): the same order, equality and bit operations on
// seeded random values, including equal halves and the extremes.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sgrl/detail/portability.h"

namespace sgrl::detail {
namespace {

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 Native;
Native native(UInt128Pair v) { return (static_cast<Native>(v.high) << 64) | v.low; }

TEST(UInt128Pair, MatchesTheNativeIntegerOnRandomValues) {
  std::mt19937_64 random(42);
  std::vector<std::uint64_t> halves = {0, 1, ~std::uint64_t{0}, std::uint64_t{1} << 63};
  for (int i = 0; i < 60; ++i) halves.push_back(random() >> (random() % 64));
  std::vector<UInt128Pair> values;
  for (std::uint64_t high : halves)
    for (std::uint64_t low : halves) values.push_back(makeUInt128Pair(high, low));
  for (const UInt128Pair a : values)
    for (const UInt128Pair b : values) {
      ASSERT_EQ(a < b, native(a) < native(b));
      ASSERT_EQ(a <= b, native(a) <= native(b));
      ASSERT_EQ(a == b, native(a) == native(b));
      ASSERT_EQ(a != b, native(a) != native(b));
      ASSERT_EQ(native(a ^ b), (native(a) ^ native(b)));
      ASSERT_EQ(native(a & b), (native(a) & native(b)));
    }
  for (const UInt128Pair a : values) {
    ASSERT_EQ(native(~a), static_cast<Native>(~native(a)));
    ASSERT_EQ(low64(a), static_cast<std::uint64_t>(native(a)));
    for (std::uint64_t yes : {0u, 1u}) ASSERT_EQ(native(maskOf(a, yes)), static_cast<Native>(Native{0} - yes));
  }
}
#endif

TEST(UInt128Pair, OrdersByHighHalfThenLowHalf) {
  EXPECT_LT(makeUInt128Pair(0, ~std::uint64_t{0}), makeUInt128Pair(1, 0));
  EXPECT_LT(makeUInt128Pair(5, 1), makeUInt128Pair(5, 2));
  EXPECT_FALSE(makeUInt128Pair(5, 2) < makeUInt128Pair(5, 2));
  EXPECT_EQ(~UInt128Pair{}, makeUInt128Pair(~std::uint64_t{0}, ~std::uint64_t{0}));
}

}  // namespace
}  // namespace sgrl::detail
