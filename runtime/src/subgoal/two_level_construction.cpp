// Construction of the two-level subgoal graph: the simple graph's subgoals are made
// local one by one (id order) where the shortest paths between their neighbours survive,
// adding h-reachable edges where needed (see two_level_subgoal_graph.h).
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <string>

#include "sgrl/octile.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {
namespace {

// Tie tolerance of length comparisons (cells). Two different octile lengths a + b*sqrt2
// below 1e5 cells differ by more than 1e-6, and summing a few of them in double errs by
// less than 1e-10, so this separates true ties from real differences.
constexpr double kTieTolerance = 1e-9;

std::atomic<std::uint64_t> nextSerial{1};

// c(p, s) + c(s, q) == h(p, q) exactly: both displacements point into one octant (same
// sign per axis and the same dominant axis, zeros fitting either).
bool hReachableThrough(Cell p, Cell s, Cell q) {
  const int ux = s.x - p.x, uy = s.y - p.y, vx = q.x - s.x, vy = q.y - s.y;
  if (static_cast<long>(ux) * vx < 0 || static_cast<long>(uy) * vy < 0) return false;
  const int aux = std::abs(ux), auy = std::abs(uy), avx = std::abs(vx), avy = std::abs(vy);
  return (aux >= auy && avx >= avy) || (aux <= auy && avx <= avy);
}

}  // namespace

class TwoLevelBuilder {
 public:
  explicit TwoLevelBuilder(TwoLevelSubgoalGraph& graph) : graph_(graph), cells_(graph.cells_) {}

  void run() {
    buildSimpleEdges();
    global_.assign(cells_.size(), 1);
    for (std::uint32_t s = 0; s < cells_.size(); ++s) tryMakeLocal(s);
    finish();
  }

 private:
  struct BuildEdge {
    std::uint32_t target;
    std::uint32_t via;  // kNone for a simple-graph edge
    double cost;        // octile length, cached so that a relaxation reads no cell
  };
  struct HeapEntry {
    double f;     // A* priority (a lower bound when version is old)
    double dist;  // path length from the search source
    std::uint32_t node;
    std::uint32_t version;                                                // openVersion_ when f was computed
    bool operator<(const HeapEntry& other) const { return f > other.f; }  // min-heap
  };
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  static constexpr std::uint32_t kNone = TwoLevelSubgoalGraph::kNone;

  // A subgoal whose removal would add more edges than it has neighbours stays global:
  // any choice keeps the invariant, and this one keeps the graph from densifying
  // (measured: without it Boston_0_512 gets 40 % more edges and builds twice as slowly
  // for no faster queries).
  static std::size_t maxAddedEdges(std::size_t degree) { return degree; }
  static constexpr std::uint32_t kMinBucketDegree = 16;

  double cost(std::uint32_t a, std::uint32_t b) const { return octileDistance(cells_[a], cells_[b]); }

  void buildSimpleEdges() {
    adjacency_.assign(cells_.size(), {});
    for (std::uint32_t s = 0; s < cells_.size(); ++s)
      graph_.clearance_.forEachDirectHReachable(cells_[s], [&](std::uint32_t id, Cell) {
        adjacency_[s].push_back({id, kNone, cost(s, id)});
      });
    // Everything starts global, so every list is all global part.
    globalPart_.resize(cells_.size());
    for (std::uint32_t s = 0; s < cells_.size(); ++s) globalPart_[s] = static_cast<std::uint32_t>(adjacency_[s].size());
    dist_.assign(cells_.size(), 0.0);
    reachedStamp_.assign(cells_.size(), 0);
    closedStamp_.assign(cells_.size(), 0);
    targetSlot_.assign(cells_.size(), kNone);
    neighbourSlot_.assign(cells_.size(), kNone);
    bucketStampOf_.assign(cells_.size(), 0);
    bucketHead_.assign(cells_.size(), kNone);
  }

