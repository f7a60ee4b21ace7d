// Round trip of every graph kind: build, serialize, load; the loaded asset holds the
// same layers and answers every .scen query exactly as the freshly built one, and both
// match the .scen optimal lengths (independent truth, computed by the benchmark's authors).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "import/import_map.h"
#include "import/scen.h"
#include "nav_test_support.h"
#include "sgrl/grid_astar.h"
#include "test_paths.h"

namespace sgrl::test {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
#ifdef NDEBUG
constexpr bool kOptimised = !kSanitized;
#else
constexpr bool kOptimised = false;
#endif

struct Case {
  const char* map;
  NavGraphKind kind;
  HierarchySearch search;
  const char* expectDescription;  // graphDescription() of the built asset
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string map = info.param.map;
  std::string name = map.substr(0, map.find('.')) + "_" + navGraphKindName(info.param.kind);
  if (info.param.kind == NavGraphKind::Hierarchy) name += std::string("_") + hierarchySearchName(info.param.search);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

class NavAssetRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(NavAssetRoundTrip, LoadedAssetAnswersEveryScenQueryAsBuilt) {
  const Case& c = GetParam();
  const std::string path = mapPath(std::string("movingai/") + c.map);
  if (path.empty()) GTEST_SKIP() << c.map << " not found";
  Result<tools::ImportedMap> imported = tools::importMap(path);
  ASSERT_TRUE(imported.ok()) << imported.message();
  Result<tools::ScenFile> scen = tools::loadScen(path + ".scen");
  ASSERT_TRUE(scen.ok()) << scen.message();
  ASSERT_FALSE(scen->queries.empty());
  const Grid raw = imported->grid;

  NavAssetInput input = makeInput(raw, c.kind, noAlertCells(), c.search);
  Result<NavAsset> built = NavAsset::build(std::move(input));
  ASSERT_TRUE(built.ok()) << built.message();
  EXPECT_EQ(built->graphDescription(), c.expectDescription);
  // No alert cells: the planning grid is the raw map, so .scen lengths apply.
  ASSERT_EQ(built->planningGrid().cells(), raw.cells());

  const std::vector<std::uint8_t> bytes = built->serialize();
  Result<NavAsset> loaded = NavAsset::load(bytes.data(), bytes.size(), c.map);
  ASSERT_TRUE(loaded.ok()) << loaded.message();

  EXPECT_EQ(loaded->formatVersion(), NavAsset::kFormatVersion);
  EXPECT_EQ(loaded->grid(), raw);
  EXPECT_EQ(loaded->distanceMap().squaredCellDistances(), built->distanceMap().squaredCellDistances());
  EXPECT_EQ(loaded->distanceMap().outsideIsBlocked(), built->distanceMap().outsideIsBlocked());
  EXPECT_TRUE(sameBits(loaded->alert().robotRadius, 0.3));
  EXPECT_TRUE(sameBits(loaded->alert().safetyDistance, 0.2));
  EXPECT_EQ(loaded->planningGrid(), built->planningGrid());
  EXPECT_EQ(loaded->graphKind(), c.kind);
  EXPECT_EQ(loaded->graphDescription(), built->graphDescription());
  EXPECT_EQ(loaded->subgoalCount(), built->subgoalCount());
  EXPECT_EQ(loaded->edgeCount(), built->edgeCount());
  EXPECT_EQ(loaded->bakeInfo(), built->bakeInfo());
  EXPECT_EQ(loaded->bakeValue("seed"), "7");
  ASSERT_FALSE(loaded->sections().empty());
  EXPECT_EQ(loaded->sections().front().type, "GRID");
  if (const SubgoalHierarchy* h = loaded->hierarchy()) {
    EXPECT_EQ(h->search(), built->hierarchy()->search());
    EXPECT_EQ(h->nodeCount(), built->hierarchy()->nodeCount());
    EXPECT_EQ(h->shortcutCount(), built->hierarchy()->shortcutCount());
  }

