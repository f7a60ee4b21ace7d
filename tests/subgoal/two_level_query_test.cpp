// Two-level subgoal graph and the subgoal hierarchy over it (one typed suite, both
// answering the same queries): lengths against an independent Dijkstra and grid A*, the
// expanded sequence checked segment by segment with a brute-force direct-h-reachability
// test written here from the definitions, construction invariants, statuses, a sample
// of every shared scenario file, and concurrent queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>

#include "../search/search_oracles.h"
#include "concurrent_queries.h"
#include "import/import_map.h"
#include "import/scen.h"
#include "sgrl/grid_astar.h"
#include "sgrl/octile.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"
#include "test_paths.h"

namespace sgrl {
namespace {

// Exact octile length as (cardinal moves, diagonal moves): a + b*sqrt2 comparisons are
// exact on the pairs because sqrt2 is irrational.
struct Moves {
  int cardinal, diagonal;
  friend bool operator==(const Moves&, const Moves&) = default;
};
Moves movesBetween(Cell a, Cell b) {
  const int ax = std::abs(b.x - a.x), ay = std::abs(b.y - a.y);
  return {std::max(ax, ay) - std::min(ax, ay), std::min(ax, ay)};
}
Moves operator+(Moves a, Moves b) { return {a.cardinal + b.cardinal, a.diagonal + b.diagonal}; }

// Definition 1 written from the paper, on raw cells.
bool subgoalByDefinition(const Grid& grid, int x, int y) {
  if (grid.blocked(x, y)) return false;
  for (int dx : {-1, 1})
    for (int dy : {-1, 1})
      if (grid.blocked(x + dx, y + dy) && grid.free(x + dx, y) && grid.free(x, y + dy)) return true;
  return false;
}

// Brute force Definition 2/3: every cell on some shortest obstacle-free path from a to b
// (h(a, c) + h(c, b) = h(a, b)) is free and, except a and b, no subgoal; every move
// between two such cells that stays on a shortest path obeys conventions 2.
bool directlyHReachableBruteForce(const Grid& grid, Cell a, Cell b) {
  const Moves total = movesBetween(a, b);
  const auto onShortest = [&](Cell c) { return movesBetween(a, c) + movesBetween(c, b) == total; };
  for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y)
    for (int x = std::min(a.x, b.x); x <= std::max(a.x, b.x); ++x) {
      const Cell c{x, y};
      if (!onShortest(c)) continue;
      if (grid.blocked(x, y)) return false;
      if (!(c == a) && !(c == b) && subgoalByDefinition(grid, x, y)) return false;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          if (dx == 0 && dy == 0) continue;
          const Cell n{x + dx, y + dy};
          const Moves step = dx != 0 && dy != 0 ? Moves{0, 1} : Moves{1, 0};
          if (!onShortest(n) || !(movesBetween(a, c) + step == movesBetween(a, n))) continue;
          if (grid.blocked(n.x, n.y)) return false;
          if (dx != 0 && dy != 0 && (grid.blocked(x + dx, y) || grid.blocked(x, y + dy))) return false;
        }
    }
  return true;
}

