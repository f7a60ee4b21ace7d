// Query of the subgoal hierarchy: seeds from the start and goal connections, an upward
// bidirectional Dijkstra, local-only candidates, then expansion into simple-graph edges.
#include <algorithm>
#include <limits>

#include "search/path_query.h"
#include "search/workspace_state.h"
#include "sgrl/octile.h"
#include "sgrl/subgoal_hierarchy.h"
#include "subgoal/subgoal_hierarchy_query.h"
#include "subgoal/two_level_query.h"

namespace sgrl::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct MinHeapOrder {
  template <class Entry>
  bool operator()(const Entry& a, const Entry& b) const {
    return a.distance > b.distance;
  }
};

}  // namespace

// The subgoals directly h-reachable from cell, or the cell's own subgoal.
void SubgoalHierarchyQuery::connect(const SubgoalHierarchy& h, Cell cell, std::uint32_t code, int side,
                                    SubgoalHierarchyState& ws) {
  auto& contacts = ws.contacts[side];
  if (code < h.twoLevel_.subgoalCount()) {
    contacts.push_back({code, 0.0});
    return;
  }
  h.twoLevel_.clearance_.forEachDirectHReachable(cell, [&](std::uint32_t id, Cell at) {
    contacts.push_back({id, octileDistance(cell, at)});
  });
}

void SubgoalHierarchyQuery::appendTwoLevelEdge(const SubgoalHierarchy& h, std::uint32_t from, std::uint32_t to,
                                               SubgoalHierarchyState& ws, std::vector<Cell>& out) {
  const std::uint32_t edge = h.twoLevel_.findEdge(from, to);
  if (edge != h.kNone) TwoLevelQuery::appendMidpoints(h.twoLevel_, edge, false, ws.twoLevelStack, out);
}

// Appends the subgoals strictly between the two ends of upward edge `edge`, in order
// from its low end to its high end (or the reverse).
void SubgoalHierarchyQuery::appendEdge(const SubgoalHierarchy& h, std::uint32_t edge, bool highToLow,
                                       SubgoalHierarchyState& ws, std::vector<Cell>& out) {
  auto& stack = ws.stack;
  stack.clear();
  stack.push_back({edge, static_cast<std::uint8_t>(highToLow ? 1 : 0)});
  while (!stack.empty()) {
    const auto frame = stack.back();
    stack.pop_back();
    if (frame.kind == 2) {
      out.push_back(h.twoLevel_.cells_[h.subgoalOfNode_[frame.value]]);
      continue;
    }
    const SubgoalHierarchy::UpEdge& e = h.up_[frame.value];
    const bool reversed = frame.kind == 1;
    if (e.midpoint == h.kNone) {
      TwoLevelQuery::appendMidpoints(h.twoLevel_, e.first, reversed, ws.twoLevelStack, out);
      continue;
    }
    // Low .. high = (midpoint -> low) reversed, midpoint, (midpoint -> high); pushed backwards.
    if (!reversed) {
      stack.push_back({e.second, 0});
      stack.push_back({e.midpoint, 2});
      stack.push_back({e.first, 1});
    } else {
      stack.push_back({e.first, 0});
      stack.push_back({e.midpoint, 2});
      stack.push_back({e.second, 1});
    }
  }
}

