#pragma once
// Clearance primitives of Simple Subgoal Graphs (Uras, Koenig, Hernandez 2013; paper
// Definitions 1-3, conventions 4), shared by graph construction, queries and later variants
// (two-level graphs, local repair).
//
// Definition 1: a free cell s is a subgoal iff for some diagonal d = c1 + c2 the cell
// s + d is blocked while s + c1 and s + c2 are free (a convex obstacle corner).
//
// The cardinal clearance of a cell in direction c is the number of moves that can be
// made from it along c before reaching a blocked cell or a subgoal (that cell not
// counted). With them, the set of subgoals direct-h-reachable from a cell s is found
// by one scan per diagonal d (cardinals c1, c2): step along d; at the i-th diagonal
// cell read its clearance k along c1; the subgoal just past it (at k + 1) is direct-
// h-reachable iff k + 1 <= the smallest c1 clearance of the earlier diagonal cells,
// which then shrinks to k (likewise for c2). A target t = s + i*d + j*c1 is accepted
// exactly when the parallelogram of cells spanned by all shortest paths from s to t is
// free and holds no subgoal but s and t; that relation is symmetric, so the edge set
// is undirected, and the diagonal-first path between the two ends is valid both ways.
// Cost: O(length of the four diagonal scans), never a pairwise test.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/octile.h"

namespace sgrl {

class RepairableSubgoalGraph;

/// Definition 1 on grid (out of bounds = blocked).
bool isSubgoalCell(const Grid& grid, int x, int y);

class SubgoalClearance {
 public:
  static constexpr std::uint32_t kFreeCell = 0xFFFFFFFFu;     ///< code of a free non-subgoal cell
  static constexpr std::uint32_t kBlockedCell = 0xFFFFFFFEu;  ///< code of a blocked cell
  static constexpr int kMaxSide = 65535;                      ///< largest width/height (uint16 clearances)

  SubgoalClearance() = default;
  /// Identifies the subgoals of grid (ids in row-major order from the bottom-left)
  /// and computes the four cardinal clearances of every cell. Precondition:
  /// width, height <= kMaxSide.
  explicit SubgoalClearance(const Grid& grid);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Subgoal id, kFreeCell or kBlockedCell; kBlockedCell outside the map.
  std::uint32_t code(int x, int y) const {
    return (x < 0 || y < 0 || x >= width_ || y >= height_) ? kBlockedCell : clearances_[index(x, y)].code;
  }
  bool free(int x, int y) const { return code(x, y) != kBlockedCell; }
  bool isSubgoal(int x, int y) const { return code(x, y) < kBlockedCell; }
  const std::vector<Cell>& subgoals() const { return subgoals_; }
  /// Clearance of in-bounds cell (x, y) along cardinal direction c (0..3 = E, N, W, S).
  int clearance(int x, int y, int c) const { return clearances_[index(x, y)].moves[c]; }

  /// Calls visit(subgoalId, cell) once for every subgoal other than s that is
  /// direct-h-reachable from the free cell s (s itself may be a subgoal or not).
  template <class Visit>
  void forEachDirectHReachable(Cell s, Visit&& visit) const;

  /// True when b (free) is direct-h-reachable from a (free): every shortest path
  /// between them is unblocked and none passes through a subgoal other than a and b.
  /// Then [a, b] is optimal and the diagonal-first path from a to b is valid.
  /// O(min(|dx|, |dy|)). a == b gives true.
  bool directHReachable(Cell a, Cell b) const;

  /// Bytes held (for statistics).
  std::size_t memoryBytes() const;

 private:
  friend class RepairableSubgoalGraph;  // edits codes and clearances in place after grid edits
  // A cell's code and clearances side by side: a scan step reads both, so one cache
  // line instead of two (query connects are dominated by these reads).
  struct Clearances {
    std::uint16_t moves[4];  // E, N, W, S
    std::uint32_t code;      // subgoal id, kFreeCell or kBlockedCell
  };
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<Clearances> clearances_;
  std::vector<Cell> subgoals_;
};

template <class Visit>
void SubgoalClearance::forEachDirectHReachable(Cell s, Visit&& visit) const {
  const Clearances& origin = clearances_[index(s.x, s.y)];
  for (int c = 0; c < 4; ++c) {
    const int k = origin.moves[c] + 1;
    const int x = s.x + k * kDirectionDx[c], y = s.y + k * kDirectionDy[c];
    const std::uint32_t found = code(x, y);
    if (found < kBlockedCell) visit(found, Cell{x, y});
  }
  // Per step, the current cell's clearances also answer the no-corner-cutting test: a
  // clearance above 0 means that neighbour is free (only a 0 needs a look at the code).
  // Two free side neighbours keep the diagonal cell inside the map, so the step itself
  // needs no bounds check.
  for (int d = 4; d < 8; ++d) {
    const int c1 = d - 4, c2 = (d - 3) % 4;
    const int dx = kDirectionDx[d], dy = kDirectionDy[d];
    const int horizontal = dx > 0 ? 0 : 2, vertical = dy > 0 ? 1 : 3;
    const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(dy) * width_ + dx;
    int limit1 = origin.moves[c1], limit2 = origin.moves[c2];
    int x = s.x, y = s.y;
    const Clearances* cell = &origin;
    for (;;) {
      if (cell->moves[horizontal] == 0 && !free(x + dx, y)) break;  // corner cut (conventions 2)
      if (cell->moves[vertical] == 0 && !free(x, y + dy)) break;
      x += dx;
      y += dy;
      cell += stride;
      const std::uint32_t here = cell->code;
      if (here == kBlockedCell) break;
      if (here != kFreeCell) {
        visit(here, Cell{x, y});
        break;
      }
      const int k1 = cell->moves[c1];
      if (k1 < limit1) {
        const int fx = x + (k1 + 1) * kDirectionDx[c1], fy = y + (k1 + 1) * kDirectionDy[c1];
        const std::uint32_t found = code(fx, fy);
        if (found < kBlockedCell) visit(found, Cell{fx, fy});
        limit1 = k1;
      }
      const int k2 = cell->moves[c2];
      if (k2 < limit2) {
        const int fx = x + (k2 + 1) * kDirectionDx[c2], fy = y + (k2 + 1) * kDirectionDy[c2];
        const std::uint32_t found = code(fx, fy);
        if (found < kBlockedCell) visit(found, Cell{fx, fy});
        limit2 = k2;
      }
    }
  }
}

}  // namespace sgrl
