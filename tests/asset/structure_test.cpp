// Structurally wrong files with valid CRCs: a field is edited in place, the file
// resealed (tests/support/nav_asset_bytes.h), and the loader must reject it naming the
// field. Field positions come from walking each section's layout in the test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav_test_support.h"

namespace sgrl::test {
namespace {

using nav::Bytes;
using nav::SectionCursor;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;

nav::SectionEntry sectionOf(const Bytes& b, const char* type) {
  const auto s = nav::findSection(b, type);
  EXPECT_TRUE(s.has_value()) << type;
  return s.value_or(nav::SectionEntry{});
}

Bytes resealed(Bytes b) {
  EXPECT_TRUE(nav::reseal(b));
  return b;
}

struct GridLayout {
  std::size_t width, height, cellSize;
  SectionCursor::Array cells;
};
GridLayout gridLayout(const Bytes& b) {
  SectionCursor c(b, sectionOf(b, "GRID"));
  GridLayout g;
  g.width = c.u32();
  g.height = c.u32();
  g.cellSize = c.f64();
  c.f64();
  c.f64();
  g.cells = c.array(1);
  return g;
}

struct SimpleLayout {
  std::size_t count;
  SectionCursor::Array offsets, neighbours;
};
SimpleLayout simpleLayout(const Bytes& b) {
  SectionCursor c(b, sectionOf(b, "SSGR"));
  SimpleLayout s;
  s.count = c.u32();
  s.offsets = c.array(4);
  s.neighbours = c.array(4);
  return s;
}

struct TwoLevelLayout {
  std::size_t count;
  SectionCursor::Array global, offsets, globalEnds, targets, first, second;
};
TwoLevelLayout twoLevelLayout(const Bytes& b) {
  SectionCursor c(b, sectionOf(b, "TLSG"));
  TwoLevelLayout t;
  t.count = c.u32();
  t.global = c.array(1);
  t.offsets = c.array(4);
  t.globalEnds = c.array(4);
  t.targets = c.array(4);
  t.first = c.array(4);
  t.second = c.array(4);
  return t;
}

struct HierarchyLayout {
  std::size_t search;
  SectionCursor::Array subgoalOfNode, upOffsets, upTarget, upMidpoint, upFirst, upSecond, upLength, tableDistance,
      tableFirstSlot;
};
HierarchyLayout hierarchyLayout(const Bytes& b) {
  SectionCursor c(b, sectionOf(b, "SGHI"));
  HierarchyLayout h;
  h.search = c.u32();
  h.subgoalOfNode = c.array(4);
  h.upOffsets = c.array(4);
  h.upTarget = c.array(4);
  h.upMidpoint = c.array(4);
  h.upFirst = c.array(4);
  h.upSecond = c.array(4);
  h.upLength = c.array(8);
  h.tableDistance = c.array(8);
  h.tableFirstSlot = c.array(2);
  return h;
}

/// The weights array of SAPL / OAPL.
SectionCursor::Array policyWeights(const Bytes& b, const char* type) {
  SectionCursor c(b, sectionOf(b, type));
  c.u32();  // mdp
  c.u32();  // basis kind
  c.u32();  // order
  const std::uint32_t inputs = nav::getU32(b, c.u32());
  for (std::uint32_t i = 0; i < inputs; ++i) {
    c.string();
    c.f64();
    c.f64();
    c.f64();
  }
  const std::uint32_t extras = nav::getU32(b, c.u32());
  for (std::uint32_t i = 0; i < extras; ++i) c.u32();
  c.u32();  // action count
  return c.array(8);
}

class NavAssetStructure : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    simple_ = new Bytes(smallAssetBytes(NavGraphKind::Simple, HierarchySearch::Automatic, 32));
    table_ = new Bytes(smallAssetBytes(NavGraphKind::Hierarchy, HierarchySearch::DistanceTable, 32));
    contraction_ = new Bytes(smallAssetBytes(NavGraphKind::Hierarchy, HierarchySearch::Hierarchy, 32));
  }
  static void TearDownTestSuite() {
    delete simple_;
    delete table_;
    delete contraction_;
  }
  static Bytes* simple_;
  static Bytes* table_;
  static Bytes* contraction_;
};
Bytes* NavAssetStructure::simple_ = nullptr;
Bytes* NavAssetStructure::table_ = nullptr;
Bytes* NavAssetStructure::contraction_ = nullptr;

