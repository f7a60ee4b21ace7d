#pragma once
// Occupancy grid in the frames of docs/conventions.md section 1.
//
// World frame: right-handed, x right, y up, angles counter-clockwise from +x.
// Cell (x, y) covers world [ox + x*s, ox + (x+1)*s) x [oy + y*s, oy + (y+1)*s),
// with cell size s and origin (ox, oy). Row y = 0 is the BOTTOM row. Storage is
// row-major from the bottom row: index = y * width + x. Formats that list rows
// top-down (MovingAI, images, Tiled) are flipped by their importers.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sgrl/result.h"

namespace sgrl {

/// A point or vector in world units.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend constexpr bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
  friend constexpr bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
};

/// Integer cell coordinates; (0, 0) is the bottom-left cell.
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
  friend constexpr bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// Inclusive-exclusive cell rectangle [x0, x1) x [y0, y1).
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

class Grid {
 public:
  Grid() = default;
  /// All cells free. width, height >= 0; cellSize > 0 in world units per cell.
  Grid(int width, int height, double cellSize = 1.0, Vec2 origin = {});
  /// A grid of the given cells (1 = blocked, 0 = free, index = y * width + x). Fails
  /// unless width, height >= 0, cells.size() == width * height, every entry is 0 or 1,
  /// and cellSize > 0 and the origin are finite.
  static Result<Grid> fromCells(int width, int height, double cellSize, Vec2 origin, std::vector<std::uint8_t> cells);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t cellCount() const { return blocked_.size(); }
  double cellSize() const { return cellSize_; }
  Vec2 origin() const { return origin_; }
  void setCellSize(double cellSize) { cellSize_ = cellSize; }
  void setOrigin(Vec2 origin) { origin_ = origin; }

  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  /// Cells outside the map count as blocked (docs/conventions.md section 2).
  bool blocked(int x, int y) const { return !inBounds(x, y) || blocked_[index(x, y)] != 0; }
  bool free(int x, int y) const { return !blocked(x, y); }
  void setBlocked(int x, int y, bool isBlocked = true) { blocked_[index(x, y)] = isBlocked ? 1 : 0; }
  /// Sets every in-bounds cell of rect (clipped to the map).
  void setBlocked(CellRect rect, bool isBlocked = true);

  /// Raw cells, 1 = blocked, 0 = free, index = y * width + x.
  const std::vector<std::uint8_t>& cells() const { return blocked_; }
  std::size_t blockedCount() const;

  /// World position of the centre of cell (x, y).
  Vec2 cellCenter(int x, int y) const { return {origin_.x + (x + 0.5) * cellSize_, origin_.y + (y + 0.5) * cellSize_}; }
  /// The cell containing world point p (may be out of bounds; check inBounds).
  Cell worldToCell(Vec2 p) const;
  /// Width and height of the map in world units.
  Vec2 worldSize() const { return {width_ * cellSize_, height_ * cellSize_}; }

  /// Member by member: sizes, cell size, origin, cells.
  friend bool operator==(const Grid& a, const Grid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.cellSize_ == b.cellSize_ && a.origin_ == b.origin_ &&
           a.blocked_ == b.blocked_;
  }
  friend bool operator!=(const Grid& a, const Grid& b) { return !(a == b); }

 private:
  int width_ = 0;
  int height_ = 0;
  double cellSize_ = 1.0;
  Vec2 origin_{};
  std::vector<std::uint8_t> blocked_;
};

}  // namespace sgrl
