// An array count far larger than the file (2^40 entries) must fail before anything of
// that size is allocated, and at once. The largest single allocation is tracked by
// replacing the global operator new in this test program (as tests/import does).
#include <gtest/gtest.h>

#include <chrono>

#include "largest_allocation.h"  // replaces operator new: in this file only
#include "nav_test_support.h"

namespace sgrl::test {
namespace {

using nav::Bytes;
constexpr std::uint64_t kHuge = std::uint64_t{1} << 40;

struct HugeCase {
  const char* section;
  int arraysBefore;  // arrays before it (element sizes of the section's layout)
  int u32sBefore;    // u32 fields before the first array
  std::size_t elementSize;
  const char* field;
};

/// Sets the count of one array to 2^40 (then reseals) and loads, timing it.
void expectFastFailure(const Bytes& good, const HugeCase& c) {
  Bytes b = good;
  const auto section = nav::findSection(b, c.section);
  ASSERT_TRUE(section.has_value()) << c.section;
  nav::SectionCursor walk(b, *section);
  for (int i = 0; i < c.u32sBefore; ++i) walk.u32();
  static const std::size_t sizesTlsg[] = {1, 4, 4, 4, 4, 4};
  static const std::size_t sizesSsgr[] = {4, 4};
  static const std::size_t sizesSghi[] = {4, 4, 4, 4, 4, 4, 8, 8, 2};
  const std::string type = c.section;
  for (int i = 0; i < c.arraysBefore; ++i)
    walk.array(type == "TLSG" ? sizesTlsg[i] : type == "SGHI" ? sizesSghi[i] : sizesSsgr[i]);
  const auto target = walk.array(c.elementSize);
  nav::putU64(b, target.countAt, kHuge);
  ASSERT_TRUE(nav::reseal(b));
  largestAllocation = 0;
  const auto begin = std::chrono::steady_clock::now();
  Result<NavAsset> loaded = loadBytes(b, "huge.nav");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ASSERT_FALSE(loaded.ok()) << c.section << " " << c.field;
  EXPECT_NE(loaded.message().find("huge.nav"), std::string::npos) << loaded.message();
  EXPECT_NE(loaded.message().find(std::string("section ") + c.section), std::string::npos) << loaded.message();
  EXPECT_NE(loaded.message().find(std::string("field '") + c.field + "'"), std::string::npos) << loaded.message();
  EXPECT_NE(loaded.message().find(std::to_string(kHuge)), std::string::npos) << loaded.message();
  // Far below the 2^40 entries claimed: at most a few copies of the small file.
  EXPECT_LT(largestAllocation.load(), std::size_t{1} << 20) << c.section << " " << c.field;
  EXPECT_LT(seconds, 1.0);
}

TEST(NavAssetAllocation, AHugeArrayCountFailsWithoutAllocating) {
  const Bytes simple = smallAssetBytes(NavGraphKind::Simple);
  expectFastFailure(simple, {"SSGR", 1, 1, 4, "neighbours"});
  expectFastFailure(simple, {"GRID", 0, 2 + 6, 1, "cells"});  // width, height, 3 doubles = 6 u32s
  const Bytes table = smallAssetBytes(NavGraphKind::Hierarchy, HierarchySearch::DistanceTable, 32);
  expectFastFailure(table, {"TLSG", 3, 1, 4, "edge_targets"});
  expectFastFailure(table, {"TLSG", 4, 1, 4, "split_first"});
  expectFastFailure(table, {"SGHI", 7, 1, 8, "table_distance"});
  expectFastFailure(table, {"SGHI", 0, 1, 4, "subgoal_of_node"});
}

// The tracker works: loading a real asset allocates its grid's cells.
TEST(NavAssetAllocation, TrackerSeesTheCellsOfAValidAsset) {
  const Bytes bytes = smallAssetBytes(NavGraphKind::Simple, HierarchySearch::Automatic, 200);
  largestAllocation = 0;
  Result<NavAsset> loaded = loadBytes(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  EXPECT_GE(largestAllocation.load(), std::size_t{200} * 200);
}

}  // namespace
}  // namespace sgrl::test
