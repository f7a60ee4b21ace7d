#pragma once
// Simple Subgoal Graph (paper 3.3, Algorithm 1, Definitions 1-3; conventions 4) on a
// planning grid (obstacles + alert cells blocked).
//
// Layout: subgoal coordinates in id order (row-major from the bottom-left), edges in
// CSR form (offsets per subgoal into one uint32 neighbour array; every undirected
// edge is stored in both lists). Edge lengths are not stored: an edge's length is the
// octile distance of its end cells, computed on the fly from the coordinates that the
// heuristic reads anyway. The SubgoalClearance of the grid is kept for connecting
// start and goal at query time.
//
// Thread safety: a built graph is immutable; any number of threads may call the
// const query functions at once, each with its own SubgoalQueryWorkspace.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/result.h"
#include "sgrl/span.h"
#include "sgrl/subgoal_clearance.h"

namespace sgrl {

class SubgoalGraph;
class RepairableSubgoalGraph;
namespace detail {
struct SubgoalQueryState;
}

/// Per-thread scratch memory of SubgoalGraph and RepairableSubgoalGraph queries (node
/// arrays reset by a generation stamp and a binary heap; its layout is private). After
/// the first query on a graph, queries allocate nothing except when the caller's result
/// vector must grow. Movable, not copyable.
class SubgoalQueryWorkspace {
 public:
  SubgoalQueryWorkspace() noexcept;
  ~SubgoalQueryWorkspace();
  SubgoalQueryWorkspace(SubgoalQueryWorkspace&&) noexcept;
  SubgoalQueryWorkspace& operator=(SubgoalQueryWorkspace&&) noexcept;
  /// Graph nodes expanded by the last query (for statistics).
  std::size_t expandedCount() const;

 private:
  friend class SubgoalGraph;
  friend class RepairableSubgoalGraph;
  std::unique_ptr<detail::SubgoalQueryState> state_;  // created by the first query
};

class SubgoalGraph {
 public:
  SubgoalGraph() = default;
  /// Builds the graph of planningGrid (copied; blocked cells are obstacles or alert
  /// cells). Fails when a side exceeds SubgoalClearance::kMaxSide cells.
  static Result<SubgoalGraph> build(const Grid& planningGrid);

  const Grid& grid() const { return grid_; }
  const SubgoalClearance& clearance() const { return clearance_; }
  std::size_t subgoalCount() const { return clearance_.subgoals().size(); }
  /// Undirected edges.
  std::size_t edgeCount() const { return neighbours_.size() / 2; }
  Cell subgoal(std::uint32_t id) const { return clearance_.subgoals()[id]; }
  Span<const std::uint32_t> neighbours(std::uint32_t id) const {
    return {neighbours_.data() + offsets_[id], offsets_[id + 1] - offsets_[id]};
  }
  /// Bytes held by the graph, the clearances and the grid copy.
  std::size_t memoryBytes() const;

  /// FindPath of Algorithm 1 between cells: TryDirectPath, else connect start and goal
  /// to their direct-h-reachable subgoals (in the workspace; the graph is not changed)
  /// and A* over the graph with the octile heuristic. A blocked (alert) start or goal
  /// is first snapped to the nearest free cell within snapRadius cells (>= 0).
  /// On Found, out.waypoints = [start, subgoals..., goal] and out.length is the exact
  /// octile length in cells (equal to the optimal grid length, conventions 2).
  PathStatus findPath(Cell start, Cell goal, SubgoalQueryWorkspace& workspace, GridPath& out,
                      int snapRadius = kDefaultSnapRadius) const;
  GridPath findPath(Cell start, Cell goal, SubgoalQueryWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    GridPath path;
    findPath(start, goal, workspace, path, snapRadius);
    return path;
  }
  /// Same with world coordinates (Grid::worldToCell of each point).
  GridPath findPath(Vec2 start, Vec2 goal, SubgoalQueryWorkspace& workspace,
                    int snapRadius = kDefaultSnapRadius) const {
    return findPath(grid_.worldToCell(start), grid_.worldToCell(goal), workspace, snapRadius);
  }

 private:
  friend class NavGraphCodec;  // writes and reads the arrays of a baked asset (runtime/src/asset)
  Grid grid_;
  SubgoalClearance clearance_;
  std::vector<std::uint32_t> offsets_;     // subgoalCount() + 1 entries
  std::vector<std::uint32_t> neighbours_;  // CSR targets
};

}  // namespace sgrl