  // Each adjacency list keeps its global neighbours in front (globalPart_ of them): the
  // witness search pushes only global nodes, and a local neighbour matters only when it
  // is a target.
  void addEdge(std::uint32_t a, std::uint32_t b, std::uint32_t via) {
    auto& list = adjacency_[a];
    list.push_back({b, via, cost(a, b)});
    if (global_[b]) std::swap(list.back(), list[globalPart_[a]++]);
  }
  // s has just become local: move it to the local part of each neighbour's list.
  void moveToLocalParts(std::uint32_t s) {
    for (const BuildEdge& edge : adjacency_[s]) {
      auto& list = adjacency_[edge.target];
      std::uint32_t& part = globalPart_[edge.target];
      std::uint32_t at = 0;
      while (list[at].target != s) ++at;
      std::swap(list[at], list[--part]);
    }
  }

  void satisfy(std::uint32_t slot) {
    satisfied_[slot] = 1;
    // Swap-remove from the open list so the pruning test only sees open targets.
    const std::uint32_t at = openPosition_[slot], last = openTargets_.back();
    openTargets_[at] = last;
    openPosition_[last] = at;
    openTargets_.pop_back();
    ++openVersion_;
  }

  // Search from p that never enters s and expands only p and global subgoals: marks
  // which of the open targets get a path within their need. A target is satisfied
  // exactly when such a path exists, however the search is ordered or pruned, which is
  // why the shortcuts before it (and the order of the lists) leave the graph unchanged.
  // It is A* towards the nearest open target: h(x) = min over open targets of the octile
  // distance is consistent (edge costs are octile lengths), so a closed node's distance
  // is exact and the need test on it is the one a Dijkstra would make. Satisfying a
  // target only raises h, so older heap keys stay lower bounds and are re-keyed lazily.
  void witnessSearch(std::uint32_t p, std::uint32_t s) {
    ++stamp_;
    heap_.clear();
    dist_[p] = 0.0;
    reachedStamp_[p] = stamp_;
    heap_.push_back({0.0, 0.0, p, openVersion_});
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end());
      const HeapEntry top = heap_.back();
      heap_.pop_back();
      if (closedStamp_[top.node] == stamp_ || top.dist > dist_[top.node]) continue;
      if (top.version != openVersion_) {
        const double f = priority(top.node, top.dist);
        if (f == kUnreachable) continue;  // a shorter path may still push it again
        if (!heap_.empty() && f > heap_.front().f) {
          heap_.push_back({f, top.dist, top.node, openVersion_});
          std::push_heap(heap_.begin(), heap_.end());
          continue;
        }
      }
      closedStamp_[top.node] = stamp_;
      const auto& list = adjacency_[top.node];
      const std::uint32_t globalEnd = globalPart_[top.node];
      for (std::uint32_t e = 0; e < globalEnd; ++e) {
        const std::uint32_t next = list[e].target;
        if (next == s) continue;
        const double d = top.dist + list[e].cost;
        if (reachedStamp_[next] == stamp_ && d >= dist_[next]) continue;
        dist_[next] = d;
        reachedStamp_[next] = stamp_;
        const std::uint32_t slot = targetSlot_[next];
        if (slot != kNone && !satisfied_[slot] && d <= needWithTolerance_[slot]) {
          satisfy(slot);
          if (openTargets_.empty()) return;
        }
        if (closedStamp_[next] == stamp_) continue;
        const double f = priority(next, d);
        if (f == kUnreachable) continue;
        heap_.push_back({f, d, next, openVersion_});
        std::push_heap(heap_.begin(), heap_.end());
      }
      // Local neighbours end paths: only their target test matters (s is global, so it
      // is never among them).
      for (std::uint32_t e = globalEnd; e < list.size(); ++e) {
        const std::uint32_t slot = targetSlot_[list[e].target];
        if (slot != kNone && !satisfied_[slot] && top.dist + list[e].cost <= needWithTolerance_[slot]) {
          satisfy(slot);
          if (openTargets_.empty()) return;
        }
      }
    }
  }

  // A* priority of node reached at dist: dist + the octile distance to the nearest open
  // target, or kUnreachable when no open target is within its need from there (the
  // octile distance never overestimates, so the node cannot help).
  double priority(std::uint32_t node, double dist) const {
    const Cell here = cells_[node];
    double nearest = kUnreachable;
    bool useful = false;
    for (const std::uint32_t t : openTargets_) {
      const double h = octileDistance(here, targetCells_[t]);
      nearest = std::min(nearest, h);
      useful |= dist + h <= needWithTolerance_[t];
    }
    return useful ? dist + nearest : kUnreachable;
  }

  // Marks the pairs of s's neighbours that have a witness of at most two edges: an edge
  // p-q (c(p, q) = h(p, q) <= c(p, s) + c(s, q) always), or p-x-q through a global
  // x != s. Done once for all pairs: every global x is bucketed with the neighbours of s
  // it touches, and only pairs within a bucket are tested.
  void markShortWitnesses(std::uint32_t s) {
    const std::uint32_t count = static_cast<std::uint32_t>(neighbourIds_.size());
    pairDone_.assign(static_cast<std::size_t>(count) * count, 0);
    std::size_t openPairs = static_cast<std::size_t>(count) * (count - 1) / 2;
    for (std::uint32_t i = 0; i < count; ++i)
      for (const BuildEdge& edge : adjacency_[neighbourIds_[i]])
        if (const std::uint32_t j = neighbourSlot_[edge.target]; j > i && j != kNone) {
          pairDone_[pairIndex(i, j)] = 1;
          --openPairs;
        }
    // Bucketing pays only where s has many neighbours (open maps, long edges); with few,
    // the searches are small and cheaper than the buckets.
    if (openPairs == 0 || count < kMinBucketDegree) return;
    ++bucketStamp_;
    touched_.clear();
    links_.clear();
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t p = neighbourIds_[i];
      const auto& list = adjacency_[p];
      for (std::uint32_t e = 0; e < globalPart_[p]; ++e) {
        const std::uint32_t x = list[e].target;
        if (x == s) continue;
        if (bucketStampOf_[x] != bucketStamp_) {
          bucketStampOf_[x] = bucketStamp_;
          bucketHead_[x] = kNone;
          touched_.push_back(x);
        }
        links_.push_back({i, bucketHead_[x], list[e].cost});
        bucketHead_[x] = static_cast<std::uint32_t>(links_.size() - 1);
      }
    }
    for (const std::uint32_t x : touched_)
      for (std::uint32_t a = bucketHead_[x]; a != kNone; a = links_[a].next)
        for (std::uint32_t b = links_[a].next; b != kNone; b = links_[b].next) {
          const Link& first = links_[a];
          const Link& second = links_[b];
          const std::size_t pair = pairIndex(first.neighbour, second.neighbour);
          if (!pairDone_[pair] && first.cost + second.cost <= need(first.neighbour, second.neighbour)) {
            pairDone_[pair] = 1;
            if (--openPairs == 0) return;
          }
        }
  }
  std::size_t pairIndex(std::uint32_t i, std::uint32_t j) const {
    return static_cast<std::size_t>(std::min(i, j)) * neighbourIds_.size() + std::max(i, j);
  }
  // Witness length allowed for the pair (i, j) of s's neighbours, with the tolerance.
  double need(std::uint32_t i, std::uint32_t j) const { return toS_[i] + toS_[j] + kTieTolerance; }

  void tryMakeLocal(std::uint32_t s) {
    // Snapshot of s's neighbours: the pairs are checked against the graph before any
    // edge for s is added (pending edges only make later witnesses easier to find).
    // Whether s becomes local depends only on which pairs lack a witness, not on the
    // order or the means by which the pairs are checked.
    neighbourIds_.clear();
    toS_.clear();
    for (const BuildEdge& edge : adjacency_[s]) {
      neighbourSlot_[edge.target] = static_cast<std::uint32_t>(neighbourIds_.size());
      neighbourIds_.push_back(edge.target);
      toS_.push_back(edge.cost);
    }
    markShortWitnesses(s);
    for (const std::uint32_t id : neighbourIds_) neighbourSlot_[id] = kNone;
    pending_.clear();
    const std::uint32_t count = static_cast<std::uint32_t>(neighbourIds_.size());
    for (std::uint32_t i = 0; i + 1 < count; ++i) {
      const std::uint32_t p = neighbourIds_[i];
      // Targets: the later neighbours q without a short witness.
      targetIds_.clear();
      for (std::uint32_t j = i + 1; j < count; ++j)
        if (!pairDone_[pairIndex(i, j)]) targetIds_.push_back(j);
      if (targetIds_.empty()) continue;
      const std::size_t targetCount = targetIds_.size();
      satisfied_.assign(targetCount, 0);
      needWithTolerance_.resize(targetCount);
      targetCells_.resize(targetCount);
      openTargets_.resize(targetCount);
      openPosition_.resize(targetCount);
      for (std::uint32_t t = 0; t < targetCount; ++t) {
        const std::uint32_t q = neighbourIds_[targetIds_[t]];
        targetSlot_[q] = t;
        targetCells_[t] = cells_[q];
        needWithTolerance_[t] = need(i, targetIds_[t]);
        openTargets_[t] = openPosition_[t] = t;
      }
      witnessSearch(p, s);
      for (const std::uint32_t j : targetIds_) targetSlot_[neighbourIds_[j]] = kNone;
      for (std::size_t t = 0; t < targetCount; ++t) {
        if (satisfied_[t]) continue;
        const std::uint32_t q = neighbourIds_[targetIds_[t]];
        if (!hReachableThrough(cells_[p], cells_[s], cells_[q])) return;  // s must stay global
        pending_.push_back({p, q});
        if (pending_.size() > maxAddedEdges(count)) return;
      }
    }
    global_[s] = 0;
    moveToLocalParts(s);
    for (const auto& [p, q] : pending_) {
      addEdge(p, q, s);
      addEdge(q, p, s);
    }
  }

  void finish() {
    TwoLevelSubgoalGraph& g = graph_;
    const std::uint32_t n = static_cast<std::uint32_t>(cells_.size());
    g.global_ = global_;
    g.globalCount_ = static_cast<std::size_t>(std::count(global_.begin(), global_.end(), 1));
    g.offsets_.assign(n + 1, 0);
    g.globalEnds_.assign(n, 0);
    std::size_t total = 0;
    for (const auto& list : adjacency_) total += list.size();
    g.edges_.clear();
    g.edges_.reserve(total);
    std::vector<std::uint32_t> vias;
    vias.reserve(total);
    g.globalEdgeCount_ = g.addedEdgeCount_ = 0;
    for (std::uint32_t a = 0; a < n; ++a) {
      auto& list = adjacency_[a];
      // Global neighbours first, each group by id (findEdge searches each group).
      std::sort(list.begin(), list.end(), [&](const BuildEdge& x, const BuildEdge& y) {
        if (global_[x.target] != global_[y.target]) return global_[x.target] > global_[y.target];
        return x.target < y.target;
      });
      g.offsets_[a] = static_cast<std::uint32_t>(g.edges_.size());
      for (const BuildEdge& edge : list) {
        const Cell c = cells_[edge.target];
        g.edges_.push_back({edge.target, static_cast<std::uint16_t>(c.x), static_cast<std::uint16_t>(c.y)});
        vias.push_back(edge.via);
        if (global_[edge.target]) g.globalEnds_[a] = static_cast<std::uint32_t>(g.edges_.size());
        if (global_[a] && global_[edge.target] && a < edge.target) ++g.globalEdgeCount_;
        if (edge.via != kNone && a < edge.target) ++g.addedEdgeCount_;
      }
      if (list.empty() || !global_[list.front().target]) g.globalEnds_[a] = g.offsets_[a];
      std::vector<BuildEdge>().swap(list);
    }
    g.offsets_[n] = static_cast<std::uint32_t>(g.edges_.size());
    g.splits_.assign(g.edges_.size(), {kNone, kNone});
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t e = g.offsets_[a]; e < g.offsets_[a + 1]; ++e) {
        const std::uint32_t via = vias[e];
        if (via == kNone) continue;
        g.splits_[e] = {g.findEdge(a, via), g.findEdge(via, g.edges_[e].target)};
      }
    g.serial_ = TwoLevelSubgoalGraph::newSerial();
  }

  TwoLevelSubgoalGraph& graph_;
  const std::vector<Cell>& cells_;
  std::vector<std::vector<BuildEdge>> adjacency_;
  std::vector<std::uint32_t> globalPart_;  // per subgoal: its global neighbours lead its list
  std::vector<std::uint8_t> global_;
  // Witness search scratch.
  std::vector<double> dist_;
  std::vector<std::uint32_t> reachedStamp_, closedStamp_, targetSlot_;
  std::vector<HeapEntry> heap_;
  std::vector<double> needWithTolerance_;  // per target slot: a witness is at most this long
  std::vector<std::uint8_t> satisfied_;
  std::vector<std::uint32_t> openTargets_, openPosition_;  // unsatisfied target slots, slot -> position
  std::vector<Cell> targetCells_;
  std::vector<std::uint32_t> neighbourIds_;   // s's neighbours
  std::vector<double> toS_;                   // c(neighbour, s)
  std::vector<std::uint32_t> neighbourSlot_;  // per subgoal: index in neighbourIds_, or kNone
  std::vector<std::uint8_t> pairDone_;        // per pair (i < j) of s's neighbours: witness found
  std::vector<std::uint32_t> targetIds_;      // per target slot: index in neighbourIds_
  // Buckets of markShortWitnesses: per global x, a list of (neighbour of s, c(neighbour, x)).
  struct Link {
    std::uint32_t neighbour;
    std::uint32_t next;
    double cost;
  };
  std::vector<Link> links_;
  std::vector<std::uint32_t> bucketHead_, bucketStampOf_, touched_;
  std::uint32_t bucketStamp_ = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pending_;
  std::uint32_t stamp_ = 0;
  std::uint32_t openVersion_ = 0;  // bumped whenever a target is satisfied
};