template <class Graph, class Workspace>
void expectOptimalDirectSequence(const Grid& grid, const Graph& graph, Cell s, Cell g, double truth, Workspace& ws) {
  const GridPath path = graph.findPath(s, g, ws);
  if (std::isinf(truth)) {
    EXPECT_EQ(path.status, PathStatus::Unreachable);
    EXPECT_TRUE(path.waypoints.empty());
    return;
  }
  ASSERT_EQ(path.status, PathStatus::Found) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  EXPECT_NEAR(path.length, truth, 1e-9 * std::max(1.0, truth)) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  ASSERT_FALSE(path.waypoints.empty());
  EXPECT_EQ(path.waypoints.front(), s);
  EXPECT_EQ(path.waypoints.back(), g);
  double sum = 0.0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Cell a = path.waypoints[i - 1], b = path.waypoints[i];
    EXPECT_FALSE(a == b) << "repeated waypoint";
    EXPECT_TRUE(directlyHReachableBruteForce(grid, a, b))
        << "segment " << a.x << "," << a.y << " -> " << b.x << "," << b.y << " is not directly h-reachable";
    sum += octileDistance(a, b);
  }
  EXPECT_NEAR(sum, truth, 1e-9 * std::max(1.0, truth));
  for (std::size_t i = 1; i + 1 < path.waypoints.size(); ++i)
    EXPECT_TRUE(subgoalByDefinition(grid, path.waypoints[i].x, path.waypoints[i].y));
  const auto refinedLength = validCellPathLength(grid, refineToCells(path.waypoints));
  ASSERT_TRUE(refinedLength.has_value());
  EXPECT_NEAR(*refinedLength, truth, 1e-9 * std::max(1.0, truth));
}

// The graph kinds under test: the two-level graph, the hierarchy forced to search its
// contraction hierarchy (Automatic would pick the table or two-level A* on small maps),
// the hierarchy forced to use its distance table, and forced to use landmarks.
struct TwoLevelKind {
  using Graph = TwoLevelSubgoalGraph;
  using Workspace = TwoLevelQueryWorkspace;
  static constexpr const char* kName = "TwoLevel";
  static Result<Graph> build(const Grid& grid) { return Graph::build(grid); }
};
// The hierarchy with one search forced.
template <HierarchySearch kForced>
struct ForcedSearchKind {
  using Graph = SubgoalHierarchy;
  using Workspace = SubgoalHierarchyWorkspace;
  static constexpr HierarchySearch kSearch = kForced;
  static Result<Graph> build(const Grid& grid) { return Graph::build(grid, SubgoalHierarchySettings{kSearch}); }
};
struct HierarchyKind : ForcedSearchKind<HierarchySearch::Hierarchy> {
  static constexpr const char* kName = "Hierarchy";
};
struct DistanceTableKind {
  using Graph = SubgoalHierarchy;
  using Workspace = SubgoalHierarchyWorkspace;
  static constexpr const char* kName = "DistanceTable";
  static constexpr HierarchySearch kSearch = HierarchySearch::DistanceTable;
  // The largest random maps here have over 10,000 global subgoals (a table of gigabytes):
  // those are built with the automatic choice instead, which must fall back correctly.
  static Result<Graph> build(const Grid& grid) {
    Result<Graph> table = Graph::build(grid, SubgoalHierarchySettings{kSearch});
    return table.ok() ? std::move(table) : Graph::build(grid);
  }
};
// Two-level A* with landmark bounds (as many as fit).
struct LandmarksKind : ForcedSearchKind<HierarchySearch::Landmarks> {
  static constexpr const char* kName = "Landmarks";
};
template <class Kind>
class SubgoalLevelsQuery : public ::testing::Test {};
using Kinds = ::testing::Types<TwoLevelKind, HierarchyKind, DistanceTableKind, LandmarksKind>;
class KindName {
 public:
  template <class T>
  static std::string GetName(int) {
    return T::kName;
  }
};
TYPED_TEST_SUITE(SubgoalLevelsQuery, Kinds, KindName);

struct MapCase {
  int width, height;
  double density;
  int rectangles;
  int sources, goalsPerSource;
};

