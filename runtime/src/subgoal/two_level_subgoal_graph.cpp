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

namespace sgrl {
namespace {

constexpr std::uint32_t kNoNode = 0xFFFFFFFFu;
constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kExpanded = 1;  // NodeState::info bit 0
constexpr std::uint32_t slotInfo(std::size_t slot) { return static_cast<std::uint32_t>(slot + 1) << 1; }
constexpr bool hasGoalLink(std::uint32_t info) { return (info >> 1) != 0; }
constexpr std::uint32_t goalSlotOf(std::uint32_t info) { return (info >> 1) - 1; }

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

  // Node ids: subgoals 0..n-1; a start that is no subgoal is n; the goal is always n + 1
  // (reached through its links, so a goal subgoal needs no special expansion).
  const std::uint32_t n = static_cast<std::uint32_t>(cells_.size());
  const std::uint32_t startCode = clearance_.code(start.x, start.y);
  const std::uint32_t goalCode = clearance_.code(goal.x, goal.y);
  const std::uint32_t startId = startCode < n ? startCode : n;
  const std::uint32_t goalId = n + 1;

  TwoLevelQuery::prepare(*this, ws);
  TwoLevelQuery::linkGoal(*this, goal, goalCode, ws);
  if (ws.goalLinks.empty()) return out.status = PathStatus::Unreachable;
  TwoLevelQueryState::NodeState* const states = ws.states.data();
  TwoLevelQueryState::NodeParent* const parents = ws.parents.data();
  const TwoLevelQueryState::GoalLink* const links = ws.goalLinks.data();
  detail::QuadKeyHeap heap(ws.heap);
  const std::uint32_t stamp = ws.stamp;
  {
    auto& goalState = states[goalId];
    goalState.g = kUnreached;
    goalState.stamp = stamp;
    goalState.info = 0;
  }
  // Cost of the best start-goal path found so far. The goal is offered as soon as a node
  // with a goal link is reached (not when it is expanded), so the bound is known early;
  // a node whose f is not below it can lead to no shorter path and is not queued (its g
  // is still recorded: that prunes its later, longer offers before any heap work).
  double bound = kUnreached;
  // The least key queued by the current expansion is held back here instead of being
  // pushed: when it is below the heap's top it is the next node to expand, and a push
  // and a pop are saved (the expansion order is exactly that of the plain heap).
  using Key = detail::QuadKeyHeap::Key;
  constexpr Key kNoKey = detail::QuadKeyHeap::kSentinel;
  Key heldBack = kNoKey;
  const auto queue = [&](Key key) SGRL_LAMBDA_FORCE_INLINE {
    if (key < heldBack) std::swap(key, heldBack);
    if (key != kNoKey) heap.push(key);
  };

  // Records g as the node's new best and queues it (the caller checked it improves).
  const auto improve = [&](TwoLevelQueryState::NodeState& state, std::uint32_t id, Cell cell, double g,
                           std::uint32_t parent, std::uint32_t edge) SGRL_LAMBDA_FORCE_INLINE {
    state.g = g;
    parents[id] = {parent, edge};
    if (hasGoalLink(state.info)) [[unlikely]] {
      const double viaNode = g + links[goalSlotOf(state.info)].cost;
      if (viaNode < bound) {
        bound = viaNode;
        states[goalId].g = viaNode;
        parents[goalId] = {id, kNone};
        heap.push(detail::QuadKeyHeap::makeKey(viaNode, 0.0f, goalId));
      }
    }
    const double h = octileDistance(cell, goal);
    const double f = g + h;
    if (!(f < bound)) return;
    SGRL_PREFETCH_READ(edges_.data() + state.firstEdge);  // what its expansion reads first
    queue(detail::QuadKeyHeap::makeKey(f, static_cast<float>(h), id));
  };
  const auto relax = [&](std::uint32_t id, Cell cell, double g, std::uint32_t parent, std::uint32_t edge)
                         SGRL_LAMBDA_FORCE_INLINE {
                           auto& state = states[id];
                           if (state.stamp != stamp) {
                             state.stamp = stamp;
                             state.info = 0;
                           } else if ((state.info & kExpanded) || g >= state.g) {
                             return;
                           }
                           improve(state, id, cell, g, parent, edge);
                         };
  {
    auto& state = states[startId];
    if (state.stamp != stamp) {  // (a goal-linked start keeps its link)
      state.stamp = stamp;
      state.info = 0;
    }
    if (startId == n) {
      // Connect the start: its direct-h-reachable subgoals of both levels.
      state.g = 0.0;
      parents[startId] = {kNoNode, kNone};
      state.info |= kExpanded;
      clearance_.forEachDirectHReachable(start, [&](std::uint32_t id, Cell cell) SGRL_LAMBDA_FORCE_INLINE {
        relax(id, cell, octileDistance(start, cell), startId, kNone);
      });
    } else {
      improve(state, startId, start, 0.0, kNoNode, kNone);
    }
  }

