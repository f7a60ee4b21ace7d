// Local repair of the simple subgoal graph: after every edit of random edit sequences
// the repaired graph must equal a full rebuild by SubgoalGraph (separate code): same
// subgoal cells, same undirected edges as (cell, cell) pairs. Queries after repair are
// checked against an independent Dijkstra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../search/search_oracles.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_graph_repair.h"

namespace sgrl {
namespace {

std::size_t key(const Grid& grid, Cell c) { return grid.index(c.x, c.y); }

// Truth from a full SubgoalGraph rebuild.
void expectEqualsFullRebuild(const RepairableSubgoalGraph& repaired, const std::string& context) {
  const Grid& grid = repaired.grid();
  const auto rebuilt = SubgoalGraph::build(grid);
  ASSERT_TRUE(rebuilt.ok());
  std::vector<Cell> subgoals(rebuilt->clearance().subgoals().begin(), rebuilt->clearance().subgoals().end());
  ASSERT_EQ(repaired.subgoalCells(), subgoals) << context;
  std::vector<std::pair<std::size_t, std::size_t>> truth;
  for (std::uint32_t a = 0; a < rebuilt->subgoalCount(); ++a)
    for (std::uint32_t b : rebuilt->neighbours(a)) {
      const std::size_t ka = key(grid, rebuilt->subgoal(a)), kb = key(grid, rebuilt->subgoal(b));
      if (ka < kb) truth.push_back({ka, kb});
    }
  std::sort(truth.begin(), truth.end());
  std::vector<std::pair<std::size_t, std::size_t>> got;
  for (const auto& [a, b] : repaired.edgeCellPairs()) got.push_back({key(grid, a), key(grid, b)});
  ASSERT_EQ(got.size(), truth.size()) << context;
  ASSERT_EQ(got, truth) << context;
  ASSERT_EQ(repaired.edgeCount(), truth.size()) << context;
  ASSERT_EQ(repaired.subgoalCount(), subgoals.size()) << context;
}

CellRect randomRect(std::mt19937_64& rng, const Grid& grid) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_int_distribution<int> px(-2, grid.width() + 1), py(-2, grid.height() + 1);
  const int k = kind(rng);
  int x0 = px(rng), y0 = py(rng);
  if (k == 0) {  // touching a border
    if (rng() % 2)
      x0 = (rng() % 2) ? 0 : grid.width() - 1;
    else
      y0 = (rng() % 2) ? 0 : grid.height() - 1;
  }
  if (k <= 4) return {x0, y0, x0 + 1, y0 + 1};  // single cell
  std::uniform_int_distribution<int> size(1, std::max(2, std::min(grid.width(), grid.height()) / 3));
  return {x0, y0, x0 + size(rng), y0 + size(rng)};
}

TEST(SubgoalRepair, EqualsFullRebuildAfterRandomEditSequences) {
  struct Case {
    int width, height;
    double density;
    int rectangles, edits;
  };
  const Case cases[] = {{1, 1, 0.0, 0, 10},    {2, 5, 0.3, 0, 20},    {7, 7, 0.2, 0, 40},    {16, 11, 0.1, 1, 60},
                        {30, 30, 0.25, 0, 60}, {40, 25, 0.05, 4, 60}, {64, 64, 0.15, 6, 30}, {120, 90, 0.1, 10, 15}};
  for (const Case& c : cases)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Grid start = test::randomMap(c.width, c.height, c.density, seed * 131 + c.width, c.rectangles);
      auto graph = RepairableSubgoalGraph::build(start);
      ASSERT_TRUE(graph.ok());
      expectEqualsFullRebuild(*graph, "initial");
      std::mt19937_64 rng(seed * 977 + c.height);
      for (int e = 0; e < c.edits; ++e) {
        const CellRect rect = randomRect(rng, graph->grid());
        const bool block = rng() % 2 == 0;
        graph->setCells(rect, block);
        expectEqualsFullRebuild(*graph, std::to_string(c.width) + "x" + std::to_string(c.height) + " seed " +
                                            std::to_string(seed) + " edit " + std::to_string(e) + " rect [" +
                                            std::to_string(rect.x0) + "," + std::to_string(rect.y0) + ")-[" +
                                            std::to_string(rect.x1) + "," + std::to_string(rect.y1) + ") " +
                                            (block ? "blocked" : "freed"));
        if (HasFatalFailure()) return;
      }
    }
}