  // Every query of the small maps in optimised builds (every 4th of the 512 x 512 maze);
  // every 2nd (every 20th) under the sanitizers / in Debug.
  const bool large = raw.width() >= 512;
  const std::size_t stride = kOptimised ? (large ? 4 : 1) : (large ? 20 : 2);
  NavQueryWorkspace wsBuilt, wsLoaded;
  GridPath fromBuilt, fromLoaded, fromAStar;
  GridAStarWorkspace wsAStar;
  std::size_t checked = 0, found = 0;
  for (std::size_t i = 0; i < scen->queries.size(); i += stride) {
    const tools::ScenQuery& q = scen->queries[i];
    const Cell start = tools::scenToGridCell(q.start, raw.height());
    const Cell goal = tools::scenToGridCell(q.goal, raw.height());
    built->findPath(start, goal, wsBuilt, fromBuilt);
    loaded->findPath(start, goal, wsLoaded, fromLoaded);
    ASSERT_TRUE(samePath(fromLoaded, fromBuilt)) << c.map << " line " << q.line;
    ++checked;
    if (q.unreachable()) {
      EXPECT_EQ(fromLoaded.status, PathStatus::Unreachable) << "line " << q.line;
      continue;
    }
    ASSERT_EQ(fromLoaded.status, PathStatus::Found) << "line " << q.line;
    ++found;
    // The .scen tolerance follows how the row prints its length (6 significant digits
    // here: up to 1e-5 relative); never looser than that, at least 1e-6 relative.
    const double tolerance = std::max(q.tolerance, 1e-6 * q.optimalLength);
    EXPECT_NEAR(fromLoaded.length, q.optimalLength, tolerance) << c.map << " line " << q.line;
    // And exactly the grid A* optimum on the raw map (every 5th checked query, every
    // 25th on the maze: A* is slow there).
    if ((i / stride) % (large ? 25 : 5) == 0) {
      gridAStar(raw, start, goal, wsAStar, fromAStar);
      ASSERT_EQ(fromAStar.status, PathStatus::Found) << "line " << q.line;
      EXPECT_NEAR(fromLoaded.length, fromAStar.length, 1e-9 * std::max(1.0, fromAStar.length)) << "line " << q.line;
    }
    // The waypoints are directly h-reachable in sequence: refined, a valid cell path of that length.
    const std::optional<double> cellLength =
        validCellPathLength(loaded->planningGrid(), refineToCells(fromLoaded.waypoints));
    ASSERT_TRUE(cellLength.has_value()) << "line " << q.line;
    EXPECT_NEAR(*cellLength, fromLoaded.length, 1e-9 * std::max(1.0, fromLoaded.length));
  }
  EXPECT_EQ(checked, (scen->queries.size() + stride - 1) / stride);
  EXPECT_GT(found, checked / 2);
}

INSTANTIATE_TEST_SUITE_P(
    Graphs, NavAssetRoundTrip,
    ::testing::Values(
        Case{"rmtst01.map", NavGraphKind::Simple, HierarchySearch::Automatic, "simple"},
        Case{"rmtst01.map", NavGraphKind::TwoLevel, HierarchySearch::Automatic, "two-level"},
        Case{"rmtst01.map", NavGraphKind::Hierarchy, HierarchySearch::DistanceTable,
             "hierarchy (distance-table search)"},
        Case{"rmtst01.map", NavGraphKind::Hierarchy, HierarchySearch::Hierarchy, "hierarchy (hierarchy search)"},
        Case{"rmtst01.map", NavGraphKind::Hierarchy, HierarchySearch::TwoLevel, "hierarchy (two-level search)"},
        Case{"rmtst01.map", NavGraphKind::Hierarchy, HierarchySearch::Landmarks, "hierarchy (landmarks search)"},
        Case{"den520d.map", NavGraphKind::Simple, HierarchySearch::Automatic, "simple"},
        Case{"den520d.map", NavGraphKind::TwoLevel, HierarchySearch::Automatic, "two-level"},
        Case{"den520d.map", NavGraphKind::Hierarchy, HierarchySearch::DistanceTable,
             "hierarchy (distance-table search)"},
        Case{"den520d.map", NavGraphKind::Hierarchy, HierarchySearch::Hierarchy, "hierarchy (hierarchy search)"},
        Case{"den520d.map", NavGraphKind::Hierarchy, HierarchySearch::TwoLevel, "hierarchy (two-level search)"},
        Case{"maze512-1-0.map", NavGraphKind::TwoLevel, HierarchySearch::Automatic, "two-level"},
        Case{"random512-10-0.map", NavGraphKind::Hierarchy, HierarchySearch::Automatic, "hierarchy (landmarks search)"},
        Case{"maze512-1-0.map", NavGraphKind::Hierarchy, HierarchySearch::Hierarchy, "hierarchy (hierarchy search)"},
        Case{"ost003d.map", NavGraphKind::Simple, HierarchySearch::Automatic, "simple"},
        Case{"ost003d.map", NavGraphKind::Hierarchy, HierarchySearch::DistanceTable,
             "hierarchy (distance-table search)"}),
    caseName);

// A loaded asset is a value that outlives the bytes it came from.
TEST(NavAssetRoundTrip, LoadCopiesTheBytes) {
  std::vector<std::uint8_t> bytes = smallAssetBytes(NavGraphKind::TwoLevel);
  Result<NavAsset> loaded = loadBytes(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  std::fill(bytes.begin(), bytes.end(), 0xAB);
  bytes.clear();
  bytes.shrink_to_fit();
  NavQueryWorkspace ws;
  GridPath path;
  EXPECT_EQ(loaded->findPath({1, 1}, {18, 18}, ws, path), PathStatus::Found);
  EXPECT_GT(path.length, 17.0);
  EXPECT_EQ(loaded->serialize(), smallAssetBytes(NavGraphKind::TwoLevel));
}

// Serializing a loaded asset gives back the same bytes (nothing lost or reordered).
TEST(NavAssetRoundTrip, ReserializingALoadedAssetGivesTheSameBytes) {
  for (NavGraphKind kind : {NavGraphKind::Simple, NavGraphKind::TwoLevel, NavGraphKind::Hierarchy})
    for (HierarchySearch search : {HierarchySearch::DistanceTable, HierarchySearch::Hierarchy,
                                   HierarchySearch::TwoLevel, HierarchySearch::Landmarks}) {
      if (kind != NavGraphKind::Hierarchy && search != HierarchySearch::DistanceTable) continue;
      const std::vector<std::uint8_t> bytes = smallAssetBytes(kind, search, 32);
      Result<NavAsset> loaded = loadBytes(bytes);
      ASSERT_TRUE(loaded.ok()) << loaded.message();
      EXPECT_EQ(loaded->serialize(), bytes) << navGraphKindName(kind) << " " << hierarchySearchName(search);
    }
}

// The face clearance rule travels in its own critical section (ACLR), which the default
// centre rule never writes, so older runtimes still read default assets.
TEST(NavAssetRoundTrip, TheFaceClearanceRuleIsKeptAndTheDefaultWritesNoSection) {
  Grid grid(20, 20, 0.2);
  grid.setBlocked({8, 8, 12, 12});
  AlertSettings faces{0.3, 0.1};
  faces.clearance = ClearanceRule::CellFaces;
  Result<NavAsset> built = NavAsset::build(makeInput(grid, NavGraphKind::Simple, faces));
  ASSERT_TRUE(built.ok()) << built.message();
  const std::vector<std::uint8_t> bytes = built->serialize();
  Result<NavAsset> loaded = loadBytes(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  EXPECT_EQ(loaded->alert().clearance, ClearanceRule::CellFaces);
  EXPECT_EQ(loaded->planningGrid(), planningGrid(loaded->distanceMap(), faces));
  EXPECT_EQ(loaded->serialize(), bytes);
  const auto hasSection = [](const NavAsset& asset, const char* type) {
    for (const NavSectionInfo& section : asset.sections())
      if (section.type == type) return true;
    return false;
  };
  EXPECT_TRUE(hasSection(*loaded, "ACLR"));
  Result<NavAsset> centres = NavAsset::build(makeInput(grid, NavGraphKind::Simple, AlertSettings{0.3, 0.1}));
  ASSERT_TRUE(centres.ok());
  Result<NavAsset> centresLoaded = loadBytes(centres->serialize());
  ASSERT_TRUE(centresLoaded.ok());
  EXPECT_FALSE(hasSection(*centresLoaded, "ACLR"));
  EXPECT_EQ(centresLoaded->alert().clearance, ClearanceRule::CellCentres);
  // The two rules differ on this map, so a reader that ignored ACLR would fail the check.
  EXPECT_NE(centres->planningGrid(), built->planningGrid());
}

}  // namespace
}  // namespace sgrl::test
