#pragma once
// Grid A* under conventions 2 (8-connected, sqrt(2) diagonals, no corner cutting): the H-time
// baseline of paper Table 5 and the test oracle of the subgoal graph.
//
// Octile heuristic, binary heap with lazy deletion, ties broken toward larger g,
// flat per-cell arrays reset by a generation stamp: after the first query on a map
// size, a query allocates nothing (beyond growing the caller's result vector).
// Thread safety: the grid is only read; use one workspace per thread.

#include <cstddef>
#include <memory>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"

namespace sgrl {

namespace detail {
struct GridAStarState;
}

/// Reusable per-thread scratch memory of gridAStar (per-cell arrays reset by a
/// generation stamp and a binary heap; its layout is private). Not shareable between
/// threads. Movable, not copyable.
class GridAStarWorkspace {
 public:
  GridAStarWorkspace() noexcept;
  ~GridAStarWorkspace();
  GridAStarWorkspace(GridAStarWorkspace&&) noexcept;
  GridAStarWorkspace& operator=(GridAStarWorkspace&&) noexcept;
  /// Cells expanded by the last query (for statistics).
  std::size_t expandedCount() const;

 private:
  friend PathStatus gridAStar(const Grid&, Cell, Cell, GridAStarWorkspace&, GridPath&, int);
  std::unique_ptr<detail::GridAStarState> state_;  // created by the first query
};

/// Shortest path from start to goal on grid (cells). A blocked start or goal is snapped
/// to the nearest free cell within snapRadius (cells, >= 0; 0 disables snapping), see
/// snapToFreeCell. On Found, out.waypoints holds every cell of the path and out.length
/// its length in cells. Returns out.status.
PathStatus gridAStar(const Grid& grid, Cell start, Cell goal, GridAStarWorkspace& workspace, GridPath& out,
                     int snapRadius = kDefaultSnapRadius);

/// Convenience form returning the result by value.
inline GridPath gridAStar(const Grid& grid, Cell start, Cell goal, GridAStarWorkspace& workspace,
                          int snapRadius = kDefaultSnapRadius) {
  GridPath path;
  gridAStar(grid, start, goal, workspace, path, snapRadius);
  return path;
}

}  // namespace sgrl