SubgoalHierarchyState::LocalRoute SubgoalHierarchyQuery::bestLocalRoute(const SubgoalHierarchy& h,
                                                                        SubgoalHierarchyState& ws, Cell start,
                                                                        Cell goal, double bound) {
  const auto& tl = h.twoLevel_;
  const std::uint32_t stamp = ws.stamp;
  auto& marks = ws.goalContacts;
  // Contacts whose cost plus the octile distance on to the other end exceeds the bound
  // cannot be on a shorter route.
  for (const auto& b : ws.contacts[1])
    if (!tl.global_[b.subgoal] && b.cost + octileDistance(tl.cells_[b.subgoal], start) <= bound)
      marks[b.subgoal] = {stamp, b.cost};
  SubgoalHierarchyState::LocalRoute best{kInfinity, h.kNone, h.kNone};
  const auto tryRoute = [&](std::uint32_t a, double toA, std::uint32_t b, double between) {
    const auto& mark = marks[b];
    if (mark.stamp != stamp || toA + between + mark.cost >= best.cost) return;
    best = {toA + between + mark.cost, a, b};
  };
  for (const auto& a : ws.contacts[0]) {
    if (tl.global_[a.subgoal]) continue;
    const Cell here = tl.cells_[a.subgoal];
    if (a.cost + octileDistance(here, goal) > bound) continue;
    tryRoute(a.subgoal, a.cost, a.subgoal, 0.0);
    for (std::uint32_t e = tl.globalEnds_[a.subgoal], end = tl.offsets_[a.subgoal + 1]; e < end; ++e) {
      const auto& edge = tl.edges_[e];
      tryRoute(a.subgoal, a.cost, edge.target, octileDistance(here, Cell{edge.x, edge.y}));
    }
  }
  return best;
}

void SubgoalHierarchyQuery::appendSeedToStart(const SubgoalHierarchy& h, Cell start, std::uint32_t node,
                                              std::uint32_t via, std::uint32_t viaEdge, SubgoalHierarchyState& ws,
                                              std::vector<Cell>& out) {
  const auto& tl = h.twoLevel_;
  if (via != h.kNone) {
    if (!(tl.cells_[via] == start)) out.push_back(tl.cells_[via]);
    TwoLevelQuery::appendMidpoints(tl, viaEdge, false, ws.twoLevelStack, out);
  }
  if (!(tl.cells_[h.subgoalOfNode_[node]] == start)) out.push_back(tl.cells_[h.subgoalOfNode_[node]]);
}

void SubgoalHierarchyQuery::appendSeedToGoal(const SubgoalHierarchy& h, std::uint32_t via, std::uint32_t viaEdge,
                                             SubgoalHierarchyState& ws, std::vector<Cell>& out) {
  if (via == h.kNone) return;
  TwoLevelQuery::appendMidpoints(h.twoLevel_, viaEdge, true, ws.twoLevelStack, out);  // viaEdge runs via -> node
  out.push_back(h.twoLevel_.cells_[via]);
}

// A local-only route after the start: a (unless it is the start), the edge a-b expanded, b.
void SubgoalHierarchyQuery::appendLocalRoute(const SubgoalHierarchy& h, const SubgoalHierarchyState::LocalRoute& route,
                                             Cell start, SubgoalHierarchyState& ws, std::vector<Cell>& out) {
  const auto& cells = h.twoLevel_.cells_;
  if (!(cells[route.a] == start)) out.push_back(cells[route.a]);
  if (route.b != route.a) {
    appendTwoLevelEdge(h, route.a, route.b, ws, out);
    out.push_back(cells[route.b]);
  }
}

