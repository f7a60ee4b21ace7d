// Landmark search of the subgoal hierarchy (docs/subgoal-hierarchy.md, "Landmarks"): the
// exact distances from a few landmark subgoals, chosen farthest first, and the two-level
// A* with the ALT bound max(octile(v, goal), |d(L, v) - d(L, goal)|).
//
// Why the bound is exact enough to keep the A* optimal: d(L, .) are true grid distances
// (the global level of the two-level graph keeps every distance between global
// subgoals; a local subgoal is one edge from its global neighbours), so by the triangle
// inequality |d(L, u) - d(L, v)| <= d(u, v) <= c(u, v) on every edge: the bound is
// consistent, as the octile distance is, and so is their maximum. Distances are stored as
// exact move counts (a + b sqrt2), so rounding is that of one double sum.
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "search/path_query.h"
#include "sgrl/octile.h"
#include "sgrl/subgoal_hierarchy.h"
#include "subgoal/subgoal_hierarchy_query.h"
#include "subgoal/two_level_search.h"

namespace sgrl {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoComponent = 0xFFFFFFFFu;

// Exact move counts of a length a + b sqrt2: a cardinal moves, b diagonal moves.
struct Moves {
  std::uint32_t cardinal = 0, diagonal = 0;
  double length() const { return cardinal + diagonal * kSqrt2; }
};
Moves movesBetween(Cell a, Cell b) {
  const auto dx = static_cast<std::uint32_t>(std::abs(b.x - a.x)), dy = static_cast<std::uint32_t>(std::abs(b.y - a.y));
  return {std::max(dx, dy) - std::min(dx, dy), std::min(dx, dy)};
}
double unpackedLength(std::uint32_t packed) { return (packed & 0xFFFFu) + (packed >> 16) * kSqrt2; }

}  // namespace

const char* hierarchySearchName(HierarchySearch search) {
  switch (search) {
    case HierarchySearch::Automatic: return "automatic";
    case HierarchySearch::Hierarchy: return "hierarchy";
    case HierarchySearch::TwoLevel: return "two-level";
    case HierarchySearch::DistanceTable: return "distance-table";
    case HierarchySearch::Landmarks: return "landmarks";
  }
  return "unknown";
}

int SubgoalHierarchy::landmarksThatFit(const SubgoalHierarchySettings& settings) const {
  const std::size_t used = twoLevel_.memoryBytes();
  const std::size_t perLandmark = twoLevel_.subgoalCount() * sizeof(std::uint32_t) + sizeof(std::uint32_t);
  if (twoLevel_.globalSubgoalCount() == 0 || used >= settings.memoryByteLimit) return 0;
  const std::size_t fit = (settings.memoryByteLimit - used) / perLandmark;
  return static_cast<int>(
      std::min<std::size_t>(fit, static_cast<std::size_t>(std::clamp(settings.maxLandmarks, 1, 16))));
}

