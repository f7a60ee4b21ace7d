#pragma once
// Two-level subgoal graph (TSG; Uras, Koenig, Hernandez 2013) on a planning grid: the
// subgoals of the simple graph (SubgoalGraph, conventions 4) split into global and local ones
// so that a query searches only the global subgoals plus the local subgoals that touch
// its start or goal. Same query contract as SubgoalGraph::findPath: the answer is a
// sequence [start, subgoals..., goal] whose consecutive cells are directly h-reachable
// (added edges are expanded back into their intermediate subgoals), and its length is
// the optimal grid length of conventions 2.
//
// Construction (docs/two-level-and-repair.md): start from the simple graph with every
// subgoal global. Visit the subgoals in id order; subgoal s becomes local when, for
// every pair (p, q) of its current neighbours (any level), either the graph without s
// holds a path p..q no longer than c(p, s) + c(s, q) whose interior subgoals are all
// global, or p and q are h-reachable through s (c(p, s) + c(s, q) = h(p, q)), in which
// case the edge (p, q) of length h(p, q) is added (remembering s as its midpoint). A
// pair with neither keeps s global. Invariant: between any two subgoals some shortest
// path has only global interior subgoals, which is what the query relies on.
//
// Layout: CSR adjacency per subgoal with the global neighbours first; each edge holds
// its target id and coordinates (the octile edge cost is computed from them, so the
// search reads no second array); an added edge a-b through v stores the indices of its
// two halves a-v and v-b, so expanding it is an in-order walk of that tree. A local
// subgoal's edges to global subgoals are its only link to the search level.
//
// Thread safety: a built graph is immutable; any number of threads may call the const
// queries at once, each with its own TwoLevelQueryWorkspace.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/result.h"
#include "sgrl/subgoal_clearance.h"

namespace sgrl {

class TwoLevelSubgoalGraph;
namespace detail {
struct TwoLevelQueryState;
struct TwoLevelQuery;
struct SubgoalHierarchyQuery;
}  // namespace detail

/// Per-thread scratch memory of TwoLevelSubgoalGraph queries (node arrays reset by a
/// generation stamp, a 4-ary heap and the goal's connection, cached while the same goal
/// is queried again on the same graph; its layout is private). After the first query on
/// a graph, queries allocate nothing except when the caller's result vector must grow.
/// Movable, not copyable.
class TwoLevelQueryWorkspace {
 public:
  TwoLevelQueryWorkspace() noexcept;
  ~TwoLevelQueryWorkspace();
  TwoLevelQueryWorkspace(TwoLevelQueryWorkspace&&) noexcept;
  TwoLevelQueryWorkspace& operator=(TwoLevelQueryWorkspace&&) noexcept;
  /// Graph nodes expanded by the last query (for statistics).
  std::size_t expandedCount() const;

 private:
  friend class TwoLevelSubgoalGraph;
  std::unique_ptr<detail::TwoLevelQueryState> state_;  // created by the first query
};

class TwoLevelSubgoalGraph {
 public:
  TwoLevelSubgoalGraph() = default;
  /// Builds the simple graph of planningGrid (copied; blocked cells are obstacles or
  /// alert cells) and splits it into two levels. Fails when a side exceeds
  /// SubgoalClearance::kMaxSide cells.
  static Result<TwoLevelSubgoalGraph> build(const Grid& planningGrid);

  const Grid& grid() const { return grid_; }
  const SubgoalClearance& clearance() const { return clearance_; }
  std::size_t subgoalCount() const { return cells_.size(); }
  std::size_t globalSubgoalCount() const { return globalCount_; }
  bool isGlobal(std::uint32_t id) const { return global_[id] != 0; }
  /// Undirected edges of all levels (simple-graph edges plus added ones).
  std::size_t edgeCount() const { return edges_.size() / 2; }
  /// Undirected edges between two global subgoals (the searched level).
  std::size_t globalEdgeCount() const { return globalEdgeCount_; }
  /// Undirected edges added by the construction (each stands for a chain of subgoals).
  std::size_t addedEdgeCount() const { return addedEdgeCount_; }
  Cell subgoal(std::uint32_t id) const { return cells_[id]; }
  /// Neighbour ids of subgoal id (global ones first).
  std::vector<std::uint32_t> neighbours(std::uint32_t id) const;
  /// Intermediate subgoals of the edge from a to its neighbour b, in order from a to b
  /// (empty for an edge of the simple graph). Precondition: b is a neighbour of a.
  std::vector<std::uint32_t> edgeMidpoints(std::uint32_t a, std::uint32_t b) const;
  /// Bytes held by the graph, the clearances and the grid copy.
  std::size_t memoryBytes() const;

  /// Same contract as SubgoalGraph::findPath: a blocked start or goal is snapped to the
  /// nearest free cell within snapRadius cells (>= 0); on Found, out.waypoints =
  /// [start, subgoals..., goal] with consecutive entries directly h-reachable, and
  /// out.length is its exact octile length in cells (the optimal grid length).
  PathStatus findPath(Cell start, Cell goal, TwoLevelQueryWorkspace& workspace, GridPath& out,
                      int snapRadius = kDefaultSnapRadius) const;
  GridPath findPath(Cell start, Cell goal, TwoLevelQueryWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    GridPath path;
    findPath(start, goal, workspace, path, snapRadius);
    return path;
  }
  /// Same with world coordinates (Grid::worldToCell of each point).
  GridPath findPath(Vec2 start, Vec2 goal, TwoLevelQueryWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    return findPath(grid_.worldToCell(start), grid_.worldToCell(goal), workspace, snapRadius);
  }

 private:
  friend class NavGraphCodec;  // writes and reads the arrays of a baked asset (runtime/src/asset)
  friend class TwoLevelBuilder;
  friend class SubgoalHierarchy;                // builds its contraction hierarchy on the global level
  friend struct detail::TwoLevelQuery;          // the query's steps (runtime/src/subgoal/two_level_query.h)
  friend struct detail::SubgoalHierarchyQuery;  // the hierarchy's query reads the levels
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  /// One directed edge: target id and its cell (uint16 fits kMaxSide).
  struct Edge {
    std::uint32_t target;
    std::uint16_t x, y;
  };
  std::uint32_t findEdge(std::uint32_t from, std::uint32_t to) const;
  /// A serial no other graph of this process has (workspaces key their caches on it).
  static std::uint64_t newSerial();

  Grid grid_;
  SubgoalClearance clearance_;
  std::vector<Cell> cells_;                // subgoal cells by id
  std::vector<std::uint8_t> global_;       // 1 = global
  std::vector<std::uint32_t> offsets_;     // subgoalCount() + 1 entries into edges_
  std::vector<std::uint32_t> globalEnds_;  // per subgoal: end of its global neighbours
  std::vector<Edge> edges_;                // CSR, both directions of every edge
  /// Per directed edge a -> b added through midpoint v: the edges a -> v and v -> b
  /// (either may itself be added); kNone for an edge of the simple graph.
  struct Split {
    std::uint32_t first;
    std::uint32_t second;
  };
  std::vector<Split> splits_;  // one per entry of edges_
  std::size_t globalCount_ = 0;
  std::size_t globalEdgeCount_ = 0;
  std::size_t addedEdgeCount_ = 0;
  std::uint64_t serial_ = 0;  // unique per build (lets workspaces cache goal links)
};

}  // namespace sgrl
