// Query of the two-level subgoal graph: connect start and goal, A* over the global
// subgoals (plus the start's local subgoals), expand added edges into direct-h-reachable
// segments.
#include <algorithm>
#include <limits>

#include "search/path_query.h"
#include "search/search_heap.h"
#include "search/workspace_state.h"
#include "sgrl/octile.h"
#include "sgrl/two_level_subgoal_graph.h"
#include "subgoal/two_level_query.h"
#include "subgoal/two_level_search.h"

namespace sgrl {
namespace {

using detail::TwoLevelQueryFlags::goalSlotOf;
using detail::TwoLevelQueryFlags::kNoNode;
using detail::TwoLevelQueryFlags::kUnreached;
using detail::TwoLevelQueryFlags::slotInfo;

}  // namespace

TwoLevelQueryWorkspace::TwoLevelQueryWorkspace() noexcept = default;
TwoLevelQueryWorkspace::~TwoLevelQueryWorkspace() = default;
TwoLevelQueryWorkspace::TwoLevelQueryWorkspace(TwoLevelQueryWorkspace&&) noexcept = default;
TwoLevelQueryWorkspace& TwoLevelQueryWorkspace::operator=(TwoLevelQueryWorkspace&&) noexcept = default;
std::size_t TwoLevelQueryWorkspace::expandedCount() const { return state_ ? state_->expanded : 0; }

namespace detail {

void TwoLevelQuery::prepare(const TwoLevelSubgoalGraph& graph, TwoLevelQueryState& ws) {
  auto& states = ws.states;
  if (ws.layoutSerial != graph.serial_ || states.size() != graph.cells_.size() + 2) {
    // Node ids: subgoals 0..n-1, then the start (if no subgoal) and the goal, no edges.
    const std::size_t n = graph.cells_.size();
    states.assign(n + 2, TwoLevelQueryState::NodeState{kUnreached, 0, 0, 0, 0, 0, 0, 0});
    ws.parents.assign(n + 2, TwoLevelQueryState::NodeParent{kNoNode, kNoNode});
    for (std::size_t id = 0; id < n; ++id) {
      auto& state = states[id];
      state.firstEdge = graph.offsets_[id];
      state.globalEnd = graph.globalEnds_[id];
      state.localEnd = graph.global_[id] ? graph.globalEnds_[id] : graph.offsets_[id + 1];
      state.x = static_cast<std::uint16_t>(graph.cells_[id].x);
      state.y = static_cast<std::uint16_t>(graph.cells_[id].y);
    }
    ws.stamp = 0;
    ws.layoutSerial = graph.serial_;
    ws.cachedGraphSerial = 0;
  }
  if (++ws.stamp == 0) {  // wrapped: clear old stamps once so they cannot alias
    for (auto& state : states) state.stamp = 0;
    ws.stamp = 1;
  }
  ws.expanded = 0;
}

void TwoLevelQuery::appendMidpoints(const TwoLevelSubgoalGraph& graph, std::uint32_t edge, bool reversed,
                                    std::vector<TwoLevelExpandFrame>& stack, std::vector<Cell>& out) {
  if (graph.splits_[edge].first == graph.kNone) return;
  stack.clear();
  stack.push_back({edge, static_cast<std::uint8_t>(reversed ? 1 : 0)});
  while (!stack.empty()) {
    const auto frame = stack.back();
    stack.pop_back();
    if (frame.kind == 2) {  // value: the midpoint's cell, x | y << 16
      out.push_back(Cell{static_cast<int>(frame.value & 0xFFFFu), static_cast<int>(frame.value >> 16)});
      continue;
    }
    const TwoLevelSubgoalGraph::Split split = graph.splits_[frame.value];
    if (split.first == graph.kNone) continue;
    // The first half's edge ends at the midpoint and holds its cell (no look-up in cells_).
    const TwoLevelSubgoalGraph::Edge& toMidpoint = graph.edges_[split.first];
    const std::uint32_t midpoint = static_cast<std::uint32_t>(toMidpoint.x) | static_cast<std::uint32_t>(toMidpoint.y)
                                                                                  << 16;
    // In-order: first half, midpoint, second half (mirrored when reversed); pushed backwards.
    if (frame.kind == 0) {
      stack.push_back({split.second, 0});
      stack.push_back({midpoint, 2});
      stack.push_back({split.first, 0});
    } else {
      stack.push_back({split.first, 1});
      stack.push_back({midpoint, 2});
      stack.push_back({split.second, 1});
    }
  }
}

// Marks every node with a link to the goal: the goal's direct-h-reachable subgoals (or
// the goal subgoal itself), and for each local one also its neighbours through it.
// Runs right after prepare(), so a node stamped in this query is one with a link.
void TwoLevelQuery::linkGoal(const TwoLevelSubgoalGraph& graph, Cell goal, std::uint32_t goalCode,
                             TwoLevelQueryState& ws) {
  auto& states = ws.states;
  const std::uint32_t stamp = ws.stamp;
  auto& links = ws.goalLinks;
  if (ws.cachedGraphSerial == graph.serial_ && ws.cachedGoal == goal) {
    for (std::size_t slot = 0; slot < links.size(); ++slot) {
      auto& state = states[links[slot].node];
      state.g = kUnreached;
      state.stamp = stamp;
      state.info = slotInfo(slot);
    }
    return;
  }
  links.clear();
  const auto offer = [&](std::uint32_t id, double cost, std::uint32_t via, std::uint32_t viaEdge)
                         SGRL_LAMBDA_FORCE_INLINE {
                           auto& state = states[id];
                           if (state.stamp == stamp) {
                             auto& link = links[goalSlotOf(state.info)];
                             if (link.via != graph.kNone && cost < link.cost) link = {id, via, viaEdge, cost};
                             return;
                           }
                           state.g = kUnreached;
                           state.stamp = stamp;
                           state.info = slotInfo(links.size());
                           links.push_back({id, via, viaEdge, cost});
                         };
  // First the goal's own subgoals (direct links are never replaced: through another
  // subgoal is never shorter), then, for each local one, its global neighbours through
  // it. Its local neighbours are linked from the start side (only the start's local
  // subgoals can use them).
  if (goalCode < graph.cells_.size()) {
    offer(goalCode, 0.0, graph.kNone, graph.kNone);
  } else {
    graph.clearance_.forEachDirectHReachable(goal, [&](std::uint32_t id, Cell cell) SGRL_LAMBDA_FORCE_INLINE {
      offer(id, octileDistance(cell, goal), graph.kNone, graph.kNone);
    });
  }
  const std::size_t directCount = links.size();
  for (std::size_t i = 0; i < directCount; ++i) {
    const std::uint32_t b = links[i].node;
    if (graph.global_[b]) continue;
    const double toGoal = links[i].cost;
    const Cell bc = graph.cells_[b];
    for (std::uint32_t e = graph.offsets_[b], end = graph.globalEnds_[b]; e < end; ++e) {
      const TwoLevelSubgoalGraph::Edge& edge = graph.edges_[e];
      offer(edge.target, octileDistance(bc, Cell{edge.x, edge.y}) + toGoal, b, e);
    }
  }
  ws.cachedGraphSerial = graph.serial_;
  ws.cachedGoal = goal;
}

}  // namespace detail

std::vector<std::uint32_t> TwoLevelSubgoalGraph::edgeMidpoints(std::uint32_t a, std::uint32_t b) const {
  std::vector<std::uint32_t> ids;
  const std::uint32_t edge = findEdge(a, b);
  if (edge == kNone) return ids;
  std::vector<detail::TwoLevelExpandFrame> stack;
  std::vector<Cell> cells;
  detail::TwoLevelQuery::appendMidpoints(*this, edge, false, stack, cells);
  for (const Cell& c : cells) ids.push_back(clearance_.code(c.x, c.y));
  return ids;
}

PathStatus TwoLevelSubgoalGraph::findPath(Cell start, Cell goal, TwoLevelQueryWorkspace& workspace, GridPath& out,
                                          int snapRadius) const {
  using detail::TwoLevelQuery;
  using detail::TwoLevelQueryState;
  TwoLevelQueryState& ws = detail::stateOf(workspace.state_);
  if (!beginPathQuery(grid_, start, goal, snapRadius, out)) return out.status;
  start = out.start;
  goal = out.goal;
  ws.expanded = 0;

  if (clearance_.directHReachable(start, goal)) return setDirectPath(out);

  detail::OctileToGoal octile{goal};
  return TwoLevelQuery::search(*this, start, goal, ws, out, octile);
}

}  // namespace sgrl
