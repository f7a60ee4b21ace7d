// Construction of the subgoal hierarchy: contraction of the two-level graph's global
// level, fewest shortcuts first (lazy priority updates), with bounded witness searches.
#include <algorithm>
#include <optional>
#include <queue>
#include <random>
#include <string>

#include "sgrl/octile.h"
#include "sgrl/subgoal_hierarchy.h"
#include "subgoal/subgoal_hierarchy_query.h"

namespace sgrl {
namespace {

// Tie tolerance of length comparisons (cells); see two_level_construction.cpp: distinct
// lengths a + b*sqrt2 below 1e5 cells differ by more than 1e-6.
constexpr double kTieTolerance = 1e-9;
// A witness search gives up after settling this many nodes. Giving up early only adds
// a shortcut that was not needed (never a wrong answer); this bound keeps the build
// linear-ish on large maps.
constexpr std::size_t kWitnessSettleLimit = 100;
// Work budget of the whole contraction, in settled witness-search nodes (about 6 million
// per second here): a base plus some per global subgoal. Grid-like global levels (large
// random maps) densify as they are contracted and would take minutes; past the budget
// the hierarchy is dropped and the two-level search used instead. Measured need: 8room
// 3.5 M, Boston 1.8 M, brc202d 0.3 M, maze512 0.3 M; random512 needs over 100 M.
constexpr std::size_t kWorkPerNode = 100;
constexpr std::size_t kWorkBase = 6'000'000;
// Query pairs sampled at build time to choose between the two searches (seeded, so the
// choice is deterministic).
constexpr int kSampleQueries = 64;
constexpr std::uint64_t kSampleSeed = 0x5347524C;  // "SGRL"

}  // namespace

class SubgoalHierarchy::Builder {
 public:
  explicit Builder(SubgoalHierarchy& hierarchy) : h_(hierarchy), tl_(hierarchy.twoLevel_) {}

  /// False when the contraction ran out of its work budget (the hierarchy is then left
  /// empty and unused).
  bool run() {
    collectGlobalLevel();
    workBudget_ = kWorkPerNode * subgoalOf_.size() + kWorkBase;
    if (!contractAll()) return false;
    finish();
    return true;
  }

 private:
  struct Arc {
    std::uint32_t to;   // compact global index
    std::uint32_t mid;  // compact index of the contracted midpoint, kNone for an original edge
    double length;
  };
  struct Shortcut {
    std::uint32_t from, to;
    double length;
  };

  void collectGlobalLevel() {
    const std::uint32_t n = static_cast<std::uint32_t>(tl_.subgoalCount());
    compactOf_.assign(n, kNone);
    for (std::uint32_t id = 0; id < n; ++id)
      if (tl_.global_[id]) {
        compactOf_[id] = static_cast<std::uint32_t>(subgoalOf_.size());
        subgoalOf_.push_back(id);
      }
    const std::size_t count = subgoalOf_.size();
    arcs_.assign(count, {});
    for (std::uint32_t g = 0; g < count; ++g) {
      const std::uint32_t id = subgoalOf_[g];
      const Cell here = tl_.cells_[id];
      for (std::uint32_t e = tl_.offsets_[id]; e < tl_.globalEnds_[id]; ++e) {
        const auto& edge = tl_.edges_[e];
        arcs_[g].push_back({compactOf_[edge.target], kNone, octileDistance(here, Cell{edge.x, edge.y})});
      }
    }
    contracted_.assign(count, 0);
    deletedNeighbours_.assign(count, 0);
    rank_.assign(count, kNone);
    upArcs_.assign(count, {});
    dist_.assign(count, 0.0);
    distStamp_.assign(count, 0);
  }

  // Bounded Dijkstra from source over uncontracted nodes, never through skip; true when
  // target gets a path no longer than need. Shares its tree between calls with the
  // same source (callers loop targets of one source in a row).
  void witnessFrom(std::uint32_t source, std::uint32_t skip, double bound) {
    ++stamp_;
    heap_ = {};
    dist_[source] = 0.0;
    distStamp_[source] = stamp_;
    heap_.push({0.0, source});
    std::size_t settled = 0;
    while (!heap_.empty() && settled < kWitnessSettleLimit) {
      const auto [d, u] = heap_.top();
      heap_.pop();
      if (d > dist_[u]) continue;
      if (d > bound + kTieTolerance) break;
      ++settled;
      ++work_;
      for (const Arc& arc : arcs_[u]) {
        if (arc.to == skip || contracted_[arc.to]) continue;
        const double nd = d + arc.length;
        if (distStamp_[arc.to] == stamp_ && nd >= dist_[arc.to]) continue;
        dist_[arc.to] = nd;
        distStamp_[arc.to] = stamp_;
        heap_.push({nd, arc.to});
      }
    }
  }

  bool reachedWithin(std::uint32_t node, double need) const {
    return distStamp_[node] == stamp_ && dist_[node] <= need + kTieTolerance;
  }

  // The shortcuts contracting v needs (pairs of its remaining neighbours).
  void shortcutsOf(std::uint32_t v, std::vector<Shortcut>& out) {
    out.clear();
    const auto& arcs = arcs_[v];
    for (std::size_t i = 0; i + 1 < arcs.size(); ++i) {
      double bound = 0.0;
      for (std::size_t j = i + 1; j < arcs.size(); ++j) bound = std::max(bound, arcs[i].length + arcs[j].length);
      witnessFrom(arcs[i].to, v, bound);
      for (std::size_t j = i + 1; j < arcs.size(); ++j) {
        const double need = arcs[i].length + arcs[j].length;
        if (!reachedWithin(arcs[j].to, need)) out.push_back({arcs[i].to, arcs[j].to, need});
      }
    }
  }

  int priority(std::uint32_t v) {
    shortcutsOf(v, scratch_);
    return static_cast<int>(scratch_.size()) - static_cast<int>(arcs_[v].size()) + deletedNeighbours_[v];
  }

  void addOrShorten(std::uint32_t from, std::uint32_t to, std::uint32_t mid, double length) {
    for (Arc& arc : arcs_[from])
      if (arc.to == to) {
        if (arc.length > length + kTieTolerance) arc = {to, mid, length};
        return;
      }
    arcs_[from].push_back({to, mid, length});
  }

  // Contracts v with the shortcuts its priority has just computed (no edit since).
  void contract(std::uint32_t v, std::uint32_t rank, const std::vector<Shortcut>& shortcuts) {
    rank_[v] = rank;
    contracted_[v] = 1;
    upArcs_[v] = std::move(arcs_[v]);
    arcs_[v].clear();
    for (const Arc& arc : upArcs_[v]) {
      auto& list = arcs_[arc.to];
      list.erase(std::remove_if(list.begin(), list.end(), [&](const Arc& a) { return a.to == v; }), list.end());
      ++deletedNeighbours_[arc.to];
    }
    for (const Shortcut& s : shortcuts) {
      addOrShorten(s.from, s.to, v, s.length);
      addOrShorten(s.to, s.from, v, s.length);
    }
  }

  bool contractAll() {
    using Entry = std::pair<int, std::uint32_t>;  // (priority, node): lowest first, ties by index
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    const std::size_t count = subgoalOf_.size();
    for (std::uint32_t v = 0; v < count; ++v) {
      queue.push({priority(v), v});
      if (work_ > workBudget_) return false;
      // Once a sixteenth of the nodes has been seen, give up as soon as this first pass
      // alone heads past the budget (random maps: seconds saved, the end is the same).
      if (16 * (v + 1) >= count && work_ * count > workBudget_ * (v + 1)) return false;
    }
    const std::size_t firstPassWork = work_;
    std::uint32_t rank = 0;
    while (!queue.empty()) {
      const auto [p, v] = queue.top();
      queue.pop();
      if (contracted_[v]) continue;
      const int now = priority(v);
      if (!queue.empty() && now > queue.top().first) {
        queue.push({now, v});
        continue;
      }
      contract(v, rank++, scratch_);  // scratch_: v's shortcuts from priority(v)
      if (work_ > workBudget_) return false;
      // Likewise once a sixteenth is contracted: contraction only gets dearer as the
      // remaining graph densifies, so heading past the budget at this pace means failing.
      if (16 * rank >= count && (work_ - firstPassWork) * count / rank + firstPassWork > workBudget_) return false;
    }
    return true;
  }

  void finish() {
    const std::uint32_t count = static_cast<std::uint32_t>(subgoalOf_.size());
    h_.subgoalOfNode_.assign(count, kNone);
    h_.nodeOfSubgoal_.assign(tl_.subgoalCount(), kNone);
    for (std::uint32_t g = 0; g < count; ++g) {
      h_.subgoalOfNode_[rank_[g]] = subgoalOf_[g];
      h_.nodeOfSubgoal_[subgoalOf_[g]] = rank_[g];
    }
    h_.upOffsets_.assign(count + 1, 0);
    h_.up_.clear();
    h_.lowEnd_.clear();
    h_.shortcutCount_ = 0;
    for (std::uint32_t node = 0; node < count; ++node) {
      const std::uint32_t g = compactOf_[h_.subgoalOfNode_[node]];
      h_.upOffsets_[node] = static_cast<std::uint32_t>(h_.up_.size());
      std::vector<Arc>& arcs = upArcs_[g];
      std::sort(arcs.begin(), arcs.end(), [&](const Arc& a, const Arc& b) { return rank_[a.to] < rank_[b.to]; });
      for (const Arc& arc : arcs) {
        UpEdge edge{rank_[arc.to], kNone, kNone, kNone, arc.length};
        if (arc.mid == kNone) {
          edge.first = tl_.findEdge(subgoalOf_[g], subgoalOf_[arc.to]);
        } else {
          edge.midpoint = rank_[arc.mid];
          ++h_.shortcutCount_;
        }
        h_.up_.push_back(edge);
        h_.lowEnd_.push_back(node);
      }
      std::vector<Arc>().swap(arcs);
    }
    h_.upOffsets_[count] = static_cast<std::uint32_t>(h_.up_.size());
    // A shortcut's halves are upward edges of its midpoint (contracted before both ends).
    const auto edgeTo = [&](std::uint32_t from, std::uint32_t to) {
      const UpEdge* begin = h_.up_.data() + h_.upOffsets_[from];
      const UpEdge* end = h_.up_.data() + h_.upOffsets_[from + 1];
      const UpEdge* found =
          std::lower_bound(begin, end, to, [](const UpEdge& e, std::uint32_t t) { return e.target < t; });
      return found != end && found->target == to ? static_cast<std::uint32_t>(found - h_.up_.data()) : kNone;
    };
    for (std::uint32_t node = 0; node < count; ++node)
      for (std::uint32_t e = h_.upOffsets_[node]; e < h_.upOffsets_[node + 1]; ++e) {
        UpEdge& edge = h_.up_[e];
        if (edge.midpoint == kNone) continue;
        edge.first = edgeTo(edge.midpoint, node);
        edge.second = edgeTo(edge.midpoint, edge.target);
      }
  }

  struct HeapEntry {
    double dist;
    std::uint32_t node;
    bool operator<(const HeapEntry& other) const { return dist > other.dist; }  // min-heap
  };

  SubgoalHierarchy& h_;
  const TwoLevelSubgoalGraph& tl_;
  std::vector<std::uint32_t> compactOf_, subgoalOf_, rank_;
  std::vector<std::vector<Arc>> arcs_, upArcs_;
  std::vector<std::uint8_t> contracted_;
  std::vector<int> deletedNeighbours_;
  std::vector<double> dist_;
  std::vector<std::uint32_t> distStamp_;
  std::priority_queue<HeapEntry> heap_;
  std::vector<Shortcut> scratch_;
  std::uint32_t stamp_ = 0;
  std::size_t work_ = 0, workBudget_ = 0;
};

Result<SubgoalHierarchy> SubgoalHierarchy::build(const Grid& planningGrid, const SubgoalHierarchySettings& settings) {
  Result<TwoLevelSubgoalGraph> twoLevel = TwoLevelSubgoalGraph::build(planningGrid);
  if (!twoLevel) return Error{twoLevel.message()};
  SubgoalHierarchy hierarchy;
  hierarchy.twoLevel_ = std::move(*twoLevel);

  // The distance table answers without a search, so it is preferred whenever it fits.
  const std::size_t globalCount = hierarchy.twoLevel_.globalSubgoalCount();
  const std::size_t tableBytes = globalCount * globalCount * (sizeof(double) + sizeof(std::uint16_t));
  const bool tableFits = globalCount < kNoSlot && tableBytes <= settings.distanceTableByteLimit;
  if (settings.search == HierarchySearch::DistanceTable && !tableFits) {
    return Error{"the distance table of " + std::to_string(globalCount) + " global subgoals needs " +
                 std::to_string(tableBytes) +
                 " bytes, over distanceTableByteLimit = " + std::to_string(settings.distanceTableByteLimit) +
                 " (and it needs fewer than 65535 global subgoals): raise the limit or use HierarchySearch::Automatic"};
  }
  if (settings.search == HierarchySearch::DistanceTable ||
      (settings.search == HierarchySearch::Automatic && tableFits)) {
    hierarchy.buildDistanceTable();
    hierarchy.search_ = HierarchySearch::DistanceTable;
    return hierarchy;
  }

  const bool contracted = settings.search != HierarchySearch::TwoLevel &&
                          settings.search != HierarchySearch::Landmarks && Builder(hierarchy).run() &&
                          hierarchy.up_.size() < detail::SubgoalHierarchyState::kSeedFlag;
  hierarchy.search_ = contracted ? HierarchySearch::Hierarchy : HierarchySearch::TwoLevel;
  if (contracted && settings.search == HierarchySearch::Automatic) hierarchy.chooseSearch();
  if (hierarchy.search_ == HierarchySearch::TwoLevel) {
    // (Released, not just emptied: memoryBytes() counts what is held.)
    hierarchy.nodeOfSubgoal_ = {};
    hierarchy.subgoalOfNode_ = {};
    hierarchy.upOffsets_ = {};
    hierarchy.up_ = {};
    hierarchy.lowEnd_ = {};
    hierarchy.shortcutCount_ = 0;
    if (settings.search == HierarchySearch::Landmarks || settings.search == HierarchySearch::Automatic)
      hierarchy.addLandmarks(settings);
  }
  return hierarchy;
}

// Nodes expanded by seeded random queries with the current search (the same pairs on
// every call, so two searches are compared on the same queries).
std::size_t SubgoalHierarchy::sampleWork() const {
  const Grid& g = grid();
  std::mt19937_64 random(kSampleSeed);
  const auto randomFreeCell = [&]() -> std::optional<Cell> {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const Cell c{static_cast<int>(random() % static_cast<std::uint64_t>(g.width())),
                   static_cast<int>(random() % static_cast<std::uint64_t>(g.height()))};
      if (g.free(c.x, c.y)) return c;
    }
    return std::nullopt;
  };
  SubgoalHierarchyWorkspace ws;
  GridPath path;
  std::size_t work = 0;
  for (int i = 0; i < kSampleQueries; ++i) {
    const auto a = randomFreeCell(), b = randomFreeCell();
    if (!a || !b) break;
    findPath(*a, *b, ws, path, 0);
    work += ws.expandedCount();
  }
  return work;
}

// Keeps the hierarchy only when it settles fewer nodes in total than two-level A*
// expands (the hierarchy wins on long winding paths: mazes, rooms; A* with the octile
// heuristic wins on open maps, where it walks almost straight to the goal).
void SubgoalHierarchy::chooseSearch() {
  const std::size_t hierarchyWork = sampleWork();
  search_ = HierarchySearch::TwoLevel;
  const std::size_t twoLevelWork = sampleWork();
  search_ = hierarchyWork < twoLevelWork ? HierarchySearch::Hierarchy : HierarchySearch::TwoLevel;
}

// Landmarks for two-level A*: forced, or (Automatic) when at least one fits the memory
// limit and they save a tenth of the expansions on the sample queries (on open maps the
// octile distance is nearly exact already, and a bound costs a look-up per landmark).
void SubgoalHierarchy::addLandmarks(const SubgoalHierarchySettings& settings) {
  const bool forced = settings.search == HierarchySearch::Landmarks;
  const int count = forced ? std::max(landmarksThatFit(settings), 1) : landmarksThatFit(settings);
  if (count == 0) return;
  const std::size_t twoLevelWork = forced ? 0 : sampleWork();
  if (!buildLandmarks(count)) return;
  search_ = HierarchySearch::Landmarks;
  if (forced || 10 * sampleWork() < 9 * twoLevelWork) return;
  search_ = HierarchySearch::TwoLevel;
  landmarkCount_ = 0;
  landmarks_ = {};
  landmarkDistance_ = {};
}

std::size_t SubgoalHierarchy::memoryBytes() const {
  return twoLevel_.memoryBytes() +
         (nodeOfSubgoal_.capacity() + subgoalOfNode_.capacity() + upOffsets_.capacity() + lowEnd_.capacity()) *
             sizeof(std::uint32_t) +
         up_.capacity() * sizeof(UpEdge) + distanceTableBytes() +
         (landmarks_.capacity() + landmarkDistance_.capacity()) * sizeof(std::uint32_t);
}

}  // namespace sgrl
