#pragma once
// Exact Euclidean distance map of an occupancy grid (docs/conventions.md section 3, paper 3.3).
//
// For every cell it holds the exact squared distance, in cells^2, from the cell's
// centre to the centre of the nearest blocked cell. Cells outside the map count as
// blocked unless the caller says otherwise. Frames follow grid.h: cell (x, y) with
// row 0 at the bottom. The full build is a linear-time separable transform
// (column pass, then a lower envelope of parabolas per row); setBlocked/setFree
// update only the affected region and leave the map equal to a full rebuild,
// exactly. docs/distance-map.md explains the algorithms and why they are exact.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl {

/// What the last setBlocked/setFree call did (for benchmarks and tests).
struct DistanceUpdateStats {
  std::size_t floodCells = 0;       ///< cells reached by the region search around the rect
  std::size_t recomputedCells = 0;  ///< cells whose distance was evaluated again
  std::size_t changedCells = 0;     ///< cells whose squared distance actually changed
  std::size_t columnCells = 0;      ///< column-distance entries rewritten
};

class DistanceMap {
 public:
  /// Value of squaredCellDistance when no blocked cell exists at all (only possible
  /// with outsideIsBlocked = false and an obstacle-free grid).
  static constexpr std::int32_t kNoObstacle = std::numeric_limits<std::int32_t>::max();
  /// Largest supported width or height in cells (keeps squared distances in int32).
  static constexpr int kMaxSide = 32000;

  /// An empty map (0 x 0 cells); fill it with rebuild.
  DistanceMap() = default;
  /// Full exact Euclidean distance transform of grid, O(width * height).
  /// grid: any size up to kMaxSide cells a side (an empty grid gives an empty map).
  /// outsideIsBlocked: cells outside the map count as blocked (conventions 3 default); when
  /// false only the grid's own blocked cells are obstacles.
  /// Fails (ErrorCode::BadArgument) if width or height exceeds kMaxSide.
  static Result<DistanceMap> build(const Grid& grid, bool outsideIsBlocked = true);
  /// Full build again for grid, reusing this map's storage: no allocation when the size
  /// is unchanged. Same result and limits as build; on failure the map is left unchanged.
  Status rebuild(const Grid& grid, bool outsideIsBlocked = true);

  /// The occupancy the map currently reflects (including incremental updates).
  const Grid& grid() const { return grid_; }
  int width() const { return grid_.width(); }
  int height() const { return grid_.height(); }
  bool outsideIsBlocked() const { return outsideIsBlocked_; }

  /// Exact squared distance in cells^2 from the centre of cell (x, y) to the nearest
  /// blocked cell centre: 0 on blocked cells, kNoObstacle if there is no obstacle.
  /// Cells outside the map return 0 (they count as blocked, as in Grid::blocked).
  std::int32_t squaredCellDistance(int x, int y) const {
    return grid_.inBounds(x, y) ? squared_[grid_.index(x, y)] : 0;
  }
  /// The same in world units: sqrt(squaredCellDistance) * cellSize; +infinity for kNoObstacle.
  double distance(int x, int y) const;
  /// Largest distance on the map in world units (0 for an empty map; +infinity if
  /// there is no obstacle at all).
  double maxDistance() const;
  /// All squared distances, index = y * width + x (see squaredCellDistance).
  const std::vector<std::int32_t>& squaredCellDistances() const { return squared_; }

  /// Incremental updates (dynamic brushfire, exact Euclidean): mark every cell of rect
  /// (clipped to the map) blocked / free and recompute only the cells whose distance
  /// can change. Afterwards the map equals DistanceMap::build(grid(), outsideIsBlocked()).
  /// No heap allocation after the first few updates.
  void setBlocked(CellRect rect);
  void setFree(CellRect rect);
  /// What the last setBlocked/setFree call did.
  const DistanceUpdateStats& lastUpdateStats() const { return stats_; }

 private:
  void buildColumnDistances();
  void buildAllRows();
  void evaluateFreeRun(int y, int x0, int x1);
  void raiseColumnDistances(const CellRect& rect);
  void lowerColumnDistances(const CellRect& rect);
  /// Marks cells reachable from rect through cells with sqrt(dist(q, target)) <=
  /// sqrt(squared(q)) + sqrt(2); calls visit(index, x, y, squaredToTarget) on each.
  template <class Visit>
  void floodNear(const CellRect& rect, const CellRect& target, Visit&& visit);
  void recomputeRowSpan(int y, int x0, int x1);
  void nextStamp();

  Grid grid_;
  bool outsideIsBlocked_ = true;
  std::vector<std::int32_t> squared_;  ///< exact squared distance, cells^2
  std::vector<std::int16_t>
      columnDistance_;  ///< distance to nearest blocked cell in the same column (int16 halves memory traffic)
  DistanceUpdateStats stats_;
  mutable double maxDistanceCache_ = -1.0;  ///< < 0: not computed since the last change

  // Scratch reused across calls so that updates do not allocate.
  std::vector<std::int32_t> envelopePositions_;
  std::vector<std::int32_t> envelopeValues_;
  std::vector<std::int32_t> rowScratch_;
  std::vector<std::uint32_t> stamp_;  ///< stamp_[i] == currentStamp_: visited in this update
  std::uint32_t currentStamp_ = 0;
  std::vector<std::int32_t> stack_;
  std::vector<std::int32_t> spanMin_, spanMax_;  ///< per row: x range to recompute (min > max: none)
};

}  // namespace sgrl
