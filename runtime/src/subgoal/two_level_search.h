#pragma once
// The A* of the two-level subgoal graph (TwoLevelSubgoalGraph::findPath) as a template on
// its heuristic: the octile distance for the graph itself, landmark (ALT) bounds for the
// subgoal hierarchy's HierarchySearch::Landmarks. Not API.

#include <utility>

#include "search/path_query.h"
#include "search/search_heap.h"
#include "sgrl/octile.h"
#include "subgoal/two_level_query.h"

namespace sgrl::detail {

/// The octile distance to the goal (the two-level graph's own heuristic).
struct OctileToGoal {
  Cell goal;
  void begin(const TwoLevelQueryState&) {}
  double operator()(std::uint32_t, Cell cell) const { return octileDistance(cell, goal); }
};

template <class Heuristic>
PathStatus TwoLevelQuery::search(const TwoLevelSubgoalGraph& graph, Cell start, Cell goal, TwoLevelQueryState& ws,
                                 GridPath& out, Heuristic& heuristic) {
  using TwoLevelQueryFlags::goalSlotOf;
  using TwoLevelQueryFlags::hasGoalLink;
  using TwoLevelQueryFlags::kExpanded;
  using TwoLevelQueryFlags::kNoNode;
  using TwoLevelQueryFlags::kUnreached;
  // Node ids: subgoals 0..n-1; a start that is no subgoal is n; the goal is always n + 1
  // (reached through its links, so a goal subgoal needs no special expansion).
  const std::uint32_t n = static_cast<std::uint32_t>(graph.cells_.size());
  const std::uint32_t startCode = graph.clearance_.code(start.x, start.y);
  const std::uint32_t goalCode = graph.clearance_.code(goal.x, goal.y);
  const std::uint32_t startId = startCode < n ? startCode : n;
  const std::uint32_t goalId = n + 1;

  prepare(graph, ws);
  linkGoal(graph, goal, goalCode, ws);
  heuristic.begin(ws);
  if (ws.goalLinks.empty()) return out.status = PathStatus::Unreachable;
  TwoLevelQueryState::NodeState* const states = ws.states.data();
  TwoLevelQueryState::NodeParent* const parents = ws.parents.data();
  const TwoLevelQueryState::GoalLink* const links = ws.goalLinks.data();
  QuadKeyHeap heap(ws.heap);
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
  using Key = QuadKeyHeap::Key;
  constexpr Key kNoKey = QuadKeyHeap::kSentinel;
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
        parents[goalId] = {id, graph.kNone};
        heap.push(QuadKeyHeap::makeKey(viaNode, 0.0f, goalId));
      }
    }
    const double h = heuristic(id, cell);
    const double f = g + h;
    if (!(f < bound)) return;
    SGRL_PREFETCH_READ(graph.edges_.data() + state.firstEdge);  // what its expansion reads first
    queue(QuadKeyHeap::makeKey(f, static_cast<float>(h), id));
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
      parents[startId] = {kNoNode, graph.kNone};
      state.info |= kExpanded;
      graph.clearance_.forEachDirectHReachable(start, [&](std::uint32_t id, Cell cell) SGRL_LAMBDA_FORCE_INLINE {
        relax(id, cell, octileDistance(start, cell), startId, graph.kNone);
      });
    } else {
      improve(state, startId, start, 0.0, kNoNode, graph.kNone);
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
    const std::uint32_t id = QuadKeyHeap::nodeOf(key);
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
    for (std::uint32_t e = first; e < globalEnd; ++e) SGRL_PREFETCH_WRITE(&states[graph.edges_[e].target]);
    if (!heap.empty()) {
      const auto& next = states[QuadKeyHeap::nodeOf(heap.top())];
      for (std::uint32_t e = next.firstEdge, end = next.globalEnd; e < end; ++e)
        SGRL_PREFETCH_WRITE(&states[graph.edges_[e].target]);
    }
    const Cell here{node.x, node.y};
    // A local node is the start or one of its subgoals (or a goal subgoal entered from
    // one): it reaches the goal's own local subgoals over local-local edges (a global
    // node's local range is empty).
    for (std::uint32_t e = globalEnd; e < localEnd; ++e) {
      const TwoLevelSubgoalGraph::Edge& edge = graph.edges_[e];
      const auto& target = states[edge.target];
      if (target.stamp != stamp || !hasGoalLink(target.info) || links[goalSlotOf(target.info)].via != graph.kNone)
        continue;
      const Cell there{edge.x, edge.y};
      relax(edge.target, there, nodeG + octileDistance(here, there), id, e);
    }
    // Global neighbours: other local subgoals are entered from the start side alone.
    // (Expanded neighbours are skipped before any cost is computed: the common case.)
    for (std::uint32_t e = first; e < globalEnd; ++e) {
      const TwoLevelSubgoalGraph::Edge& edge = graph.edges_[e];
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
  const auto cellOf = [&](std::uint32_t id) { return id < n ? graph.cells_[id] : start; };
  out.waypoints.push_back(cellOf(reversed.back()));
  for (std::size_t i = reversed.size() - 1; i-- > 0;) {
    const std::uint32_t id = reversed[i];
    if (parents[id].parentEdge != graph.kNone)
      appendMidpoints(graph, parents[id].parentEdge, false, ws.expandStack, out.waypoints);
    out.waypoints.push_back(cellOf(id));
  }
  const auto& link = links[goalSlotOf(states[reversed.front()].info)];
  if (link.via != graph.kNone) {
    appendMidpoints(graph, link.viaEdge, true, ws.expandStack,
                    out.waypoints);  // viaEdge runs via -> node
    out.waypoints.push_back(graph.cells_[link.via]);
  }
  if (!(out.waypoints.back() == goal)) out.waypoints.push_back(goal);
  out.length = waypointLength(out.waypoints);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl::detail