PathStatus SubgoalHierarchyQuery::findPathInHierarchy(const SubgoalHierarchy& h, Cell start, Cell goal,
                                                      SubgoalHierarchyState& ws, GridPath& out) {
  const auto& tl = h.twoLevel_;

  ws.prepare(h.subgoalOfNode_.size(), tl.subgoalCount());
  auto& nodes = ws.nodes;
  const std::uint32_t stamp = ws.stamp;
  const std::uint32_t startCode = tl.clearance_.code(start.x, start.y);
  const std::uint32_t goalCode = tl.clearance_.code(goal.x, goal.y);
  connect(h, start, startCode, 0, ws);
  connect(h, goal, goalCode, 1, ws);

  // Best meeting so far: a node reached from both sides, or (meeting none) the best
  // local-only route.
  const SubgoalHierarchyState::LocalRoute localRoute = bestLocalRoute(h, ws, start, goal, kInfinity);
  double best = localRoute.cost;
  std::uint32_t meeting = h.kNone;
  constexpr std::uint32_t kSeedFlag = SubgoalHierarchyState::kSeedFlag;
  const std::uint32_t localBase = static_cast<std::uint32_t>(h.subgoalOfNode_.size());  // heap ids of locals
  // parentCode: the upward edge that reached node, or h.kNone for a seed (recorded with its
  // local subgoal and two-level edge, if any, so that the answer can be expanded).
  const auto relax = [&](int side, std::uint32_t node, double d, std::uint32_t parentCode, std::uint32_t via,
                         std::uint32_t viaEdge) {
    auto& there = nodes[node].side[side];
    if (there.stamp == stamp && d >= there.distance) return;
    if (parentCode == h.kNone) {
      parentCode = kSeedFlag | static_cast<std::uint32_t>(ws.seeds[side].size());
      ws.seeds[side].push_back({via, viaEdge});
    }
    there = {d, parentCode, stamp};
    auto& heap = ws.heap[side];
    heap.push_back({d, node});
    std::push_heap(heap.begin(), heap.end(), MinHeapOrder{});
    const auto& other = nodes[node].side[1 - side];
    if (other.stamp == stamp && d + other.distance < best) {
      best = d + other.distance;
      meeting = node;
    }
  };
  // Global contacts are seeds; local ones enter the heap and link to their global
  // neighbours only when popped (most never are: the search stops first).
  for (int side = 0; side < 2; ++side)
    for (const auto& contact : ws.contacts[side]) {
      if (tl.global_[contact.subgoal]) {
        relax(side, h.nodeOfSubgoal_[contact.subgoal], contact.cost, h.kNone, h.kNone, h.kNone);
      } else {
        ws.heap[side].push_back({contact.cost, localBase + contact.subgoal});
        std::push_heap(ws.heap[side].begin(), ws.heap[side].end(), MinHeapOrder{});
      }
    }
  // Upward bidirectional Dijkstra; a side stops when its smallest key reaches best.
  for (;;) {
    auto& h0 = ws.heap[0];
    auto& h1 = ws.heap[1];
    const bool open0 = !h0.empty() && h0.front().distance < best;
    const bool open1 = !h1.empty() && h1.front().distance < best;
    if (!open0 && !open1) break;
    const int side = open0 && (!open1 || h0.front().distance <= h1.front().distance) ? 0 : 1;
    auto& heap = ws.heap[side];
    std::pop_heap(heap.begin(), heap.end(), MinHeapOrder{});
    const auto entry = heap.back();
    heap.pop_back();
    if (entry.node >= localBase) {  // a local contact: link it to its global neighbours
      const std::uint32_t id = entry.node - localBase;
      const Cell at = tl.cells_[id];
      ++ws.expanded;
      for (std::uint32_t e = tl.offsets_[id], end = tl.globalEnds_[id]; e < end; ++e) {
        const auto& edge = tl.edges_[e];
        relax(side, h.nodeOfSubgoal_[edge.target], entry.distance + octileDistance(at, Cell{edge.x, edge.y}), h.kNone,
              id, e);
      }
      continue;
    }
    const auto& here = nodes[entry.node].side[side];
    if (entry.distance > here.distance) continue;  // stale
    // Stall on demand: a higher neighbour already reached this side more cheaply proves
    // this distance is not shortest, so the node's edges cannot lie on a shortest path.
    bool stalled = false;
    for (std::uint32_t e = h.upOffsets_[entry.node], end = h.upOffsets_[entry.node + 1]; e < end; ++e) {
      const auto& there = nodes[h.up_[e].target].side[side];
      if (there.stamp == stamp && there.distance + h.up_[e].length < entry.distance) {
        stalled = true;
        break;
      }
    }
    if (stalled) continue;
    ++ws.expanded;
    for (std::uint32_t e = h.upOffsets_[entry.node], end = h.upOffsets_[entry.node + 1]; e < end; ++e)
      relax(side, h.up_[e].target, entry.distance + h.up_[e].length, e, h.kNone, h.kNone);
  }
  if (best == kInfinity) return out.status = PathStatus::Unreachable;

  auto& wp = out.waypoints;
  wp.push_back(start);
  if (meeting == h.kNone) {
    appendLocalRoute(h, localRoute, start, ws, wp);
  } else {
    const auto seedOf = [&](int side, std::uint32_t node) -> const SubgoalHierarchyState::Seed& {
      return ws.seeds[side][nodes[node].side[side].parentEdge & ~kSeedFlag];
    };
    // Start side: chain from the meeting node down to its seed, emitted seed first.
    auto& chain = ws.chain;
    chain.clear();
    std::uint32_t node = meeting;
    while (!(nodes[node].side[0].parentEdge & kSeedFlag)) {
      chain.push_back(nodes[node].side[0].parentEdge);
      node = h.lowEnd_[chain.back()];
    }
    const auto& startSeed = seedOf(0, node);
    appendSeedToStart(h, start, node, startSeed.via, startSeed.viaEdge, ws, wp);
    for (std::size_t i = chain.size(); i-- > 0;) {
      appendEdge(h, chain[i], false, ws, wp);
      wp.push_back(tl.cells_[h.subgoalOfNode_[h.up_[chain[i]].target]]);
    }
    // Goal side: from the meeting node down to the goal's seed.
    node = meeting;
    while (!(nodes[node].side[1].parentEdge & kSeedFlag)) {
      const std::uint32_t e = nodes[node].side[1].parentEdge;
      appendEdge(h, e, true, ws, wp);
      node = h.lowEnd_[e];
      wp.push_back(tl.cells_[h.subgoalOfNode_[node]]);
    }
    const auto& goalSeed = seedOf(1, node);
    appendSeedToGoal(h, goalSeed.via, goalSeed.viaEdge, ws, wp);
  }
  if (!(wp.back() == goal)) wp.push_back(goal);
  out.length = waypointLength(wp);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl::detail

namespace sgrl {

using detail::SubgoalHierarchyQuery;
using detail::SubgoalHierarchyState;

SubgoalHierarchyWorkspace::SubgoalHierarchyWorkspace() noexcept = default;
SubgoalHierarchyWorkspace::~SubgoalHierarchyWorkspace() = default;
SubgoalHierarchyWorkspace::SubgoalHierarchyWorkspace(SubgoalHierarchyWorkspace&&) noexcept = default;
SubgoalHierarchyWorkspace& SubgoalHierarchyWorkspace::operator=(SubgoalHierarchyWorkspace&&) noexcept = default;
std::size_t SubgoalHierarchyWorkspace::expandedCount() const { return state_ ? state_->expanded : 0; }

PathStatus SubgoalHierarchy::findPath(Cell start, Cell goal, SubgoalHierarchyWorkspace& workspace, GridPath& out,
                                      int snapRadius) const {
  SubgoalHierarchyState& ws = detail::stateOf(workspace.state_);
  if (search_ == HierarchySearch::TwoLevel) {
    const PathStatus status = twoLevel_.findPath(start, goal, ws.twoLevel, out, snapRadius);
    ws.expanded = ws.twoLevel.expandedCount();
    return status;
  }
  if (!beginPathQuery(twoLevel_.grid_, start, goal, snapRadius, out)) return out.status;
  ws.expanded = 0;
  if (twoLevel_.clearance_.directHReachable(out.start, out.goal)) return setDirectPath(out);
  if (search_ == HierarchySearch::Landmarks) {
    const PathStatus status = SubgoalHierarchyQuery::findPathWithLandmarks(*this, out.start, out.goal, ws, out);
    ws.expanded = ws.landmarkSearch.expanded;
    return status;
  }
  if (search_ == HierarchySearch::DistanceTable)
    return SubgoalHierarchyQuery::findPathInTable(*this, out.start, out.goal, ws, out);
  return SubgoalHierarchyQuery::findPathInHierarchy(*this, out.start, out.goal, ws, out);
}

}  // namespace sgrl