Result<TwoLevelSubgoalGraph> TwoLevelSubgoalGraph::build(const Grid& planningGrid) {
  if (planningGrid.width() > SubgoalClearance::kMaxSide || planningGrid.height() > SubgoalClearance::kMaxSide)
    return Error{"two-level subgoal graph: map of " + std::to_string(planningGrid.width()) + " x " +
                 std::to_string(planningGrid.height()) + " cells exceeds the limit of " +
                 std::to_string(SubgoalClearance::kMaxSide) + " cells per side; down-sample the map"};
  TwoLevelSubgoalGraph graph;
  graph.grid_ = planningGrid;
  graph.clearance_ = SubgoalClearance(planningGrid);
  graph.cells_ = graph.clearance_.subgoals();
  TwoLevelBuilder(graph).run();
  return graph;
}

std::uint64_t TwoLevelSubgoalGraph::newSerial() { return nextSerial.fetch_add(1); }

std::uint32_t TwoLevelSubgoalGraph::findEdge(std::uint32_t from, std::uint32_t to) const {
  const auto byTarget = [](const Edge& e, std::uint32_t id) { return e.target < id; };
  const bool inGlobalGroup = global_[to] != 0;
  const Edge* begin = edges_.data() + (inGlobalGroup ? offsets_[from] : globalEnds_[from]);
  const Edge* end = edges_.data() + (inGlobalGroup ? globalEnds_[from] : offsets_[from + 1]);
  const Edge* found = std::lower_bound(begin, end, to, byTarget);
  return found != end && found->target == to ? static_cast<std::uint32_t>(found - edges_.data()) : kNone;
}

std::vector<std::uint32_t> TwoLevelSubgoalGraph::neighbours(std::uint32_t id) const {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t e = offsets_[id]; e < offsets_[id + 1]; ++e) ids.push_back(edges_[e].target);
  return ids;
}

std::size_t TwoLevelSubgoalGraph::memoryBytes() const {
  return clearance_.memoryBytes() + grid_.cellCount() + cells_.capacity() * sizeof(Cell) + global_.capacity() +
         (offsets_.capacity() + globalEnds_.capacity()) * sizeof(std::uint32_t) + edges_.capacity() * sizeof(Edge) +
         splits_.capacity() * sizeof(Split);
}

}  // namespace sgrl
