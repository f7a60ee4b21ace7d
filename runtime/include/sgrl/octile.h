#pragma once
// The octile metric of docs/conventions.md section 2: 8-connected moves, cost 1 for a cardinal
// move and sqrt(2) for a diagonal one, no corner cutting. Header-only so that the
// hot loops of grid A* and the subgoal graph inline it.

#include <cstdint>
#include <cstdlib>

#include "sgrl/grid.h"

namespace sgrl {

/// sqrt(2) to full double precision (the cost of a diagonal move, conventions 2).
inline constexpr double kSqrt2 = 1.41421356237309504880;
inline constexpr double kSqrt2Minus1 = kSqrt2 - 1.0;

/// Octile distance for a displacement of |dx| x |dy| cells: max + (sqrt2 - 1) * min,
/// in cells. It is the length of any shortest obstacle-free 8-connected path.
inline double octileDistance(int dx, int dy) {
  // Integer min/max first (conditional moves): a branch on ax > ay mispredicts about
  // half the time in searches, where it was a fifth of a subgoal query's time.
  const int ax = std::abs(dx), ay = std::abs(dy);
  const int longer = ax > ay ? ax : ay, shorter = ax > ay ? ay : ax;
  return longer + kSqrt2Minus1 * shorter;
}
inline double octileDistance(Cell a, Cell b) { return octileDistance(b.x - a.x, b.y - a.y); }

/// The eight move directions. Cardinals first (E, N, W, S), then diagonals
/// (NE, NW, SW, SE); diagonal k (4..7) lies between cardinals k-4 and (k-3)%4.
enum class Direction : std::uint8_t { E = 0, N = 1, W = 2, S = 3, NE = 4, NW = 5, SW = 6, SE = 7 };
inline constexpr int kDirectionDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr int kDirectionDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

/// True when the single move from (x, y) by (dx, dy) (each in -1..1, not both 0)
/// is allowed on grid under conventions 2: the target is free and, for a diagonal, both
/// cardinal cells it passes are free. The source cell is not checked.
inline bool moveAllowed(const Grid& grid, int x, int y, int dx, int dy) {
  if (grid.blocked(x + dx, y + dy)) return false;
  if (dx != 0 && dy != 0) return grid.free(x + dx, y) && grid.free(x, y + dy);
  return true;
}

}  // namespace sgrl