TEST_F(NavAssetStructure, TheLayoutWalkMatchesTheFiles) {
  // The walks end exactly at each section's end, so the field offsets used below are right.
  const Bytes& b = *table_;
  const GridLayout g = gridLayout(b);
  EXPECT_EQ(nav::getU32(b, g.width), 32u);
  EXPECT_EQ(nav::getF64(b, g.cellSize), 1.0);
  EXPECT_EQ(g.cells.count, 32u * 32u);
  EXPECT_EQ(g.cells.element(g.cells.count), sectionOf(b, "GRID").offset + sectionOf(b, "GRID").size);
  const HierarchyLayout h = hierarchyLayout(b);
  EXPECT_EQ(nav::getU32(b, h.search), 3u);  // distance table
  EXPECT_GE(h.subgoalOfNode.count, 4u) << "the test map needs a few global subgoals";
  EXPECT_EQ(h.tableDistance.count, h.subgoalOfNode.count * h.subgoalOfNode.count);
  EXPECT_EQ(h.tableFirstSlot.element(h.tableFirstSlot.count), sectionOf(b, "SGHI").offset + sectionOf(b, "SGHI").size);
  const TwoLevelLayout t = twoLevelLayout(b);
  EXPECT_EQ(t.second.element(t.second.count), sectionOf(b, "TLSG").offset + sectionOf(b, "TLSG").size);
  const SimpleLayout s = simpleLayout(*simple_);
  EXPECT_EQ(s.neighbours.element(s.neighbours.count),
            sectionOf(*simple_, "SSGR").offset + sectionOf(*simple_, "SSGR").size);
  EXPECT_GE(s.neighbours.count, 4u);
  const HierarchyLayout ch = hierarchyLayout(*contraction_);
  EXPECT_EQ(nav::getU32(*contraction_, ch.search), 1u);  // contraction hierarchy
  EXPECT_GT(ch.upTarget.count, 0u);
  const auto weights = policyWeights(b, "OAPL");
  EXPECT_EQ(weights.count, 3u * 86u);
}

TEST_F(NavAssetStructure, ACsrOffsetThatDecreases) {
  Bytes b = *simple_;
  const SimpleLayout s = simpleLayout(b);
  ASSERT_GE(s.offsets.count, 3u);
  // offsets[1] above offsets[2]: the list decreases at entry 2.
  nav::putU32(b, s.offsets.element(1), nav::getU32(b, s.offsets.element(2)) + 1);
  EXPECT_TRUE(rejects(resealed(b), {"section SSGR", "field 'offsets'", "decreases"}));
  // Offsets that end before the edge count.
  Bytes c = *simple_;
  nav::putU32(c, s.offsets.element(s.offsets.count - 1), nav::getU32(c, s.offsets.element(s.offsets.count - 1)) - 1);
  EXPECT_TRUE(rejects(resealed(c), {"field 'offsets'", "ends at"}));
}

TEST_F(NavAssetStructure, ANeighbourIndexOutOfRange) {
  Bytes b = *simple_;
  const SimpleLayout s = simpleLayout(b);
  nav::putU32(b, s.neighbours.element(0), static_cast<std::uint32_t>(nav::getU32(b, s.count) + 7));
  EXPECT_TRUE(rejects(resealed(b), {"section SSGR", "field 'neighbours'"}));
  Bytes c = *simple_;
  nav::putU32(c, s.neighbours.element(0), kNone);
  EXPECT_TRUE(rejects(resealed(c), {"field 'neighbours'"}));
}