TEST(SubgoalRepair, DoorTogglesAndWallDestructionMatchRebuild) {
  // Two rooms joined by a one-cell door that closes and opens repeatedly; then a wall
  // segment is destroyed and rebuilt.
  Grid grid(41, 21);
  grid.setBlocked(CellRect{20, 0, 21, 21});
  grid.setBlocked(20, 10, false);
  auto graph = RepairableSubgoalGraph::build(grid);
  ASSERT_TRUE(graph.ok());
  RepairQueryWorkspace ws;
  for (int round = 0; round < 4; ++round) {
    graph->setBlocked(CellRect{20, 10, 21, 11});
    expectEqualsFullRebuild(*graph, "door closed");
    EXPECT_EQ(graph->findPath(Cell{3, 3}, Cell{37, 17}, ws).status, PathStatus::Unreachable);
    graph->setFree(CellRect{20, 10, 21, 11});
    expectEqualsFullRebuild(*graph, "door open");
    const GridPath open = graph->findPath(Cell{3, 3}, Cell{37, 17}, ws);
    ASSERT_TRUE(open.found());
    EXPECT_NEAR(open.length, test::dijkstraFrom(graph->grid(), {3, 3})[graph->grid().index(37, 17)], 1e-9);
  }
  graph->setFree(CellRect{20, 2, 21, 8});
  expectEqualsFullRebuild(*graph, "wall destroyed");
  graph->setBlocked(CellRect{20, 2, 21, 8});
  expectEqualsFullRebuild(*graph, "wall rebuilt");
  EXPECT_GT(graph->lastRepair().rescannedSubgoals, 0u);
  // The whole map at once, and an out-of-map rect (no-op).
  graph->setBlocked(CellRect{-5, -5, 100, 100});
  expectEqualsFullRebuild(*graph, "all blocked");
  graph->setFree(CellRect{0, 0, 41, 21});
  expectEqualsFullRebuild(*graph, "all free");
  graph->setBlocked(CellRect{50, 50, 60, 60});
  expectEqualsFullRebuild(*graph, "outside");
}

TEST(SubgoalRepair, QueriesAfterRepairMatchDijkstra) {
  const Grid start = test::randomMap(80, 60, 0.18, 4242, 6);
  auto graph = RepairableSubgoalGraph::build(start);
  ASSERT_TRUE(graph.ok());
  std::mt19937_64 rng(77);
  RepairQueryWorkspace ws;
  for (int e = 0; e < 15; ++e) {
    graph->setCells(randomRect(rng, graph->grid()), rng() % 2 == 0);
    const Grid& grid = graph->grid();
    for (const Cell s : test::randomFreeCells(grid, 2, 100 + e)) {
      const auto dist = test::dijkstraFrom(grid, s);
      for (const Cell g : test::randomFreeCells(grid, 15, 200 + e)) {
        const GridPath path = graph->findPath(s, g, ws);
        const double truth = dist[grid.index(g.x, g.y)];
        if (std::isinf(truth)) {
          EXPECT_EQ(path.status, PathStatus::Unreachable);
          continue;
        }
        ASSERT_TRUE(path.found());
        EXPECT_NEAR(path.length, truth, 1e-9 * std::max(1.0, truth));
        const auto refined = validCellPathLength(grid, refineToCells(path.waypoints));
        ASSERT_TRUE(refined.has_value());
        EXPECT_NEAR(*refined, truth, 1e-9 * std::max(1.0, truth));
      }
    }
  }
}

TEST(SubgoalRepair, SmallEditTouchesOnlyALocalRegion) {
  const Grid grid = test::randomMap(200, 200, 0.2, 5, 0);
  auto graph = RepairableSubgoalGraph::build(grid);
  ASSERT_TRUE(graph.ok());
  graph->setBlocked(CellRect{100, 100, 102, 102});
  expectEqualsFullRebuild(*graph, "2x2");
  // Dense clutter stops every scan within a few cells: far fewer than all subgoals move.
  EXPECT_LT(graph->lastRepair().rescannedSubgoals, graph->subgoalCount() / 20);
  EXPECT_LT(graph->lastRepair().clearanceCells, grid.cellCount() / 20);
}

}  // namespace
}  // namespace sgrl
