#pragma once
// The one A* over a simple subgoal graph (FindPath of Algorithm 1, conventions 4),
// shared by SubgoalGraph (CSR edges) and RepairableSubgoalGraph (an edge list per
// slot), and the per-thread state of its queries (what SubgoalQueryWorkspace hides).
// Not API.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "search/path_query.h"
#include "search/search_heap.h"
#include "search/workspace_state.h"
#include "sgrl/detail/portability.h"
#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/octile.h"
#include "sgrl/subgoal_clearance.h"

namespace sgrl::detail {

/// Node arrays reset by a generation stamp and the storage of a binary heap.
struct SubgoalQueryState {
  static constexpr std::uint32_t kNoParent = 0xFFFFFFFFu;
  struct Node {
    double g;
    std::uint32_t parent;
    std::uint32_t openStamp;    // g and parent valid for this query
    std::uint32_t closedStamp;  // expanded in this query
    std::uint32_t goalStamp;    // direct-h-reachable from the goal in this query
  };
  struct HeapEntry {
    double f;
    double g;
    std::uint32_t node;
  };
  /// Starts a query over nodeCount nodes: new stamp (arrays sized once per graph size).
  void prepare(std::size_t nodeCount) {
    if (nodes.size() != nodeCount) {
      nodes.assign(nodeCount, Node{0.0, kNoParent, 0, 0, 0});
      stamp = 0;
    }
    if (++stamp == 0) {  // wrapped: clear old stamps once so they cannot alias
      for (Node& node : nodes) node.openStamp = node.closedStamp = node.goalStamp = 0;
      stamp = 1;
    }
    expanded = 0;
  }
  std::vector<Node> nodes;
  std::vector<HeapEntry> heap;  // storage of the search heap (its size lives in the search)
  std::uint32_t stamp = 0;
  std::size_t expanded = 0;
};

/// FindPath of Algorithm 1 on the graph whose subgoal (slot) cells are
/// clearance.subgoals() (a slot of cell {-1, -1} is unused and has no edges):
/// TryDirectPath, else connect start and goal to their direct-h-reachable subgoals and
/// A* with the octile heuristic. forEachNeighbour(id, visit) calls visit(neighbourId)
/// for every edge of subgoal id. Contract of SubgoalGraph::findPath.
template <class ForEachNeighbour>
PathStatus findSubgoalPath(const Grid& grid, const SubgoalClearance& clearance, ForEachNeighbour&& forEachNeighbour,
                           Cell start, Cell goal, int snapRadius, SubgoalQueryState& ws, GridPath& out) {
  constexpr std::uint32_t kNoParent = SubgoalQueryState::kNoParent;
  if (!beginPathQuery(grid, start, goal, snapRadius, out)) return out.status;
  start = out.start;
  goal = out.goal;
  ws.expanded = 0;

  // TryDirectPath.
  if (clearance.directHReachable(start, goal)) return setDirectPath(out);

  // Node ids: subgoals 0..n-1; a start or goal that is no subgoal gets id n or n + 1.
  const auto& cells = clearance.subgoals();
  const std::uint32_t n = static_cast<std::uint32_t>(cells.size());
  const std::uint32_t startCode = clearance.code(start.x, start.y);
  const std::uint32_t goalCode = clearance.code(goal.x, goal.y);
  const std::uint32_t startId = startCode < n ? startCode : n;
  const std::uint32_t goalId = goalCode < n ? goalCode : n + 1;
  const auto cellOf = [&](std::uint32_t id) { return id < n ? cells[id] : (id == n ? start : goal); };

  ws.prepare(static_cast<std::size_t>(n) + 2);
  auto& nodes = ws.nodes;
  SearchHeap<SubgoalQueryState::HeapEntry> heap(ws.heap);
  const std::uint32_t stamp = ws.stamp;

  // Connect the goal: mark the subgoals it can reach directly.
  if (goalId == n + 1) {
    bool linked = false;
    clearance.forEachDirectHReachable(goal, [&](std::uint32_t id, Cell) {
      nodes[id].goalStamp = stamp;
      linked = true;
    });
    if (!linked) return out.status = PathStatus::Unreachable;
  }

  const auto relax = [&](std::uint32_t id, Cell cell, double g, std::uint32_t parent) SGRL_LAMBDA_FORCE_INLINE {
    auto& node = nodes[id];
    if (node.openStamp == stamp && (node.closedStamp == stamp || g >= node.g)) return;
    node.g = g;
    node.parent = parent;
    node.openStamp = stamp;
    heap.push({g + octileDistance(cell, goal), g, id});
  };
  // Connect the start: its direct-h-reachable subgoals are its successors.
  nodes[startId].g = 0.0;
  nodes[startId].parent = kNoParent;
  nodes[startId].openStamp = stamp;
  if (startId == n) {
    nodes[startId].closedStamp = stamp;
    clearance.forEachDirectHReachable(start, [&](std::uint32_t id, Cell cell) SGRL_LAMBDA_FORCE_INLINE {
      relax(id, cell, octileDistance(start, cell), startId);
    });
  } else {
    heap.push({octileDistance(start, goal), 0.0, startId});
  }

  bool reached = false;
  while (!heap.empty()) {
    const auto entry = heap.pop();
    auto& node = nodes[entry.node];
    if (node.closedStamp == stamp || entry.g > node.g) continue;  // stale entry
    node.closedStamp = stamp;
    ++ws.expanded;
    if (entry.node == goalId) {
      reached = true;
      break;
    }
    const Cell here = cells[entry.node];  // only subgoals are expanded here
    forEachNeighbour(entry.node, [&](std::uint32_t next) SGRL_LAMBDA_FORCE_INLINE {
      const Cell there = cells[next];
      relax(next, there, entry.g + octileDistance(here, there), entry.node);
    });
    if (node.goalStamp == stamp && goalId == n + 1)
      relax(goalId, goal, entry.g + octileDistance(here, goal), entry.node);
  }
  if (!reached) return out.status = PathStatus::Unreachable;

  for (std::uint32_t id = goalId; id != kNoParent; id = nodes[id].parent) out.waypoints.push_back(cellOf(id));
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  out.length = waypointLength(out.waypoints);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl::detail
