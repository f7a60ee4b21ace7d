#include "sgrl/subgoal_graph.h"

#include "sgrl/detail/portability.h"

#include <algorithm>
#include <string>

#include "sgrl/octile.h"
#include "search/search_heap.h"

namespace sgrl {
namespace {

constexpr std::uint32_t kNoParent = 0xFFFFFFFFu;

}  // namespace

void SubgoalQueryWorkspace::prepare(std::size_t nodeCount) {
  if (nodes_.size() != nodeCount) {
    nodes_.assign(nodeCount, Node{0.0, kNoParent, 0, 0, 0});
    stamp_ = 0;
  }
  if (++stamp_ == 0) {  // wrapped: clear old stamps once so they cannot alias
    for (Node& node : nodes_) node.openStamp = node.closedStamp = node.goalStamp = 0;
    stamp_ = 1;
  }
  expanded_ = 0;
}

Result<SubgoalGraph> SubgoalGraph::build(const Grid& planningGrid) {
  if (planningGrid.width() > SubgoalClearance::kMaxSide || planningGrid.height() > SubgoalClearance::kMaxSide)
    return Error{"subgoal graph: map of " + std::to_string(planningGrid.width()) + " x " +
                 std::to_string(planningGrid.height()) + " cells exceeds the limit of " +
                 std::to_string(SubgoalClearance::kMaxSide) + " cells per side; down-sample the map"};
  SubgoalGraph graph;
  graph.grid_ = planningGrid;
  graph.clearance_ = SubgoalClearance(planningGrid);
  const auto& subgoals = graph.clearance_.subgoals();
  graph.offsets_.reserve(subgoals.size() + 1);
  graph.offsets_.push_back(0);
  for (const Cell& s : subgoals) {
    graph.clearance_.forEachDirectHReachable(s, [&](std::uint32_t id, Cell) { graph.neighbours_.push_back(id); });
    graph.offsets_.push_back(static_cast<std::uint32_t>(graph.neighbours_.size()));
  }
  graph.neighbours_.shrink_to_fit();
  return graph;
}

std::size_t SubgoalGraph::memoryBytes() const {
  return clearance_.memoryBytes() + grid_.cellCount() + offsets_.capacity() * sizeof(std::uint32_t) +
         neighbours_.capacity() * sizeof(std::uint32_t);
}

PathStatus SubgoalGraph::findPath(Cell start, Cell goal, SubgoalQueryWorkspace& ws, GridPath& out,
                                  int snapRadius) const {
  if (!beginPathQuery(grid_, start, goal, snapRadius, out)) return out.status;
  start = out.start;
  goal = out.goal;
  ws.expanded_ = 0;

  // TryDirectPath.
  if (clearance_.directHReachable(start, goal)) return setDirectPath(out);

  // Node ids: subgoals 0..n-1; a start or goal that is no subgoal gets id n or n + 1.
  const auto& cells = clearance_.subgoals();
  const std::uint32_t n = static_cast<std::uint32_t>(cells.size());
  const std::uint32_t startCode = clearance_.code(start.x, start.y);
  const std::uint32_t goalCode = clearance_.code(goal.x, goal.y);
  const std::uint32_t startId = startCode < n ? startCode : n;
  const std::uint32_t goalId = goalCode < n ? goalCode : n + 1;
  const auto cellOf = [&](std::uint32_t id) { return id < n ? cells[id] : (id == n ? start : goal); };

  ws.prepare(static_cast<std::size_t>(n) + 2);
  auto& nodes = ws.nodes_;
  detail::SearchHeap<SubgoalQueryWorkspace::HeapEntry> heap(ws.heap_);
  const std::uint32_t stamp = ws.stamp_;

  // Connect the goal: mark the subgoals it can reach directly.
  if (goalId == n + 1) {
    bool linked = false;
    clearance_.forEachDirectHReachable(goal, [&](std::uint32_t id, Cell) {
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
    clearance_.forEachDirectHReachable(start, [&](std::uint32_t id, Cell cell) SGRL_LAMBDA_FORCE_INLINE {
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
    ++ws.expanded_;
    if (entry.node == goalId) {
      reached = true;
      break;
    }
    const Cell here = cells[entry.node];  // only subgoals are expanded here
    for (std::uint32_t i = offsets_[entry.node], end = offsets_[entry.node + 1]; i < end; ++i) {
      const std::uint32_t next = neighbours_[i];
      const Cell there = cells[next];
      relax(next, there, entry.g + octileDistance(here, there), entry.node);
    }
    if (node.goalStamp == stamp && goalId == n + 1) relax(goalId, goal, entry.g + octileDistance(here, goal), entry.node);
  }
  if (!reached) return out.status = PathStatus::Unreachable;

  for (std::uint32_t id = goalId; id != kNoParent; id = nodes[id].parent) out.waypoints.push_back(cellOf(id));
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  out.length = waypointLength(out.waypoints);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl
