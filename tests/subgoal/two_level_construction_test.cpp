// Two-level construction against a brute-force reference written here from the rule in
// two_level_subgoal_graph.h: subgoals visited in id order, every pair of current
// neighbours checked with a plain, unpruned Dijkstra (no shortcuts), h-reachability
// through s tested as c(p, s) + c(s, q) == h(p, q). The builder's pruned search and its
// short-witness shortcuts must reach exactly the same global/local split, edges and
// midpoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <vector>

#include "../search/search_oracles.h"
#include "sgrl/octile.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {
namespace {

constexpr std::uint32_t kSimpleEdge = 0xFFFFFFFFu;

struct ReferenceGraph {
  std::vector<Cell> cells;
  std::vector<bool> global;
  std::vector<std::map<std::uint32_t, std::uint32_t>> edges;  // neighbour -> midpoint (or kSimpleEdge)

  double cost(std::uint32_t a, std::uint32_t b) const { return octileDistance(cells[a], cells[b]); }

  // Distances from source over the graph without `removed`, expanding only the source
  // and global subgoals (the interior of a witness path must be global).
  std::vector<double> distancesFrom(std::uint32_t source, std::uint32_t removed) const {
    std::vector<double> dist(cells.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    dist[source] = 0.0;
    open.push({0.0, source});
    while (!open.empty()) {
      const auto [d, node] = open.top();
      open.pop();
      if (d > dist[node]) continue;
      if (node != source && !global[node]) continue;
      for (const auto& [next, via] : edges[node]) {
        if (next == removed) continue;
        if (d + cost(node, next) < dist[next]) {
          dist[next] = d + cost(node, next);
          open.push({dist[next], next});
        }
      }
    }
    return dist;
  }

  void tryMakeLocal(std::uint32_t s) {
    std::vector<std::uint32_t> around;
    for (const auto& [n, via] : edges[s]) around.push_back(n);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> added;
    for (std::size_t i = 0; i < around.size(); ++i) {
      const std::vector<double> dist = distancesFrom(around[i], s);
      for (std::size_t j = i + 1; j < around.size(); ++j) {
        const std::uint32_t p = around[i], q = around[j];
        const double need = cost(p, s) + cost(s, q);
        if (dist[q] <= need + 1e-9) continue;
        if (std::abs(need - cost(p, q)) > 1e-9) return;  // neither a witness nor h-reachable
        added.push_back({p, q});
      }
    }
    // The builder's densification cap (maxAddedEdges): more added edges than
    // neighbours keeps s global.
    if (added.size() > around.size()) return;
    global[s] = false;
    for (const auto& [p, q] : added) {
      edges[p][q] = s;
      edges[q][p] = s;
    }
  }

  void appendMidpoints(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& out) const {
    const std::uint32_t via = edges[a].at(b);
    if (via == kSimpleEdge) return;
    appendMidpoints(a, via, out);
    out.push_back(via);
    appendMidpoints(via, b, out);
  }
};

ReferenceGraph referenceConstruction(const SubgoalGraph& simple) {
  ReferenceGraph ref;
  const std::uint32_t n = static_cast<std::uint32_t>(simple.subgoalCount());
  for (std::uint32_t id = 0; id < n; ++id) ref.cells.push_back(simple.subgoal(id));
  ref.global.assign(n, true);
  ref.edges.resize(n);
  for (std::uint32_t id = 0; id < n; ++id)
    for (std::uint32_t b : simple.neighbours(id)) ref.edges[id][b] = kSimpleEdge;
  for (std::uint32_t s = 0; s < n; ++s) ref.tryMakeLocal(s);
  return ref;
}

struct MapCase {
  int width, height;
  double density;
  int rectangles;
};

TEST(TwoLevelConstruction, MatchesBruteForceReferenceOnRandomMaps) {
  // Sparse maps with rectangles give long edges and high degrees (like Boston_0_512),
  // dense ones many short edges.
  const MapCase cases[] = {{12, 9, 0.2, 0}, {30, 24, 0.02, 4}, {40, 30, 0.05, 6}, {36, 36, 0.0, 8}, {40, 30, 0.2, 1}};
  std::size_t totalLocal = 0, totalAdded = 0;
  for (const MapCase& c : cases)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Grid grid = test::randomMap(c.width, c.height, c.density, seed * 7919 + c.width, c.rectangles);
      const auto simple = SubgoalGraph::build(grid);
      const auto built = TwoLevelSubgoalGraph::build(grid);
      ASSERT_TRUE(simple.ok() && built.ok());
      const ReferenceGraph ref = referenceConstruction(*simple);
      ASSERT_EQ(built->subgoalCount(), ref.cells.size());
      for (std::uint32_t id = 0; id < ref.cells.size(); ++id) {
        SCOPED_TRACE("map " + std::to_string(c.width) + "x" + std::to_string(c.height) + " seed " +
                     std::to_string(seed) + " subgoal " + std::to_string(id));
        EXPECT_EQ(built->isGlobal(id), ref.global[id]);
        totalLocal += ref.global[id] ? 0 : 1;
        std::vector<std::uint32_t> neighbours = built->neighbours(id);
        std::sort(neighbours.begin(), neighbours.end());
        std::vector<std::uint32_t> expected;
        for (const auto& [b, via] : ref.edges[id]) {
          expected.push_back(b);
          totalAdded += via == kSimpleEdge ? 0 : 1;
        }
        ASSERT_EQ(neighbours, expected);
        for (std::uint32_t b : expected) {
          std::vector<std::uint32_t> midpoints;
          ref.appendMidpoints(id, b, midpoints);
          EXPECT_EQ(built->edgeMidpoints(id, b), midpoints) << "edge to " << b;
        }
      }
    }
  // The maps exercise both outcomes and the added edges.
  EXPECT_GT(totalLocal, 0u);
  EXPECT_GT(totalAdded, 0u);
}

}  // namespace
}  // namespace sgrl
