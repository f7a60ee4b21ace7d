// Correctness of the two-level query's fast paths (no timing here): the 4-ary open list
// with held-back successors, the goal offered when a goal-linked node is reached and the
// pruning of nodes whose f reaches that bound. Dense random maps (many equal-f plateaus,
// many improved g values, hence stale heap entries), one workspace shared by two graphs
// in turn (layout switches, reused heap storage, goal links cached and invalidated), all
// checked against an independent grid Dijkstra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../search/search_oracles.h"
#include "sgrl/grid_path.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {
namespace {

void expectOptimal(const Grid& grid, const TwoLevelSubgoalGraph& graph, Cell s, Cell g, double truth,
                   TwoLevelQueryWorkspace& ws) {
  GridPath path;
  const PathStatus status = graph.findPath(s, g, ws, path, 0);
  if (std::isinf(truth)) {
    EXPECT_EQ(status, PathStatus::Unreachable) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
    return;
  }
  ASSERT_EQ(status, PathStatus::Found) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  EXPECT_NEAR(path.length, truth, 1e-9 * std::max(1.0, truth)) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  ASSERT_FALSE(path.waypoints.empty());
  EXPECT_EQ(path.waypoints.front(), s);
  EXPECT_EQ(path.waypoints.back(), g);
  // The waypoints must expand to a valid 8-connected cell path of the same length.
  const auto refined = validCellPathLength(grid, refineToCells(path.waypoints));
  ASSERT_TRUE(refined.has_value()) << s.x << "," << s.y << " -> " << g.x << "," << g.y;
  EXPECT_NEAR(*refined, truth, 1e-9 * std::max(1.0, truth));
}

TEST(TwoLevelQueryFastPaths, DenseRandomMapsWithOneWorkspaceForTwoGraphs) {
  struct Case {
    int width, height;
    double density;
    std::uint64_t seed;
  };
  const Case cases[] = {{96, 96, 0.10, 11}, {160, 120, 0.10, 12}, {128, 128, 0.25, 13}, {120, 80, 0.02, 14}};
  TwoLevelQueryWorkspace ws;
  for (const Case& c : cases) {
    // Two graphs queried in turn through the same workspace.
    const Grid gridA = test::randomMap(c.width, c.height, c.density, c.seed);
    const Grid gridB = test::randomMap(c.width, c.height, c.density, c.seed + 100);
    const auto graphA = TwoLevelSubgoalGraph::build(gridA);
    const auto graphB = TwoLevelSubgoalGraph::build(gridB);
    ASSERT_TRUE(graphA.ok() && graphB.ok());
    const auto sourcesA = test::randomFreeCells(gridA, 4, c.seed + 1);
    const auto sourcesB = test::randomFreeCells(gridB, 4, c.seed + 2);
    for (std::size_t i = 0; i < sourcesA.size() && i < sourcesB.size(); ++i) {
      const auto distA = test::dijkstraFrom(gridA, sourcesA[i]);
      const auto distB = test::dijkstraFrom(gridB, sourcesB[i]);
      const auto goalsA = test::randomFreeCells(gridA, 25, c.seed * 31 + i);
      const auto goalsB = test::randomFreeCells(gridB, 25, c.seed * 37 + i);
      for (std::size_t k = 0; k < goalsA.size() && k < goalsB.size(); ++k) {
        expectOptimal(gridA, *graphA, sourcesA[i], goalsA[k], distA[gridA.index(goalsA[k].x, goalsA[k].y)], ws);
        // Same goal again (its cached links), then the other graph (links invalidated).
        expectOptimal(gridA, *graphA, sourcesA[i], goalsA[k], distA[gridA.index(goalsA[k].x, goalsA[k].y)], ws);
        expectOptimal(gridB, *graphB, sourcesB[i], goalsB[k], distB[gridB.index(goalsB[k].x, goalsB[k].y)], ws);
      }
    }
  }
}

TEST(TwoLevelQueryFastPaths, EveryGoalFromSubgoalAndNonSubgoalStarts) {
  // All goals of one map from a few starts: covers goals that are subgoals (zero-cost
  // links), goals next to their start and unreachable pockets.
  const Grid grid = test::randomMap(48, 40, 0.3, 77);
  const auto graph = TwoLevelSubgoalGraph::build(grid);
  ASSERT_TRUE(graph.ok());
  std::vector<Cell> starts = test::randomFreeCells(grid, 3, 78);
  if (graph->subgoalCount() > 0) starts.push_back(graph->subgoal(0));
  if (graph->subgoalCount() > 1)
    starts.push_back(graph->subgoal(static_cast<std::uint32_t>(graph->subgoalCount() - 1)));
  TwoLevelQueryWorkspace ws;
  for (const Cell s : starts) {
    const auto dist = test::dijkstraFrom(grid, s);
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) {
        if (grid.blocked(x, y)) continue;
        expectOptimal(grid, *graph, s, Cell{x, y}, dist[grid.index(x, y)], ws);
      }
  }
}

}  // namespace
}  // namespace sgrl