TYPED_TEST(SubgoalLevelsQuery, MatchesDijkstraOnRandomMaps) {
  using Kind = TypeParam;
  const MapCase cases[] = {
      {1, 1, 0.0, 0, 1, 1},      {2, 3, 0.2, 0, 3, 6},     {5, 5, 0.3, 0, 5, 10},      {9, 14, 0.15, 1, 6, 15},
      {24, 24, 0.1, 3, 6, 20},   {24, 24, 0.35, 0, 6, 20}, {40, 30, 0.05, 4, 6, 30},   {64, 48, 0.2, 6, 4, 30},
      {64, 64, 0.05, 10, 4, 30}, {128, 96, 0.3, 0, 2, 30}, {256, 256, 0.1, 20, 1, 40}, {256, 256, 0.0, 40, 1, 40},
  };
  typename Kind::Workspace ws;
  for (const MapCase& c : cases)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Grid grid = test::randomMap(c.width, c.height, c.density, seed * 7919 + c.width, c.rectangles);
      const auto built = Kind::build(grid);
      ASSERT_TRUE(built.ok());
      for (const Cell s : test::randomFreeCells(grid, c.sources, seed + 3)) {
        const auto dist = test::dijkstraFrom(grid, s);
        for (const Cell g : test::randomFreeCells(grid, c.goalsPerSource, seed * 17 + s.x + s.y))
          expectOptimalDirectSequence(grid, *built, s, g, dist[grid.index(g.x, g.y)], ws);
      }
    }
}

TYPED_TEST(SubgoalLevelsQuery, EverySubgoalToEveryCellOnPillarAndRoomMaps) {
  using Kind = TypeParam;
  // Pillars and rooms give many subgoals, local ones and added edges.
  Grid pillars(17, 13);
  for (int y = 2; y < 13; y += 3)
    for (int x = 2; x < 17; x += 4) pillars.setBlocked(x, y);
  Grid rooms = test::randomMap(30, 22, 0.04, 5, 5);
  for (const Grid* grid : {&pillars, &rooms}) {
    const auto built = Kind::build(*grid);
    ASSERT_TRUE(built.ok());
    if constexpr (std::is_same_v<Kind, TwoLevelKind>)
      EXPECT_LT(built->globalSubgoalCount(), built->subgoalCount()) << "some subgoal should be local";
    else
      EXPECT_EQ(built->search(), Kind::kSearch);
    typename Kind::Workspace ws;
    for (std::uint32_t id = 0; id < built->subgoalCount(); id += 3) {
      const Cell s = built->subgoal(id);
      const auto dist = test::dijkstraFrom(*grid, s);
      for (int y = 0; y < grid->height(); ++y)
        for (int x = 0; x < grid->width(); ++x)
          if (grid->free(x, y)) {
            expectOptimalDirectSequence(*grid, *built, s, {x, y}, dist[grid->index(x, y)], ws);
            expectOptimalDirectSequence(*grid, *built, {x, y}, s, dist[grid->index(x, y)], ws);
          }
    }
  }
}

TEST(TwoLevelConstruction, SubgoalsMatchSimpleGraphAndAddedEdgesAreHReachableChains) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Grid grid = test::randomMap(70, 50, 0.12, seed, 6);
    const auto twoLevel = TwoLevelSubgoalGraph::build(grid);
    const auto simple = SubgoalGraph::build(grid);
    ASSERT_TRUE(twoLevel.ok() && simple.ok());
    ASSERT_EQ(twoLevel->subgoalCount(), simple->subgoalCount());
    std::size_t global = 0;
    for (std::uint32_t id = 0; id < twoLevel->subgoalCount(); ++id) {
      const Cell a = twoLevel->subgoal(id);
      EXPECT_TRUE(subgoalByDefinition(grid, a.x, a.y));
      global += twoLevel->isGlobal(id) ? 1 : 0;
      // Every simple-graph edge survives; every edge is a chain of directly h-reachable
      // subgoals whose length is the octile distance of its ends (an h-reachable edge).
      const auto neighbours = twoLevel->neighbours(id);
      for (std::uint32_t b : simple->neighbours(id))
        EXPECT_NE(std::find(neighbours.begin(), neighbours.end(), b), neighbours.end());
      for (std::uint32_t b : neighbours) {
        std::vector<Cell> chain{a};
        for (std::uint32_t m : twoLevel->edgeMidpoints(id, b)) chain.push_back(twoLevel->subgoal(m));
        chain.push_back(twoLevel->subgoal(b));
        double length = 0.0;
        for (std::size_t i = 1; i < chain.size(); ++i) {
          EXPECT_TRUE(directlyHReachableBruteForce(grid, chain[i - 1], chain[i]));
          length += octileDistance(chain[i - 1], chain[i]);
        }
        EXPECT_NEAR(length, octileDistance(a, twoLevel->subgoal(b)), 1e-9);
      }
    }
    EXPECT_EQ(global, twoLevel->globalSubgoalCount());
  }
}