  bool reached = false;
  std::size_t expanded = 0;  // (a local: ws.expanded could alias the records written)
  while (true) {
    Key key;
    if (heldBack != kNoKey) {
      key = heap.empty() || heldBack < heap.top() ? heldBack : heap.replaceTop(heldBack);
      heldBack = kNoKey;
    } else if (!heap.empty()) {
      key = heap.pop();
    } else {
      break;
    }
    const std::uint32_t id = detail::QuadKeyHeap::nodeOf(key);
    auto& node = states[id];
    // An entry of an unexpanded node has the f of its best g (a stale one would leave
    // after the fresh one), so the node is expanded with its current g.
    if (node.info & kExpanded) continue;  // stale entry
    node.info |= kExpanded;
    ++expanded;
    if (id == goalId) {
      reached = true;
      break;
    }
    const double nodeG = node.g;
    const std::uint32_t first = node.firstEdge, globalEnd = node.globalEnd, localEnd = node.localEnd;
    // The neighbours' records are the cache misses of the search: ask for all at once,
    // and for those of the node likely expanded next, whose edges were asked for when
    // it was queued.
    for (std::uint32_t e = first; e < globalEnd; ++e) SGRL_PREFETCH_WRITE(&states[edges_[e].target]);
    if (!heap.empty()) {
      const auto& next = states[detail::QuadKeyHeap::nodeOf(heap.top())];
      for (std::uint32_t e = next.firstEdge, end = next.globalEnd; e < end; ++e)
        SGRL_PREFETCH_WRITE(&states[edges_[e].target]);
    }
    const Cell here{node.x, node.y};
    // A local node is the start or one of its subgoals (or a goal subgoal entered from
    // one): it reaches the goal's own local subgoals over local-local edges (a global
    // node's local range is empty).
    for (std::uint32_t e = globalEnd; e < localEnd; ++e) {
      const Edge& edge = edges_[e];
      const auto& target = states[edge.target];
      if (target.stamp != stamp || !hasGoalLink(target.info) || links[goalSlotOf(target.info)].via != kNone) continue;
      const Cell there{edge.x, edge.y};
      relax(edge.target, there, nodeG + octileDistance(here, there), id, e);
    }
    // Global neighbours: other local subgoals are entered from the start side alone.
    // (Expanded neighbours are skipped before any cost is computed: the common case.)
    for (std::uint32_t e = first; e < globalEnd; ++e) {
      const Edge& edge = edges_[e];
      auto& target = states[edge.target];
      const Cell there{edge.x, edge.y};
      double g;
      if (target.stamp != stamp) {
        target.stamp = stamp;
        target.info = 0;
        g = nodeG + octileDistance(here, there);
      } else {
        if (target.info & kExpanded) continue;
        g = nodeG + octileDistance(here, there);
        if (g >= target.g) continue;
      }
      improve(target, edge.target, there, g, id, e);
    }
  }
  ws.expanded = expanded;
  if (!reached) return out.status = PathStatus::Unreachable;

  // Abstract path back to the start, then forward with every added edge expanded.
  auto& reversed = ws.reversedPath;
  reversed.clear();
  for (std::uint32_t id = parents[goalId].parent; id != kNoNode; id = parents[id].parent) reversed.push_back(id);
  const auto cellOf = [&](std::uint32_t id) { return id < n ? cells_[id] : start; };
  out.waypoints.push_back(cellOf(reversed.back()));
  for (std::size_t i = reversed.size() - 1; i-- > 0;) {
    const std::uint32_t id = reversed[i];
    if (parents[id].parentEdge != kNone)
      TwoLevelQuery::appendMidpoints(*this, parents[id].parentEdge, false, ws.expandStack, out.waypoints);
    out.waypoints.push_back(cellOf(id));
  }
  const auto& link = links[goalSlotOf(states[reversed.front()].info)];
  if (link.via != kNone) {
    TwoLevelQuery::appendMidpoints(*this, link.viaEdge, true, ws.expandStack,
                                   out.waypoints);  // viaEdge runs via -> node
    out.waypoints.push_back(cells_[link.via]);
  }
  if (!(out.waypoints.back() == goal)) out.waypoints.push_back(goal);
  out.length = waypointLength(out.waypoints);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl
