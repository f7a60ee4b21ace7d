#pragma once
// Subgoal hierarchy: a contraction hierarchy (Geisberger et al. 2008) over the global
// level of a two-level subgoal graph, the idea of Uras and Koenig's SG-CH (2018) in a
// simple form. It answers the same queries as SubgoalGraph and TwoLevelSubgoalGraph
// (same contract, same kind of answer: [start, subgoals..., goal] with consecutive
// entries directly h-reachable, and the exact optimal grid length), but searches far
// fewer nodes on long paths: mazes, rooms, large random maps.
//
// Construction (docs/subgoal-hierarchy.md): build the two-level graph; then contract its
// global subgoals one at a time, fewest added shortcuts first. Contracting v adds, for
// each pair of its remaining neighbours u, w, the shortcut u-w of length c(u,v) + c(v,w)
// unless a witness search finds a path u..w no longer than that avoiding v. The order of
// contraction is the rank; each edge is kept in the list of its lower-ranked end.
//
// Query: connect the start to its direct-h-reachable subgoals (a local one through its
// global neighbours, as in the two-level query) and the goal likewise; the subgoals
// reached are the seeds of a bidirectional Dijkstra that only climbs to higher ranks.
// Paths that use local subgoals alone (start side local a, goal side local b, a == b or
// a-b an edge) are checked directly. Shortcuts and the two-level graph's added edges are
// then expanded back into simple-graph edges, so the answer is direct-h-reachable.
//
// Layout: global subgoals renumbered by rank (node 0 is contracted first); upward edges
// in CSR order per node, 24 bytes each: target node, length, and either the two-level
// graph's edge (an original edge) or the midpoint node and its two halves (a shortcut;
// both halves are upward edges of the midpoint).
//
// Distance table (docs/subgoal-hierarchy.md): when the global level is small enough for
// its memory limit, the build instead stores the shortest distance and the first edge
// between every pair of global subgoals (10 bytes a pair). A query then needs no search:
// it connects start and goal to their global subgoals (their frontiers, as above) and
// takes the least start cost + table distance + goal cost over frontier pairs, most of
// which octile lower bounds rule out without reading the table; the answer is read off
// the first-edge table and expanded as above.
//
// Landmarks (docs/subgoal-hierarchy.md, "Landmarks"): where neither fits nor pays
// (random and cluttered maps: tens of thousands of global subgoals, a global level that
// densifies when contracted), the build instead stores the exact distance from a few
// landmark subgoals to every subgoal, and queries run the two-level A* with the ALT
// bound max(octile, |d(L, v) - d(L, goal)|), which stays consistent on octile grids.
//
// Thread safety: a built hierarchy is immutable; any number of threads may query it at
// once, each with its own SubgoalHierarchyWorkspace.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/result.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {

class SubgoalHierarchy;
namespace detail {
struct SubgoalHierarchyState;
struct SubgoalHierarchyQuery;
struct LandmarkBound;
}  // namespace detail

/// Per-thread scratch memory of SubgoalHierarchy queries (node arrays reset by a
/// generation stamp, two heaps, the seeds; its layout is private). After the first query
/// on a hierarchy, queries allocate nothing except when the caller's result vector must
/// grow. Movable, not copyable.
class SubgoalHierarchyWorkspace {
 public:
  SubgoalHierarchyWorkspace() noexcept;
  ~SubgoalHierarchyWorkspace();
  SubgoalHierarchyWorkspace(SubgoalHierarchyWorkspace&&) noexcept;
  SubgoalHierarchyWorkspace& operator=(SubgoalHierarchyWorkspace&&) noexcept;
  /// Nodes settled by the last query, both directions (for statistics).
  std::size_t expandedCount() const;

 private:
  friend class SubgoalHierarchy;
  std::unique_ptr<detail::SubgoalHierarchyState> state_;  // created by the first query
};

/// How a SubgoalHierarchy answers queries.
enum class HierarchySearch {
  Automatic,      ///< the distance table when it fits its memory limit, else the one of
                  ///< Hierarchy and TwoLevel that did less work on 64 seeded random queries,
                  ///< TwoLevel becoming Landmarks when a landmark fits memoryByteLimit
                  ///< and they save a tenth of the expansions on those queries
  Hierarchy,      ///< always the hierarchy (unless its contraction exceeded the work budget)
  TwoLevel,       ///< always two-level A* (no contraction is done)
  DistanceTable,  ///< always the distance table (the build fails when it exceeds its limit)
  Landmarks,      ///< two-level A* with landmark (ALT) bounds (as many landmarks as fit
                  ///< memoryByteLimit, at least one; two-level A* on a map without global
                  ///< subgoals)
};

/// Name of a search as the tools print it: "automatic", "hierarchy", "two-level",
/// "distance-table", "landmarks".
const char* hierarchySearchName(HierarchySearch search);

struct SubgoalHierarchySettings {
  HierarchySearch search = HierarchySearch::Automatic;
  /// Memory the distance table may take, in bytes: 10 per ordered pair of global
  /// subgoals (a double distance and a 16-bit first edge), so the default 16 MiB allows
  /// up to 1,326 global subgoals. 0 never builds a table under Automatic. Limits: any;
  /// tables need fewer than 65,535 global subgoals in any case.
  std::size_t distanceTableByteLimit = std::size_t{16} << 20;
  /// Memory the whole hierarchy may take with its landmarks, in bytes (the two-level
  /// graph included; 4 bytes per subgoal and landmark): Automatic uses landmarks instead
  /// of plain two-level A* when at least one fits, and takes as many as fit up to
  /// maxLandmarks. Limits: any.
  std::size_t memoryByteLimit = std::size_t{16} << 20;
  /// Most landmarks kept, 1 to 16 (each costs the query one look-up per node it reaches).
  int maxLandmarks = 8;
};

class SubgoalHierarchy {
 public:
  SubgoalHierarchy() = default;
  /// Builds the two-level graph of planningGrid (copied; blocked cells are obstacles or
  /// alert cells) and the hierarchy over its global level. Fails when a side exceeds
  /// SubgoalClearance::kMaxSide cells. Deterministic: the same grid and settings give
  /// the same hierarchy and the same answers.
  static Result<SubgoalHierarchy> build(const Grid& planningGrid, const SubgoalHierarchySettings& settings = {});

  const Grid& grid() const { return twoLevel_.grid(); }
  const TwoLevelSubgoalGraph& twoLevel() const { return twoLevel_; }
  std::size_t subgoalCount() const { return twoLevel_.subgoalCount(); }
  Cell subgoal(std::uint32_t id) const { return twoLevel_.subgoal(id); }
  /// Edges of the two-level graph (all levels) plus the shortcuts.
  std::size_t edgeCount() const { return twoLevel_.edgeCount() + shortcutCount_; }
  /// Global subgoals (the nodes of the hierarchy).
  std::size_t nodeCount() const { return subgoalOfNode_.size(); }
  std::size_t shortcutCount() const { return shortcutCount_; }
  /// The search queries use (never Automatic): the distance table, the hierarchy, or
  /// plain two-level A* (TwoLevelSubgoalGraph::findPath) when the build found that it does
  /// less work on this map or the contraction exceeded its work budget.
  HierarchySearch search() const { return search_; }
  bool searchesHierarchy() const { return search_ == HierarchySearch::Hierarchy; }
  /// Bytes of the distance table (0 unless search() is DistanceTable).
  std::size_t distanceTableBytes() const;
  /// Landmarks whose distances the build kept (0 unless search() is Landmarks).
  int landmarkCount() const { return landmarkCount_; }
  /// Subgoal id of landmark i (0 <= i < landmarkCount()).
  std::uint32_t landmark(int i) const { return landmarks_[static_cast<std::size_t>(i)]; }
  /// Subgoal id of the node of rank r (0 = contracted first).
  std::uint32_t subgoalOfRank(std::uint32_t rank) const { return subgoalOfNode_[rank]; }
  /// Bytes held, the two-level graph included.
  std::size_t memoryBytes() const;

  /// Same contract as SubgoalGraph::findPath: a blocked start or goal is snapped to the
  /// nearest free cell within snapRadius cells (>= 0); on Found, out.waypoints =
  /// [start, subgoals..., goal] with consecutive entries directly h-reachable, and
  /// out.length is its exact octile length in cells (the optimal grid length).
  PathStatus findPath(Cell start, Cell goal, SubgoalHierarchyWorkspace& workspace, GridPath& out,
                      int snapRadius = kDefaultSnapRadius) const;
  GridPath findPath(Cell start, Cell goal, SubgoalHierarchyWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    GridPath path;
    findPath(start, goal, workspace, path, snapRadius);
    return path;
  }
  /// Same with world coordinates (Grid::worldToCell of each point).
  GridPath findPath(Vec2 start, Vec2 goal, SubgoalHierarchyWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    return findPath(grid().worldToCell(start), grid().worldToCell(goal), workspace, snapRadius);
  }

 private:
  friend class NavGraphCodec;                   // writes and reads the arrays of a baked asset (runtime/src/asset)
  friend struct detail::SubgoalHierarchyQuery;  // the query (runtime/src/subgoal/subgoal_hierarchy_query.h)
  friend struct detail::LandmarkBound;          // the landmark search's heuristic
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  /// An edge from a node to a node of higher rank.
  struct UpEdge {
    std::uint32_t target;
    std::uint32_t midpoint;  // kNone for an original edge
    std::uint32_t first;     // original: two-level edge low -> high; shortcut: midpoint's edge to the low end
    std::uint32_t second;    // shortcut: midpoint's edge to the high end
    double length;
  };
  class Builder;
  static constexpr std::uint16_t kNoSlot = 0xFFFFu;
  // Lower bounds are sums of a few rounded octile terms; a candidate is skipped only when
  // its bound exceeds the best route by more than this (cells), so rounding never skips
  // a shorter route (distinct lengths below 1e5 cells differ by more than 1e-6).
  static constexpr double kBoundSlack = 1e-7;
  void buildDistanceTable();
  void chooseSearch();
  std::size_t sampleWork() const;
  void addLandmarks(const SubgoalHierarchySettings& settings);
  /// Fills the landmark rows for count landmarks; false (and none kept) when a distance
  /// has more than 65,535 moves of one kind.
  bool buildLandmarks(int count);
  /// Landmarks that fit settings.memoryByteLimit (0 when none does), at most maxLandmarks.
  int landmarksThatFit(const SubgoalHierarchySettings& settings) const;

  TwoLevelSubgoalGraph twoLevel_;
  std::vector<std::uint32_t> nodeOfSubgoal_;  // per subgoal: its node, kNone for a local one
  std::vector<std::uint32_t> subgoalOfNode_;  // per node (rank order)
  std::vector<std::uint32_t> upOffsets_;      // nodeCount() + 1 entries into up_
  std::vector<UpEdge> up_;
  std::vector<std::uint32_t> lowEnd_;  // per upward edge: its lower node
  std::size_t shortcutCount_ = 0;
  // Distance table over the global subgoals (nodes in subgoal id order), row-major by
  // the node a route starts from: its length and the slot, among the start node's global
  // edges in the two-level graph, of the first edge of a shortest route (kNoSlot: none,
  // or the same node).
  std::vector<double> tableDistance_;
  std::vector<std::uint16_t> tableFirstSlot_;
  // Landmarks: row per subgoal id of landmarkCount_ exact distances from each landmark,
  // packed as cardinal moves | diagonal moves << 16 (length = a + b sqrt2, exact), or
  // kNoLandmarkDistance where the landmark does not reach the subgoal.
  static constexpr std::uint32_t kNoLandmarkDistance = 0xFFFFFFFFu;
  int landmarkCount_ = 0;
  std::vector<std::uint32_t> landmarks_;         // subgoal ids
  std::vector<std::uint32_t> landmarkDistance_;  // subgoalCount() x landmarkCount_
  HierarchySearch search_ = HierarchySearch::TwoLevel;
};

}  // namespace sgrl
