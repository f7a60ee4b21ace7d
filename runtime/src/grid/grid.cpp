#include "sgrl/grid.h"

#include <algorithm>
#include <cmath>

#include "sgrl/detail/assert.h"

namespace sgrl {

Grid::Grid(int width, int height, double cellSize, Vec2 origin)
    : width_(std::max(width, 0)),
      height_(std::max(height, 0)),
      cellSize_(cellSize),
      origin_(origin),
      blocked_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0) {
  SGRL_ASSERT(cellSize > 0.0);
}

Result<Grid> Grid::fromCells(int width, int height, double cellSize, Vec2 origin, std::vector<std::uint8_t> cells) {
  if (width < 0 || height < 0)
    return Error{"grid size " + std::to_string(width) + " x " + std::to_string(height) + " is negative"};
  if (!std::isfinite(cellSize) || cellSize <= 0.0 || !std::isfinite(origin.x) || !std::isfinite(origin.y))
    return Error{"grid cell size must be finite and > 0 and its origin finite"};
  if (cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    return Error{"grid of " + std::to_string(width) + " x " + std::to_string(height) + " cells given " +
                 std::to_string(cells.size()) + " cell values"};
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i] > 1)
      return Error{"grid cell " + std::to_string(i) + " is " + std::to_string(cells[i]) +
                   ", expected 0 (free) or 1 (blocked)"};
  Grid grid;
  grid.width_ = width;
  grid.height_ = height;
  grid.cellSize_ = cellSize;
  grid.origin_ = origin;
  grid.blocked_ = std::move(cells);
  return grid;
}

void Grid::setBlocked(CellRect rect, bool isBlocked) {
  const int x0 = std::max(rect.x0, 0), y0 = std::max(rect.y0, 0);
  const int x1 = std::min(rect.x1, width_), y1 = std::min(rect.y1, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) setBlocked(x, y, isBlocked);
}

std::size_t Grid::blockedCount() const {
  return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), std::uint8_t{1}));
}

Cell Grid::worldToCell(Vec2 p) const {
  return {static_cast<int>(std::floor((p.x - origin_.x) / cellSize_)),
          static_cast<int>(std::floor((p.y - origin_.y) / cellSize_))};
}

}  // namespace sgrl