TYPED_TEST(SubgoalLevelsQuery, StatusesSnappingAndWorldCoordinates) {
  using Kind = TypeParam;
  Grid grid(30, 9);
  grid.setBlocked(CellRect{14, 0, 16, 9});
  grid.setBlocked(CellRect{0, 0, 6, 9});
  grid.setBlocked(CellRect{20, 3, 22, 5});
  const auto built = Kind::build(grid);
  typename Kind::Workspace ws;
  const GridPath across = built->findPath(Cell{8, 4}, Cell{25, 4}, ws);
  EXPECT_EQ(across.status, PathStatus::Unreachable);
  EXPECT_TRUE(across.waypoints.empty());
  EXPECT_EQ(built->findPath(Cell{1, 4}, Cell{10, 4}, ws).status, PathStatus::StartBlocked);
  EXPECT_EQ(built->findPath(Cell{10, 4}, Cell{1, 4}, ws).status, PathStatus::GoalBlocked);
  EXPECT_EQ(built->findPath(Cell{14, 4}, Cell{10, 4}, ws, 0).status, PathStatus::StartBlocked);
  // (15, 4) is inside the wall: snapped 1 cell right to (16, 4).
  const GridPath snapped = built->findPath(Cell{15, 4}, Cell{27, 2}, ws);
  ASSERT_TRUE(snapped.found());
  EXPECT_TRUE(snapped.startSnapped);
  EXPECT_EQ(snapped.start, (Cell{16, 4}));
  EXPECT_NEAR(snapped.length, test::dijkstraFrom(grid, {16, 4})[grid.index(27, 2)], 1e-9);
  Grid scaled(20, 20, 0.5, Vec2{-3.0, 2.0});
  scaled.setBlocked(CellRect{5, 0, 6, 15});
  const auto world = Kind::build(scaled);
  const GridPath path = world->findPath(Vec2{-2.9, 2.1}, Vec2{6.9, 2.1}, ws);
  ASSERT_TRUE(path.found());
  EXPECT_EQ(path.goal, (Cell{19, 0}));
  EXPECT_NEAR(path.length, test::dijkstraFrom(scaled, {0, 0})[scaled.index(19, 0)], 1e-9);
}

TYPED_TEST(SubgoalLevelsQuery, RepeatedGoalReusesItsLinksCorrectly) {
  using Kind = TypeParam;
  // Many starts to one goal (the cached goal links), then other graphs and goals.
  const Grid grid = test::randomMap(90, 70, 0.15, 21, 8);
  const Grid other = test::randomMap(90, 70, 0.15, 22, 8);
  const auto a = Kind::build(grid);
  const auto b = Kind::build(other);
  typename Kind::Workspace ws;
  const Cell goal = test::randomFreeCells(grid, 1, 4).front();
  const auto dist = test::dijkstraFrom(grid, goal);  // symmetric costs: distances to the goal
  for (const Cell s : test::randomFreeCells(grid, 30, 9)) {
    expectOptimalDirectSequence(grid, *a, s, goal, dist[grid.index(s.x, s.y)], ws);
    if (other.free(goal.x, goal.y) && other.free(s.x, s.y))
      expectOptimalDirectSequence(other, *b, s, goal, test::dijkstraFrom(other, s)[other.index(goal.x, goal.y)], ws);
  }
}