// One Dijkstra per landmark over the global level (global-global edges, octile lengths;
// ties by subgoal id, so the choice is deterministic), landmarks chosen farthest first
// in the largest component.
bool SubgoalHierarchy::buildLandmarks(int count) {
  const auto& tl = twoLevel_;
  const std::uint32_t n = static_cast<std::uint32_t>(tl.subgoalCount());
  landmarks_.clear();
  landmarkCount_ = 0;
  landmarkDistance_.clear();
  std::uint32_t firstGlobal = 0;
  while (firstGlobal < n && !tl.global_[firstGlobal]) ++firstGlobal;
  if (count <= 0 || firstGlobal == n) return false;

  std::vector<double> dist(n);
  std::vector<std::uint32_t> componentStack;
  std::vector<Moves> moves(n);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const auto dijkstra = [&](std::uint32_t source) {
    std::fill(dist.begin(), dist.end(), kInfinity);
    dist[source] = 0.0;
    moves[source] = {};
    heap.push({0.0, source});
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      const Cell here = tl.cells_[u];
      for (std::uint32_t e = tl.offsets_[u]; e < tl.globalEnds_[u]; ++e) {
        const auto& edge = tl.edges_[e];
        const Moves step = movesBetween(here, Cell{edge.x, edge.y});
        const Moves next{moves[u].cardinal + step.cardinal, moves[u].diagonal + step.diagonal};
        const double nd = d + octileDistance(here, Cell{edge.x, edge.y});
        if (nd < dist[edge.target]) {
          dist[edge.target] = nd;
          moves[edge.target] = next;
          heap.push({nd, edge.target});
        }
      }
    }
  };
  // Landmarks go to the largest component of the global level (random maps have many
  // small pockets; a landmark in one bounds nothing elsewhere). Its nodes: those a
  // Dijkstra from one of them reaches.
  std::vector<std::uint32_t> component(n, kNoComponent);
  std::uint32_t largest = kNoComponent, largestSize = 0, components = 0;
  for (std::uint32_t id = firstGlobal; id < n; ++id) {
    if (!tl.global_[id] || component[id] != kNoComponent) continue;
    std::uint32_t size = 0;
    std::vector<std::uint32_t>& stack = componentStack;
    stack.assign(1, id);
    component[id] = components;
    while (!stack.empty()) {
      const std::uint32_t u = stack.back();
      stack.pop_back();
      ++size;
      for (std::uint32_t e = tl.offsets_[u]; e < tl.globalEnds_[u]; ++e)
        if (component[tl.edges_[e].target] == kNoComponent) {
          component[tl.edges_[e].target] = components;
          stack.push_back(tl.edges_[e].target);
        }
    }
    if (size > largestSize) {
      largestSize = size;
      largest = components;
    }
    ++components;
  }
  std::uint32_t seed = firstGlobal;
  while (component[seed] != largest) ++seed;
  // Farthest first: from the seed's farthest node on, each next landmark is the node of
  // the component farthest from all chosen so far.
  std::vector<double> nearest(n, kInfinity);  // least distance to a chosen landmark
  const auto farthest = [&]() {
    std::uint32_t best = seed;
    for (std::uint32_t id = seed; id < n; ++id)
      if (component[id] == largest && nearest[id] > nearest[best]) best = id;
    return best;
  };
  dijkstra(seed);
  nearest = dist;
  std::uint32_t next = farthest();
  std::fill(nearest.begin(), nearest.end(), kInfinity);
  landmarkDistance_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(count), kNoLandmarkDistance);
  landmarks_.reserve(static_cast<std::size_t>(count));
  for (int l = 0; l < count; ++l) {
    if (l > 0) next = farthest();
    if (l > 0 && nearest[next] == 0.0) break;  // every node of the component is a landmark already
    dijkstra(next);
    landmarks_.push_back(next);
    for (std::uint32_t id = 0; id < n; ++id) {
      if (!tl.global_[id]) {  // a local subgoal: through its best global neighbour
        const Cell here = tl.cells_[id];
        for (std::uint32_t e = tl.offsets_[id]; e < tl.globalEnds_[id]; ++e) {
          const auto& edge = tl.edges_[e];
          const double nd = dist[edge.target] + octileDistance(here, Cell{edge.x, edge.y});
          if (nd < dist[id]) {
            dist[id] = nd;
            const Moves step = movesBetween(here, Cell{edge.x, edge.y});
            moves[id] = {moves[edge.target].cardinal + step.cardinal, moves[edge.target].diagonal + step.diagonal};
          }
        }
      }
      if (dist[id] == kInfinity) continue;
      if (moves[id].cardinal > 0xFFFFu || moves[id].diagonal > 0xFFFFu) {
        landmarks_.clear();
        landmarkDistance_.clear();
        return false;
      }
      landmarkDistance_[static_cast<std::size_t>(id) * count + l] = moves[id].cardinal | moves[id].diagonal << 16;
      if (tl.global_[id]) nearest[id] = std::min(nearest[id], dist[id]);
    }
  }
  // Fewer landmarks than asked (a tiny global level): repack the rows.
  const int kept = static_cast<int>(landmarks_.size());
  if (kept < count) {
    std::vector<std::uint32_t> packed(static_cast<std::size_t>(n) * kept);
    for (std::size_t id = 0; id < n; ++id)
      std::copy_n(landmarkDistance_.begin() + static_cast<std::ptrdiff_t>(id * count), kept,
                  packed.begin() + static_cast<std::ptrdiff_t>(id * kept));
    landmarkDistance_ = std::move(packed);
    landmarks_.shrink_to_fit();
  }
  landmarkCount_ = kept;
  return true;
}

namespace detail {

/// The ALT bound of the landmark search (see the top of this file).
struct LandmarkBound {
  const SubgoalHierarchy& h;
  Cell goal;
  double goalDistance[16];  // d(L, goal) per landmark, +inf when L does not reach it

  // d(L, goal) = least d(L, v) + cost over the goal's links (a shortest route from L
  // reaches the goal through one of the subgoals the goal links to).
  void begin(const TwoLevelQueryState& ws) {
    const int count = h.landmarkCount_;
    std::fill_n(goalDistance, count, std::numeric_limits<double>::infinity());
    for (const auto& link : ws.goalLinks) {
      const std::uint32_t* row = h.landmarkDistance_.data() + static_cast<std::size_t>(link.node) * count;
      for (int l = 0; l < count; ++l)
        if (row[l] != SubgoalHierarchy::kNoLandmarkDistance)
          goalDistance[l] = std::min(goalDistance[l], unpackedLength(row[l]) + link.cost);
    }
  }
  double operator()(std::uint32_t id, Cell cell) const {
    double bound = octileDistance(cell, goal);
    if (id >= h.twoLevel_.subgoalCount()) return bound;  // the start cell
    const int count = h.landmarkCount_;
    const std::uint32_t* row = h.landmarkDistance_.data() + static_cast<std::size_t>(id) * count;
    // (A landmark that misses id or the goal gives no bound.)
    for (int l = 0; l < count; ++l)
      if (row[l] != SubgoalHierarchy::kNoLandmarkDistance && goalDistance[l] != kInfinity)
        bound = std::max(bound, std::abs(unpackedLength(row[l]) - goalDistance[l]));
    return bound;
  }
};

PathStatus SubgoalHierarchyQuery::findPathWithLandmarks(const SubgoalHierarchy& h, Cell start, Cell goal,
                                                        SubgoalHierarchyState& ws, GridPath& out) {
  LandmarkBound bound{h, goal, {}};
  return TwoLevelQuery::search(h.twoLevel_, start, goal, ws.landmarkSearch, out, bound);
}

}  // namespace detail
}  // namespace sgrl
