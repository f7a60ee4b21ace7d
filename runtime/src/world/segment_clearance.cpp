#include "world/segment_clearance.h"

#include <algorithm>
#include <cmath>

namespace sgrl::detail {

namespace {

/// The cells [first, last] whose closed intervals [k, k + 1] meet [lo, hi] (lo <= hi).
void cellRange(double lo, double hi, double& first, double& last) {
  first = std::floor(lo);
  if (first == lo) first -= 1.0;  // lo on a cell boundary also touches the cell below
  last = std::floor(hi);
}

}  // namespace

bool segmentClear(const Grid& grid, Vec2 a, Vec2 b) {
  // In cell units: cell (x, y) is the square [x, x + 1] x [y, y + 1].
  const double size = grid.cellSize();
  const double ax = (a.x - grid.origin().x) / size, ay = (a.y - grid.origin().y) / size;
  const double bx = (b.x - grid.origin().x) / size, by = (b.y - grid.origin().y) / size;
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return false;
  const double width = grid.width(), height = grid.height();
  if (std::min(ax, bx) < 0.0 || std::max(ax, bx) > width || std::min(ay, by) < 0.0 || std::max(ay, by) > height)
    return false;
  // Column by column: the part of the segment over the column's closed x interval gives
  // a closed y interval, and every cell of the column whose square meets it must be free.
  double firstColumn = 0.0, lastColumn = 0.0;
  cellRange(std::min(ax, bx), std::max(ax, bx), firstColumn, lastColumn);
  for (double column = firstColumn; column <= lastColumn; column += 1.0) {
    double ylo = 0.0, yhi = 0.0;
    if (ax == bx) {
      ylo = std::min(ay, by);
      yhi = std::max(ay, by);
    } else {
      const double x0 = std::max(column, std::min(ax, bx));
      const double x1 = std::min(column + 1.0, std::max(ax, bx));
      const double slope = (by - ay) / (bx - ax);
      const double y0 = ay + (x0 - ax) * slope, y1 = ay + (x1 - ax) * slope;
      ylo = std::min(y0, y1);
      yhi = std::max(y0, y1);
    }
    double firstRow = 0.0, lastRow = 0.0;
    cellRange(ylo, yhi, firstRow, lastRow);
    for (double row = firstRow; row <= lastRow; row += 1.0)
      if (grid.blocked(static_cast<int>(column), static_cast<int>(row))) return false;
  }
  return true;
}

}  // namespace sgrl::detail