TYPED_TEST(SubgoalLevelsQuery, SampleOfEverySharedScenarioMatchesOptimalLengths) {
  using Kind = TypeParam;
  const std::string mapsDir = test::mapPath("movingai");
  if (mapsDir.empty()) GTEST_SKIP() << "no MovingAI maps";
  std::vector<std::filesystem::path> scens;
  for (const auto& entry : std::filesystem::directory_iterator(mapsDir))
    if (entry.path().extension() == ".scen") scens.push_back(entry.path());
  std::sort(scens.begin(), scens.end());
  ASSERT_FALSE(scens.empty());
  typename Kind::Workspace ws;
  for (const auto& scenPath : scens) {
    std::filesystem::path mapPath = scenPath;
    mapPath.replace_extension();  // X.map.scen -> X.map
#ifndef NDEBUG
    // Unoptimised (sanitizer) builds: Boston's open streets make its construction take
    // over a minute at -O0; the optimised suite covers it.
    if (mapPath.filename() == "Boston_0_512.map") continue;
#endif
    const auto map = tools::importMap(mapPath.string());
    const auto scen = tools::loadScen(scenPath.string());
    ASSERT_TRUE(map.ok()) << map.message();
    ASSERT_TRUE(scen.ok()) << scen.message();
    const Grid& grid = map->grid;
    const auto built = Kind::build(grid);
    ASSERT_TRUE(built.ok());
    const std::size_t stride = std::max<std::size_t>(1, scen->queries.size() / 60);
    for (std::size_t i = 0; i < scen->queries.size(); i += stride) {
      const auto& q = scen->queries[i];
      const Cell s = tools::scenToGridCell(q.start, grid.height()), g = tools::scenToGridCell(q.goal, grid.height());
      const GridPath path = built->findPath(s, g, ws, 0);
      if (q.unreachable()) {
        EXPECT_EQ(path.status, PathStatus::Unreachable) << scenPath << ":" << q.line;
        continue;
      }
      ASSERT_TRUE(path.found()) << scenPath << ":" << q.line;
      EXPECT_NEAR(path.length, q.optimalLength, q.tolerance) << scenPath << ":" << q.line;
      const auto refined = validCellPathLength(grid, refineToCells(path.waypoints));
      ASSERT_TRUE(refined.has_value()) << scenPath << ":" << q.line;
      EXPECT_NEAR(*refined, path.length, 1e-9 * std::max(1.0, path.length));
    }
  }
}

TYPED_TEST(SubgoalLevelsQuery, ConcurrentQueriesMatchSerial) {
  using Kind = TypeParam;
  const Grid grid = test::randomMap(200, 160, 0.2, 98, 12);
  const auto built = Kind::build(grid);
  ASSERT_TRUE(built.ok());
  const auto starts = test::randomFreeCells(grid, 200, 15);
  auto goals = test::randomFreeCells(grid, 200, 16);
  for (std::size_t i = 0; i < goals.size(); i += 5) goals[i] = goals[0];  // exercise the goal cache
  std::vector<GridPath> serial(starts.size());
  typename Kind::Workspace ws;
  for (std::size_t i = 0; i < starts.size(); ++i) serial[i] = built->findPath(starts[i], goals[i], ws);
  const auto parallel = test::findPathsConcurrently<typename Kind::Workspace>(*built, starts, goals);
  GridAStarWorkspace aws;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const GridPath truth = gridAStar(grid, starts[i], goals[i], aws);
    ASSERT_EQ(serial[i].status, truth.status);
    if (truth.found()) {
      EXPECT_NEAR(serial[i].length, truth.length, 1e-9 * std::max(1.0, truth.length));
    }
    for (const auto& results : parallel) {
      ASSERT_EQ(results[i].status, serial[i].status);
      ASSERT_EQ(results[i].length, serial[i].length);
      ASSERT_EQ(results[i].waypoints, serial[i].waypoints);
    }
  }
}

}  // namespace
}  // namespace sgrl
