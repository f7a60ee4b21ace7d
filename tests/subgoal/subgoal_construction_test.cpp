// Construction: subgoals (Definition 1) and direct-h-reachable edges (Definitions 2-3)
// checked against brute force over every cell pair of small random maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <utility>

#include "../search/search_oracles.h"
#include "sgrl/subgoal_graph.h"

namespace sgrl {
namespace {

TEST(Subgoals, ConvexCornersOfASingleBlock) {
  Grid grid(5, 5);
  grid.setBlocked(2, 2);
  std::set<std::pair<int, int>> subgoals;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      if (isSubgoalCell(grid, x, y)) subgoals.insert({x, y});
  const std::set<std::pair<int, int>> expected = {{1, 1}, {3, 1}, {1, 3}, {3, 3}};
  EXPECT_EQ(subgoals, expected);
  // The map border is no obstacle corner: an empty map has no subgoals.
  Grid open(6, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_FALSE(isSubgoalCell(open, x, y));
}

// Definition 2 evaluated literally: over all shortest (h-length) paths from s to t that
// are valid on the grid, is there at least one (h-reachable), and does none of them
// visit a subgoal other than s and t (direct)? Dynamic programming over the
// parallelogram of h-paths, independent of the library's clearance scans.
bool bruteDirectHReachable(const Grid& grid, const std::vector<std::vector<bool>>& isSubgoal, Cell s, Cell t) {
  const int dx = t.x - s.x, dy = t.y - s.y;
  const int ax = std::abs(dx), ay = std::abs(dy);
  const int diag = std::min(ax, ay), card = std::max(ax, ay) - diag;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const int cx = ax > ay ? sx : 0, cy = ax > ay ? 0 : sy;
  // Cell after i diagonal and j cardinal moves.
  const auto at = [&](int i, int j) { return Cell{s.x + i * sx + j * cx, s.y + i * sy + j * cy}; };
  const auto open = [&](Cell c) { return grid.free(c.x, c.y); };
  const auto diagonalOk = [&](Cell from) {
    return open({from.x + sx, from.y}) && open({from.x, from.y + sy}) && open({from.x + sx, from.y + sy});
  };
  std::vector<std::vector<char>> fromS(diag + 1, std::vector<char>(card + 1, 0)), toT = fromS;
  fromS[0][0] = open(s);
  for (int i = 0; i <= diag; ++i)
    for (int j = 0; j <= card; ++j) {
      if (i == 0 && j == 0) continue;
      const Cell c = at(i, j);
      if (!open(c)) continue;
      fromS[i][j] = (i > 0 && fromS[i - 1][j] && diagonalOk(at(i - 1, j))) || (j > 0 && fromS[i][j - 1]);
    }
  toT[diag][card] = open(t);
  for (int i = diag; i >= 0; --i)
    for (int j = card; j >= 0; --j) {
      if (i == diag && j == card) continue;
      const Cell c = at(i, j);
      if (!open(c)) continue;
      toT[i][j] = (i < diag && toT[i + 1][j] && diagonalOk(c)) || (j < card && toT[i][j + 1]);
    }
  if (!fromS[diag][card]) return false;
  for (int i = 0; i <= diag; ++i)
    for (int j = 0; j <= card; ++j) {
      if ((i == 0 && j == 0) || (i == diag && j == card)) continue;
      const Cell c = at(i, j);
      if (fromS[i][j] && toT[i][j] && isSubgoal[c.y][c.x]) return false;
    }
  return true;
}

TEST(SubgoalGraph, EdgesAreExactlyTheDirectHReachablePairs) {
  int edgesSeen = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int w = 6 + static_cast<int>(seed % 5) * 3, h = 5 + static_cast<int>(seed % 4) * 3;
    const Grid grid = test::randomMap(w, h, 0.08 + 0.03 * static_cast<double>(seed % 6), seed, seed % 3 == 0 ? 2 : 0);
    const auto built = SubgoalGraph::build(grid);
    ASSERT_TRUE(built.ok());
    const SubgoalGraph& graph = *built;
    std::vector<std::vector<bool>> isSubgoal(h, std::vector<bool>(w, false));
    std::size_t subgoals = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) isSubgoal[y][x] = isSubgoalCell(grid, x, y), subgoals += isSubgoal[y][x];
    ASSERT_EQ(graph.subgoalCount(), subgoals);
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::uint32_t a = 0; a < graph.subgoalCount(); ++a) {
      ASSERT_TRUE(isSubgoal[graph.subgoal(a).y][graph.subgoal(a).x]);
      for (const std::uint32_t b : graph.neighbours(a)) {
        EXPECT_NE(a, b);
        EXPECT_TRUE(edges.insert({a, b}).second) << "duplicate edge";
      }
    }
    for (std::uint32_t a = 0; a < graph.subgoalCount(); ++a)
      for (std::uint32_t b = 0; b < graph.subgoalCount(); ++b) {
        if (a == b) continue;
        const bool expected = bruteDirectHReachable(grid, isSubgoal, graph.subgoal(a), graph.subgoal(b));
        EXPECT_EQ(edges.count({a, b}) == 1, expected)
            << "seed " << seed << " (" << graph.subgoal(a).x << "," << graph.subgoal(a).y << ") -> ("
            << graph.subgoal(b).x << "," << graph.subgoal(b).y << ")";
        edgesSeen += expected;
      }
    // directHReachable between any two free cells agrees with brute force as well.
    for (const Cell a : test::randomFreeCells(grid, 15, seed))
      for (const Cell b : test::randomFreeCells(grid, 15, seed + 50))
        EXPECT_EQ(graph.clearance().directHReachable(a, b), a == b || bruteDirectHReachable(grid, isSubgoal, a, b))
            << "seed " << seed << " (" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")";
  }
  EXPECT_GT(edgesSeen, 200);
}

TEST(SubgoalGraph, RejectsOversizedMaps) {
  const auto built = SubgoalGraph::build(Grid(SubgoalClearance::kMaxSide + 1, 1));
  ASSERT_FALSE(built.ok());
  EXPECT_NE(built.message().find("65535"), std::string::npos);
}

}  // namespace
}  // namespace sgrl