TEST_F(NavAssetStructure, AGridWidthOfZero) {
  Bytes b = *simple_;
  nav::putU32(b, gridLayout(b).width, 0);
  EXPECT_TRUE(rejects(resealed(b), {"section GRID", "field 'width'"}));
  Bytes h = *simple_;
  nav::putU32(h, gridLayout(h).height, 40000);
  EXPECT_TRUE(rejects(resealed(h), {"section GRID", "field 'height'"}));
  Bytes s = *simple_;
  nav::putF64(s, gridLayout(s).cellSize, -1.0);
  EXPECT_TRUE(rejects(resealed(s), {"field 'cell_size'"}));
  Bytes n = *simple_;
  nav::putF64(n, gridLayout(n).cellSize, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(rejects(resealed(n), {"field 'cell_size'"}));
}

TEST_F(NavAssetStructure, GridCellsOfValueTwo) {
  Bytes b = *simple_;
  const GridLayout g = gridLayout(b);
  b[g.cells.element(40)] = 2;
  EXPECT_TRUE(rejects(resealed(b), {"section GRID", "field 'cells'", "is 2"}));
}

TEST_F(NavAssetStructure, ANaNPolicyWeight) {
  for (const char* type : {"SAPL", "OAPL"}) {
    Bytes b = *simple_;
    const auto weights = policyWeights(b, type);
    nav::putF64(b, weights.element(3), std::numeric_limits<double>::quiet_NaN());
    EXPECT_TRUE(rejects(resealed(b), {std::string("section ") + type, "field 'weights'", "not finite"})) << type;
    Bytes inf = *simple_;
    nav::putF64(inf, weights.element(0), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(rejects(resealed(inf), {"field 'weights'"})) << type;
  }
  // The SA section holding the OA policy: wrong MDP code.
  auto sections = nav::splitSections(*simple_);
  nav::Bytes oa;
  for (const auto& s : sections)
    if (s.type == "OAPL") oa = s.bytes;
  EXPECT_TRUE(rejects(nav::replaceSection(*simple_, "SAPL", oa), {"section SAPL", "field 'mdp'"}));
}

TEST_F(NavAssetStructure, ADistanceOnABlockedCell) {
  Bytes b = *simple_;
  const GridLayout g = gridLayout(b);
  std::size_t blocked = 0;
  while (b[g.cells.element(blocked)] == 0) ++blocked;
  SectionCursor c(b, sectionOf(b, "DIST"));
  c.u32();
  const auto squared = c.array(4);
  ASSERT_EQ(squared.count, g.cells.count);
  ASSERT_EQ(nav::getU32(b, squared.element(blocked)), 0u);
  nav::putU32(b, squared.element(blocked), 1);
  EXPECT_TRUE(rejects(resealed(b), {"section DIST", "field 'squared_distances'", "blocked"}));
  // And zero on a free cell.
  Bytes z = *simple_;
  std::size_t free = 0;
  while (z[g.cells.element(free)] != 0) ++free;
  nav::putU32(z, squared.element(free), 0);
  EXPECT_TRUE(rejects(resealed(z), {"field 'squared_distances'"}));
}

// A free cell next to a wall that claims far more clearance than it has (squared
// distance 200 instead of its exact value): the loader recomputes the transform.
TEST_F(NavAssetStructure, ADistanceThatClaimsMoreClearanceThanTheMapHas) {
  Bytes b = *simple_;
  const GridLayout g = gridLayout(b);
  SectionCursor c(b, sectionOf(b, "DIST"));
  c.u32();
  const auto squared = c.array(4);
  std::size_t free = 0;
  while (b[g.cells.element(free)] != 0) ++free;
  ASSERT_LT(nav::getU32(b, squared.element(free)), 200u);
  nav::putU32(b, squared.element(free), 200);
  EXPECT_TRUE(
      rejects(resealed(b), {"section DIST", "field 'squared_distances'", "free cell", "exact squared distance"}));
}

TEST_F(NavAssetStructure, APlanningCellThatDisagreesWithTheThreshold) {
  Bytes b = *simple_;
  const GridLayout g = gridLayout(b);
  SectionCursor c(b, sectionOf(b, "ALRT"));
  c.f64();
  c.f64();
  const auto planning = c.array(1);
  std::size_t free = 0;
  while (b[g.cells.element(free)] != 0) ++free;
  ASSERT_EQ(b[planning.element(free)], 0);
  b[planning.element(free)] = 1;  // an alert cell the 0.5 threshold does not make
  EXPECT_TRUE(rejects(resealed(b), {"section ALRT", "field 'planning_cells'"}));
  // A larger stored radius than the planning grid was made with.
  Bytes r = *simple_;
  SectionCursor rc(r, sectionOf(r, "ALRT"));
  nav::putF64(r, rc.f64(), 2.0);
  EXPECT_TRUE(rejects(resealed(r), {"field 'planning_cells'"}));
}

TEST_F(NavAssetStructure, ATwoLevelSplitThatFormsACycle) {
  Bytes b = *table_;
  const TwoLevelLayout t = twoLevelLayout(b);
  ASSERT_GT(t.targets.count, 0u);
  // Edge e expands into itself: split_first = e.
  const std::size_t e = 0;
  nav::putU32(b, t.first.element(e), static_cast<std::uint32_t>(e));
  nav::putU32(b, t.second.element(e), static_cast<std::uint32_t>(e));
  EXPECT_TRUE(rejects(resealed(b), {"section TLSG", "field 'split_first'"}));
  // Two edges naming each other as halves.
  Bytes c = *table_;
  nav::putU32(c, t.first.element(0), 1);
  nav::putU32(c, t.second.element(0), 1);
  nav::putU32(c, t.first.element(1), 0);
  nav::putU32(c, t.second.element(1), 0);
  EXPECT_TRUE(rejects(resealed(c), {"field 'split_first'"}));
  // A half out of range.
  Bytes d = *table_;
  nav::putU32(d, t.first.element(0), static_cast<std::uint32_t>(t.targets.count + 3));
  EXPECT_TRUE(rejects(resealed(d), {"field 'split_first'"}));
}

TEST_F(NavAssetStructure, ADistanceTableFirstSlotThatDoesNotLeadCloser) {
  Bytes b = *table_;
  const TwoLevelLayout t = twoLevelLayout(b);
  const HierarchyLayout h = hierarchyLayout(b);
  const std::size_t nodes = static_cast<std::size_t>(h.subgoalOfNode.count);
  std::vector<std::uint32_t> nodeOf(static_cast<std::size_t>(nav::getU32(b, t.count)), kNone);
  for (std::size_t u = 0; u < nodes; ++u)
    nodeOf[nav::getU32(b, h.subgoalOfNode.element(u))] = static_cast<std::uint32_t>(u);
  const auto dist = [&](std::size_t u, std::size_t v) {
    return nav::getF64(b, h.tableDistance.element(u * nodes + v));
  };
  // Find (u, t) and a global edge slot of u whose target is not closer to t.
  bool edited = false;
  for (std::size_t u = 0; u < nodes && !edited; ++u) {
    const std::uint32_t id = nav::getU32(b, h.subgoalOfNode.element(u));
    const std::uint32_t begin = nav::getU32(b, t.offsets.element(id));
    const std::uint32_t globalEnd = nav::getU32(b, t.globalEnds.element(id));
    for (std::size_t target = 0; target < nodes && !edited; ++target) {
      if (target == u || !std::isfinite(dist(u, target))) continue;
      for (std::uint32_t slot = 0; begin + slot < globalEnd; ++slot) {
        const std::uint32_t next = nodeOf[nav::getU32(b, t.targets.element(begin + slot))];
        if (dist(next, target) <= dist(u, target) - 0.5) continue;
        nav::putLE(b, h.tableFirstSlot.element(u * nodes + target), slot, 2);
        edited = true;
        break;
      }
    }
  }
  ASSERT_TRUE(edited) << "no global subgoal with an edge leading away: use a larger test map";
  EXPECT_TRUE(rejects(resealed(b), {"section SGHI", "field 'table_first_slot'", "closer"}));
  // A slot past the subgoal's global edges.
  Bytes c = *table_;
  nav::putLE(c, h.tableFirstSlot.element(1), 0xFFF0, 2);
  EXPECT_TRUE(rejects(resealed(c), {"field 'table_first_slot'"}));
  // A diagonal entry that is not zero.
  Bytes d = *table_;
  nav::putF64(d, h.tableDistance.element(0), 3.0);
  EXPECT_TRUE(rejects(resealed(d), {"field 'table_distance'"}));
}

TEST_F(NavAssetStructure, ContractionEdgesThatDoNotClimbOrDoNotAddUp) {
  const HierarchyLayout h = hierarchyLayout(*contraction_);
  ASSERT_GT(h.upTarget.count, 0u);
  // An upward edge to its own low end.
  Bytes b = *contraction_;
  std::size_t low = 0;
  while (nav::getU32(b, h.upOffsets.element(low + 1)) == 0) ++low;  // first node with an edge
  nav::putU32(b, h.upTarget.element(0), static_cast<std::uint32_t>(low));
  EXPECT_TRUE(rejects(resealed(b), {"section SGHI", "field 'up_target'"}));
  // A length that is not the octile distance / sum of halves.
  Bytes c = *contraction_;
  nav::putF64(c, h.upLength.element(0), nav::getF64(c, h.upLength.element(0)) + 0.25);
  EXPECT_TRUE(rejects(resealed(c), {"field 'up_length'"}));
  Bytes n = *contraction_;
  nav::putF64(n, h.upLength.element(0), std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(rejects(resealed(n), {"field 'up_length'"}));
  // An unknown search code.
  Bytes s = *contraction_;
  nav::putU32(s, h.search, 9);
  EXPECT_TRUE(rejects(resealed(s), {"field 'search'", "is 9"}));
}

TEST_F(NavAssetStructure, TrailingBytesInASection) {
  auto sections = nav::splitSections(*simple_);
  for (auto& s : sections)
    if (s.type == "GRID") s.bytes.push_back(0);
  EXPECT_TRUE(rejects(nav::assemble(sections), {"section GRID", "follow the last field"}));
}

}  // namespace
}  // namespace sgrl::test
