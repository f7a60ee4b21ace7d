// Query of the subgoal hierarchy: seeds from the start and goal connections, an upward
// bidirectional Dijkstra, local-only candidates, then expansion into simple-graph edges.
#include <algorithm>
#include <limits>

#include "sgrl/octile.h"
#include "sgrl/subgoal_hierarchy.h"

namespace sgrl {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct MinHeapOrder {
  template <class Entry>
  bool operator()(const Entry& a, const Entry& b) const {
    return a.distance > b.distance;
  }
};

}  // namespace

void SubgoalHierarchyWorkspace::prepare(std::size_t nodeCount, std::size_t subgoalCount) {
  if (nodes_.size() != nodeCount || goalContacts_.size() != subgoalCount) {
    nodes_.assign(nodeCount, Node{});
    goalContacts_.assign(subgoalCount, GoalContactMark{0, 0.0});
    stamp_ = 0;
  }
  if (++stamp_ == 0) {  // wrapped: clear old stamps once so they cannot alias
    for (Node& node : nodes_) node.side[0].stamp = node.side[1].stamp = 0;
    for (GoalContactMark& mark : goalContacts_) mark.stamp = 0;
    stamp_ = 1;
  }
  for (int s = 0; s < 2; ++s) {
    heap_[s].clear();
    seeds_[s].clear();
    contacts_[s].clear();
    frontier_[s].clear();
  }
  expanded_ = 0;
}

// The subgoals directly h-reachable from cell, or the cell's own subgoal.
void SubgoalHierarchy::connect(Cell cell, std::uint32_t code, int side, SubgoalHierarchyWorkspace& ws) const {
  auto& contacts = ws.contacts_[side];
  if (code < twoLevel_.subgoalCount()) {
    contacts.push_back({code, 0.0});
    return;
  }
  twoLevel_.clearance_.forEachDirectHReachable(cell, [&](std::uint32_t id, Cell at) {
    contacts.push_back({id, octileDistance(cell, at)});
  });
}

void SubgoalHierarchy::appendTwoLevelEdge(std::uint32_t from, std::uint32_t to, SubgoalHierarchyWorkspace& ws,
                                          std::vector<Cell>& out) const {
  const std::uint32_t edge = twoLevel_.findEdge(from, to);
  if (edge != kNone) twoLevel_.appendMidpoints(edge, false, ws.twoLevel_.expandStack_, out);
}

