#pragma once
// Grid A* under conventions 2 (8-connected, sqrt(2) diagonals, no corner cutting): the H-time
// baseline of paper Table 5 and the test oracle of the subgoal graph.
//
// Octile heuristic, binary heap with lazy deletion, ties broken toward larger g,
// flat per-cell arrays reset by a generation stamp: after the first query on a map
// size, a query allocates nothing (beyond growing the caller's result vector).
// Thread safety: the grid is only read; use one workspace per thread.

#include <cstdint>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"

namespace sgrl {

/// Reusable per-thread scratch memory of gridAStar. Not shareable between threads.
class GridAStarWorkspace {
 public:
  GridAStarWorkspace() = default;
  /// Cells expanded by the last query (for statistics).
  std::size_t expandedCount() const { return expanded_; }

 private:
  friend PathStatus gridAStar(const Grid&, Cell, Cell, GridAStarWorkspace&, GridPath&, int);
  struct Node {
    double g;
    std::uint32_t stamp;
    std::uint8_t parentMove;  // direction index 0..7 of the move that reached the cell
    std::uint8_t closed;
  };
  struct HeapEntry {
    double f;
    double g;
    std::uint32_t cell;
  };
  void prepare(std::size_t cellCount);
  std::vector<Node> nodes_;
  std::vector<HeapEntry> heap_;
  std::uint32_t stamp_ = 0;
  std::size_t expanded_ = 0;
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
