// Distance-table search of the subgoal hierarchy: all-pairs shortest distances and first
// edges over the two-level graph's global subgoals, and the query that combines them
// with the start's and goal's frontiers.
#include <algorithm>
#include <limits>
#include <queue>

#include "sgrl/octile.h"
#include "sgrl/subgoal_hierarchy.h"
#include "subgoal/subgoal_hierarchy_query.h"
#include "subgoal/two_level_query.h"

namespace sgrl {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

std::size_t SubgoalHierarchy::distanceTableBytes() const {
  return tableDistance_.capacity() * sizeof(double) + tableFirstSlot_.capacity() * sizeof(std::uint16_t);
}

// One Dijkstra per target node t over the global level. Its tree gives, for every node
// u, the distance u..t and u's next node toward t; the slot of that edge in u's global
// edge list is what the table keeps (the reverse of the tree edge that reached u).
void SubgoalHierarchy::buildDistanceTable() {
  const auto& tl = twoLevel_;
  nodeOfSubgoal_.assign(tl.subgoalCount(), kNone);
  subgoalOfNode_.clear();
  for (std::uint32_t id = 0; id < tl.subgoalCount(); ++id)
    if (tl.global_[id]) {
      nodeOfSubgoal_[id] = static_cast<std::uint32_t>(subgoalOfNode_.size());
      subgoalOfNode_.push_back(id);
    }
  const std::size_t count = subgoalOfNode_.size();

  // Global adjacency in node numbers: target, length, and the slot of the reverse edge in
  // the target's list (so the tree edge v -> u yields u's slot toward v at once).
  struct Arc {
    std::uint32_t to;
    std::uint16_t reverseSlot;
    double length;
  };
  std::vector<std::uint32_t> arcOffsets(count + 1, 0);
  std::vector<Arc> arcs;
  for (std::uint32_t u = 0; u < count; ++u) {
    const std::uint32_t id = subgoalOfNode_[u];
    const Cell here = tl.cells_[id];
    for (std::uint32_t e = tl.offsets_[id]; e < tl.globalEnds_[id]; ++e) {
      const auto& edge = tl.edges_[e];
      const std::uint32_t reverse = tl.findEdge(edge.target, id);
      arcs.push_back({nodeOfSubgoal_[edge.target], static_cast<std::uint16_t>(reverse - tl.offsets_[edge.target]),
                      octileDistance(here, Cell{edge.x, edge.y})});
    }
    arcOffsets[u + 1] = static_cast<std::uint32_t>(arcs.size());
  }

  tableDistance_.assign(count * count, kInfinity);
  tableFirstSlot_.assign(count * count, kNoSlot);
  struct Entry {
    double distance;
    std::uint32_t node;
    bool operator<(const Entry& other) const {  // min-heap, ties by node (deterministic)
      return distance != other.distance ? distance > other.distance : node > other.node;
    }
  };
  std::priority_queue<Entry> heap;
  std::vector<double> distance(count);
  for (std::uint32_t target = 0; target < count; ++target) {
    std::fill(distance.begin(), distance.end(), kInfinity);
    distance[target] = 0.0;
    heap.push({0.0, target});
    while (!heap.empty()) {
      const Entry entry = heap.top();
      heap.pop();
      if (entry.distance > distance[entry.node]) continue;
      tableDistance_[entry.node * count + target] = entry.distance;
      for (std::uint32_t a = arcOffsets[entry.node]; a < arcOffsets[entry.node + 1]; ++a) {
        const Arc& arc = arcs[a];
        const double d = entry.distance + arc.length;
        if (d >= distance[arc.to]) continue;
        distance[arc.to] = d;
        tableFirstSlot_[arc.to * count + target] = arc.reverseSlot;
        heap.push({d, arc.to});
      }
    }
  }
}

namespace detail {

PathStatus SubgoalHierarchyQuery::findPathInTable(const SubgoalHierarchy& h, Cell start, Cell goal,
                                                  SubgoalHierarchyState& ws, GridPath& out) {
  const auto& tl = h.twoLevel_;
  const std::size_t count = h.subgoalOfNode_.size();
  ws.prepare(count, tl.subgoalCount());
  const std::uint32_t stamp = ws.stamp;
  connect(h, start, tl.clearance_.code(start.x, start.y), 0, ws);
  connect(h, goal, tl.clearance_.code(goal.x, goal.y), 1, ws);
  const Cell ends[2] = {start, goal};
  using FrontierEntry = SubgoalHierarchyState::FrontierEntry;

  // A first route, to prune by: on each side the contact that looks best (least cost +
  // octile distance on to the other end), lifted to the best-looking global node if it is
  // local; then the table distance between the two.
  FrontierEntry seed[2] = {};
  bool seeded[2] = {false, false};
  for (int side = 0; side < 2; ++side) {
    const Cell other = ends[1 - side];
    double seedBound = kInfinity;
    const auto consider = [&](std::uint32_t node, double cost, std::uint32_t via, std::uint32_t viaEdge, Cell cell) {
      const double bound = cost + octileDistance(cell, other);
      if (bound >= seedBound) return;
      seedBound = bound;
      seed[side] = {node, via, viaEdge, cell, cost, bound};
      seeded[side] = true;
    };
    const SubgoalHierarchyState::Contact* first = nullptr;
    double firstBound = kInfinity;
    for (const auto& contact : ws.contacts[side]) {
      const double bound = contact.cost + octileDistance(tl.cells_[contact.subgoal], other);
      if (bound < firstBound) {
        firstBound = bound;
        first = &contact;
      }
    }
    if (first == nullptr) continue;
    if (tl.global_[first->subgoal]) {
      consider(h.nodeOfSubgoal_[first->subgoal], first->cost, h.kNone, h.kNone, tl.cells_[first->subgoal]);
      continue;
    }
    const Cell at = tl.cells_[first->subgoal];
    for (std::uint32_t e = tl.offsets_[first->subgoal]; e < tl.globalEnds_[first->subgoal]; ++e) {
      const auto& edge = tl.edges_[e];
      const Cell there{edge.x, edge.y};
      consider(h.nodeOfSubgoal_[edge.target], first->cost + octileDistance(at, there), first->subgoal, e, there);
    }
  }
  double best = kInfinity;
  FrontierEntry bestFrom{}, bestTo{};
  bool viaTable = false;
  if (seeded[0] && seeded[1]) {
    const double d =
        seed[0].cost + h.tableDistance_[static_cast<std::size_t>(seed[0].node) * count + seed[1].node] + seed[1].cost;
    if (d < best) {
      best = d;
      bestFrom = seed[0];
      bestTo = seed[1];
      viaTable = true;
    }
  }
  const SubgoalHierarchyState::LocalRoute localRoute = bestLocalRoute(h, ws, start, goal, best + h.kBoundSlack);
  if (localRoute.cost <= best) {
    best = localRoute.cost;
    viaTable = false;
  }

  // Frontiers: the global contacts, and the global neighbours of the local ones, each at
  // its cheapest cost, leaving out what cannot beat the route so far (its cost plus the
  // octile distance on to the other end, its bound, is larger). A node's side record
  // holds its slot.
  for (int side = 0; side < 2; ++side) {
    auto& frontier = ws.frontier[side];
    const Cell other = ends[1 - side];
    const auto offer = [&](std::uint32_t node, double cost, std::uint32_t via, std::uint32_t viaEdge, Cell cell) {
      const double bound = cost + octileDistance(cell, other);
      if (bound > best + h.kBoundSlack) return;
      auto& mark = ws.nodes[node].side[side];
      if (mark.stamp == stamp) {
        auto& entry = frontier[mark.parentEdge];
        if (cost < entry.cost) entry = {node, via, viaEdge, cell, cost, bound};
        return;
      }
      mark = {0.0, static_cast<std::uint32_t>(frontier.size()), stamp};
      frontier.push_back({node, via, viaEdge, cell, cost, bound});
    };
    for (const auto& contact : ws.contacts[side]) {
      const Cell at = tl.cells_[contact.subgoal];
      if (contact.cost + octileDistance(at, other) > best + h.kBoundSlack) continue;
      if (tl.global_[contact.subgoal]) {
        offer(h.nodeOfSubgoal_[contact.subgoal], contact.cost, h.kNone, h.kNone, at);
        continue;
      }
      for (std::uint32_t e = tl.offsets_[contact.subgoal]; e < tl.globalEnds_[contact.subgoal]; ++e) {
        const auto& edge = tl.edges_[e];
        const Cell there{edge.x, edge.y};
        offer(h.nodeOfSubgoal_[edge.target], contact.cost + octileDistance(at, there), contact.subgoal, e, there);
      }
    }
    // In bound order, both loops below can stop at the first hopeless entry.
    std::sort(frontier.begin(), frontier.end(),
              [](const auto& a, const auto& b) { return a.bound != b.bound ? a.bound < b.bound : a.node < b.node; });
  }

  // Least start cost + table distance + goal cost. A pair's octile bound (start cost +
  // octile(u, v) + goal cost) never exceeds it; and for goal entries in bound order the
  // pair bound is at least the goal entry's bound plus the start entry's excess over its
  // own octile distance from the start (triangle inequality), which ends the inner loop.
  for (const auto& u : ws.frontier[0]) {
    if (u.bound > best + h.kBoundSlack) break;
    const double excess = u.cost - octileDistance(start, u.cell);
    const double* row = h.tableDistance_.data() + static_cast<std::size_t>(u.node) * count;
    for (const auto& v : ws.frontier[1]) {
      if (v.bound + excess > best + h.kBoundSlack) break;
      if (u.cost + octileDistance(u.cell, v.cell) + v.cost > best + h.kBoundSlack) continue;
      ++ws.expanded;  // table reads
      const double d = u.cost + row[v.node] + v.cost;
      if (d < best) {
        best = d;
        bestFrom = u;
        bestTo = v;
        viaTable = true;
      }
    }
  }
  if (best == kInfinity) return out.status = PathStatus::Unreachable;

  auto& wp = out.waypoints;
  wp.push_back(start);
  if (!viaTable) {
    appendLocalRoute(h, localRoute, start, ws, wp);
  } else {
    appendSeedToStart(h, start, bestFrom.node, bestFrom.via, bestFrom.viaEdge, ws, wp);
    for (std::uint32_t node = bestFrom.node; node != bestTo.node;) {
      const std::uint32_t id = h.subgoalOfNode_[node];
      const std::uint32_t edge =
          tl.offsets_[id] + h.tableFirstSlot_[static_cast<std::size_t>(node) * count + bestTo.node];
      TwoLevelQuery::appendMidpoints(tl, edge, false, ws.twoLevelStack, wp);
      node = h.nodeOfSubgoal_[tl.edges_[edge].target];
      wp.push_back(tl.cells_[h.subgoalOfNode_[node]]);
    }
    appendSeedToGoal(h, bestTo.via, bestTo.viaEdge, ws, wp);
  }
  if (!(wp.back() == goal)) wp.push_back(goal);
  out.length = waypointLength(wp);
  return out.status = PathStatus::Found;
}

}  // namespace detail
}  // namespace sgrl