// Appends the subgoals strictly between the two ends of upward edge `edge`, in order
// from its low end to its high end (or the reverse).
void SubgoalHierarchy::appendEdge(std::uint32_t edge, bool highToLow, SubgoalHierarchyWorkspace& ws,
                                  std::vector<Cell>& out) const {
  auto& stack = ws.stack_;
  stack.clear();
  stack.push_back({edge, static_cast<std::uint8_t>(highToLow ? 1 : 0)});
  while (!stack.empty()) {
    const auto frame = stack.back();
    stack.pop_back();
    if (frame.kind == 2) {
      out.push_back(twoLevel_.cells_[subgoalOfNode_[frame.value]]);
      continue;
    }
    const UpEdge& e = up_[frame.value];
    const bool reversed = frame.kind == 1;
    if (e.midpoint == kNone) {
      twoLevel_.appendMidpoints(e.first, reversed, ws.twoLevel_.expandStack_, out);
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

PathStatus SubgoalHierarchy::findPath(Cell start, Cell goal, SubgoalHierarchyWorkspace& ws, GridPath& out,
                                      int snapRadius) const {
  if (search_ == HierarchySearch::TwoLevel) {
    const PathStatus status = twoLevel_.findPath(start, goal, ws.twoLevel_, out, snapRadius);
    ws.expanded_ = ws.twoLevel_.expandedCount();
    return status;
  }
  if (!beginPathQuery(twoLevel_.grid_, start, goal, snapRadius, out)) return out.status;
  ws.expanded_ = 0;
  if (twoLevel_.clearance_.directHReachable(out.start, out.goal)) return setDirectPath(out);
  if (search_ == HierarchySearch::DistanceTable) return findPathInTable(out.start, out.goal, ws, out);
  return findPathInHierarchy(out.start, out.goal, ws, out);
}

SubgoalHierarchyWorkspace::LocalRoute SubgoalHierarchy::bestLocalRoute(SubgoalHierarchyWorkspace& ws, Cell start,
                                                                      Cell goal, double bound) const {
  const auto& tl = twoLevel_;
  const std::uint32_t stamp = ws.stamp_;
  auto& marks = ws.goalContacts_;
  // Contacts whose cost plus the octile distance on to the other end exceeds the bound
  // cannot be on a shorter route.
  for (const auto& b : ws.contacts_[1])
    if (!tl.global_[b.subgoal] && b.cost + octileDistance(tl.cells_[b.subgoal], start) <= bound)
      marks[b.subgoal] = {stamp, b.cost};
  SubgoalHierarchyWorkspace::LocalRoute best{kInfinity, kNone, kNone};
  const auto tryRoute = [&](std::uint32_t a, double toA, std::uint32_t b, double between) {
    const auto& mark = marks[b];
    if (mark.stamp != stamp || toA + between + mark.cost >= best.cost) return;
    best = {toA + between + mark.cost, a, b};
  };
  for (const auto& a : ws.contacts_[0]) {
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

void SubgoalHierarchy::appendSeedToStart(Cell start, std::uint32_t node, std::uint32_t via, std::uint32_t viaEdge,
                                         SubgoalHierarchyWorkspace& ws, std::vector<Cell>& out) const {
  const auto& tl = twoLevel_;
  if (via != kNone) {
    if (!(tl.cells_[via] == start)) out.push_back(tl.cells_[via]);
    tl.appendMidpoints(viaEdge, false, ws.twoLevel_.expandStack_, out);
  }
  if (!(tl.cells_[subgoalOfNode_[node]] == start)) out.push_back(tl.cells_[subgoalOfNode_[node]]);
}

void SubgoalHierarchy::appendSeedToGoal(std::uint32_t via, std::uint32_t viaEdge, SubgoalHierarchyWorkspace& ws,
                                        std::vector<Cell>& out) const {
  if (via == kNone) return;
  twoLevel_.appendMidpoints(viaEdge, true, ws.twoLevel_.expandStack_, out);  // viaEdge runs via -> node
  out.push_back(twoLevel_.cells_[via]);
}

// A local-only route after the start: a (unless it is the start), the edge a-b expanded, b.
void SubgoalHierarchy::appendLocalRoute(const SubgoalHierarchyWorkspace::LocalRoute& route, Cell start,
                                        SubgoalHierarchyWorkspace& ws, std::vector<Cell>& out) const {
  const auto& cells = twoLevel_.cells_;
  if (!(cells[route.a] == start)) out.push_back(cells[route.a]);
  if (route.b != route.a) {
    appendTwoLevelEdge(route.a, route.b, ws, out);
    out.push_back(cells[route.b]);
  }
}

PathStatus SubgoalHierarchy::findPathInHierarchy(Cell start, Cell goal, SubgoalHierarchyWorkspace& ws,
                                                 GridPath& out) const {
  const auto& tl = twoLevel_;

  ws.prepare(subgoalOfNode_.size(), tl.subgoalCount());
  auto& nodes = ws.nodes_;
  const std::uint32_t stamp = ws.stamp_;
  const std::uint32_t startCode = tl.clearance_.code(start.x, start.y);
  const std::uint32_t goalCode = tl.clearance_.code(goal.x, goal.y);
  connect(start, startCode, 0, ws);
  connect(goal, goalCode, 1, ws);

  // Best meeting so far: a node reached from both sides, or (meeting none) the best
  // local-only route.
  const SubgoalHierarchyWorkspace::LocalRoute localRoute = bestLocalRoute(ws, start, goal, kInfinity);
  double best = localRoute.cost;
  std::uint32_t meeting = kNone;
  constexpr std::uint32_t kSeedFlag = SubgoalHierarchyWorkspace::kSeedFlag;
  const std::uint32_t localBase = static_cast<std::uint32_t>(subgoalOfNode_.size());  // heap ids of locals
  // parentCode: the upward edge that reached node, or kNone for a seed (recorded with its
  // local subgoal and two-level edge, if any, so that the answer can be expanded).
  const auto relax = [&](int side, std::uint32_t node, double d, std::uint32_t parentCode, std::uint32_t via,
                         std::uint32_t viaEdge) {
    auto& there = nodes[node].side[side];
    if (there.stamp == stamp && d >= there.distance) return;
    if (parentCode == kNone) {
      parentCode = kSeedFlag | static_cast<std::uint32_t>(ws.seeds_[side].size());
      ws.seeds_[side].push_back({via, viaEdge});
    }
    there = {d, parentCode, stamp};
    auto& heap = ws.heap_[side];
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
    for (const auto& contact : ws.contacts_[side]) {
      if (tl.global_[contact.subgoal]) {
        relax(side, nodeOfSubgoal_[contact.subgoal], contact.cost, kNone, kNone, kNone);
      } else {
        ws.heap_[side].push_back({contact.cost, localBase + contact.subgoal});
        std::push_heap(ws.heap_[side].begin(), ws.heap_[side].end(), MinHeapOrder{});
      }
    }
  // Upward bidirectional Dijkstra; a side stops when its smallest key reaches best.
  for (;;) {
    auto& h0 = ws.heap_[0];
    auto& h1 = ws.heap_[1];
    const bool open0 = !h0.empty() && h0.front().distance < best;
    const bool open1 = !h1.empty() && h1.front().distance < best;
    if (!open0 && !open1) break;
    const int side = open0 && (!open1 || h0.front().distance <= h1.front().distance) ? 0 : 1;
    auto& heap = ws.heap_[side];
    std::pop_heap(heap.begin(), heap.end(), MinHeapOrder{});
    const auto entry = heap.back();
    heap.pop_back();
    if (entry.node >= localBase) {  // a local contact: link it to its global neighbours
      const std::uint32_t id = entry.node - localBase;
      const Cell at = tl.cells_[id];
      ++ws.expanded_;
      for (std::uint32_t e = tl.offsets_[id], end = tl.globalEnds_[id]; e < end; ++e) {
        const auto& edge = tl.edges_[e];
        relax(side, nodeOfSubgoal_[edge.target], entry.distance + octileDistance(at, Cell{edge.x, edge.y}), kNone,
              id, e);
      }
      continue;
    }
    const auto& here = nodes[entry.node].side[side];
    if (entry.distance > here.distance) continue;  // stale
    // Stall on demand: a higher neighbour already reached this side more cheaply proves
    // this distance is not shortest, so the node's edges cannot lie on a shortest path.
    bool stalled = false;
    for (std::uint32_t e = upOffsets_[entry.node], end = upOffsets_[entry.node + 1]; e < end; ++e) {
      const auto& there = nodes[up_[e].target].side[side];
      if (there.stamp == stamp && there.distance + up_[e].length < entry.distance) {
        stalled = true;
        break;
      }
    }
    if (stalled) continue;
    ++ws.expanded_;
    for (std::uint32_t e = upOffsets_[entry.node], end = upOffsets_[entry.node + 1]; e < end; ++e)
      relax(side, up_[e].target, entry.distance + up_[e].length, e, kNone, kNone);
  }
  if (best == kInfinity) return out.status = PathStatus::Unreachable;

  auto& wp = out.waypoints;
  wp.push_back(start);
  if (meeting == kNone) {
    appendLocalRoute(localRoute, start, ws, wp);
  } else {
    const auto seedOf = [&](int side, std::uint32_t node) -> const SubgoalHierarchyWorkspace::Seed& {
      return ws.seeds_[side][nodes[node].side[side].parentEdge & ~kSeedFlag];
    };
    // Start side: chain from the meeting node down to its seed, emitted seed first.
    auto& chain = ws.chain_;
    chain.clear();
    std::uint32_t node = meeting;
    while (!(nodes[node].side[0].parentEdge & kSeedFlag)) {
      chain.push_back(nodes[node].side[0].parentEdge);
      node = lowEnd_[chain.back()];
    }
    const auto& startSeed = seedOf(0, node);
    appendSeedToStart(start, node, startSeed.via, startSeed.viaEdge, ws, wp);
    for (std::size_t i = chain.size(); i-- > 0;) {
      appendEdge(chain[i], false, ws, wp);
      wp.push_back(tl.cells_[subgoalOfNode_[up_[chain[i]].target]]);
    }
    // Goal side: from the meeting node down to the goal's seed.
    node = meeting;
    while (!(nodes[node].side[1].parentEdge & kSeedFlag)) {
      const std::uint32_t e = nodes[node].side[1].parentEdge;
      appendEdge(e, true, ws, wp);
      node = lowEnd_[e];
      wp.push_back(tl.cells_[subgoalOfNode_[node]]);
    }
    const auto& goalSeed = seedOf(1, node);
    appendSeedToGoal(goalSeed.via, goalSeed.viaEdge, ws, wp);
  }
  if (!(wp.back() == goal)) wp.push_back(goal);
  out.length = waypointLength(wp);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl
