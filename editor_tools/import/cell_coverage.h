#pragma once
// Exact area of unit grid cells covered by a polygon, by clipping the polygon to each
// cell (Sutherland-Hodgman against the cell's four sides, then the shoelace formula).
// Used to rasterise Tiled collision objects; format-neutral.

#include <cstdint>
#include <functional>
#include <vector>

namespace sgrl::tools::detail {

struct PlanePoint {
  double x = 0.0, y = 0.0;
};

/// Cells [column, column + 1) x [row, row + 1) with column in [x0, x1) and row in [y0, y1).
struct CellWindow {
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Calls visit(column, row, area) for every cell of `window` that the polygon overlaps
/// with area > 0, in rows then columns (increasing); `area` is in cell units, in (0, 1].
/// The polygon is simple (not self-intersecting), convex or not, either orientation,
/// with finite coordinates in cell units; parts outside the window are ignored.
void forEachCoveredCell(const std::vector<PlanePoint>& polygon, const CellWindow& window,
                        const std::function<void(std::int64_t column, std::int64_t row, double area)>& visit);

/// Area of a simple polygon (absolute value of the shoelace sum).
double polygonArea(const std::vector<PlanePoint>& polygon);

}  // namespace sgrl::tools::detail
