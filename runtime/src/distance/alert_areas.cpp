// Alert areas are a threshold on the exact squared distances, compared in integers
// so that one map serves every radius without rounding surprises. The face rule needs
// the squares near a cell, but only for the cells whose centre distance lies within
// half a cell diagonal of the threshold: the centre distance bounds the face distance
// from above, and from below by that diagonal.
#include "sgrl/alert_areas.h"

#include <algorithm>
#include <cmath>

namespace sgrl {

namespace {

/// A squared threshold as an integer limit: values strictly below it are alert. Squared
/// distances within relative 1e-9 of the threshold are ties, not alerts: decimal inputs
/// such as 1.2 m / 0.05 m do not divide exactly in binary.
std::int64_t limitOf(double squared) {
  return static_cast<std::int64_t>(std::ceil(squared - 1e-9 * std::max(1.0, squared)));
}

}  // namespace

std::int64_t alertSquaredLimit(double threshold, double cellSize) {
  if (!(threshold > 0.0) || !(cellSize > 0.0)) return 0;
  const double cells = threshold / cellSize;
  return limitOf(std::min(cells * cells, 1e18));
}

const char* clearanceRuleName(ClearanceRule rule) { return rule == ClearanceRule::CellFaces ? "faces" : "centres"; }

namespace {

/// The alert test of one cell under either rule, with its limits computed once per map.
class AlertClassifier {
 public:
  AlertClassifier(const DistanceMap& map, const AlertSettings& settings)
      : map_(map), faces_(settings.clearance == ClearanceRule::CellFaces) {
    const double cellSize = map.grid().cellSize();
    centreLimit_ = alertSquaredLimit(settings.threshold(), cellSize);
    if (!faces_ || centreLimit_ == 0) return;
    const double cells = std::min(settings.threshold() / cellSize, 1e8);
    // In half cells: a square at cell offset (dx, dy) is max(2|dx| - 1, 0) and
    // max(2|dy| - 1, 0) half cells away along each axis.
    faceLimit_ = limitOf(4.0 * cells * cells);
    // Beyond threshold + half a diagonal (centre distance) no square is near enough.
    const double far = cells + std::sqrt(0.5);
    farLimit_ = limitOf(far * far) + 1;
    window_ = static_cast<int>(std::ceil(cells + 0.5));
  }

  bool alert(int x, int y, std::int32_t squared) const {
    if (squared <= 0 || squared == DistanceMap::kNoObstacle) return false;
    if (squared < centreLimit_) return true;  // faces are never farther than centres
    if (!faces_ || squared >= farLimit_) return false;
    const Grid& grid = map_.grid();
    for (int dy = -window_; dy <= window_; ++dy)
      for (int dx = -window_; dx <= window_; ++dx) {
        const int cx = x + dx, cy = y + dy;
        const bool blocked = grid.inBounds(cx, cy) ? grid.blocked(cx, cy) : map_.outsideIsBlocked();
        if (!blocked) continue;
        const std::int64_t ax = std::max(2 * std::abs(dx) - 1, 0), ay = std::max(2 * std::abs(dy) - 1, 0);
        if (ax * ax + ay * ay < faceLimit_) return true;
      }
    return false;
  }

 private:
  const DistanceMap& map_;
  bool faces_;
  std::int64_t centreLimit_ = 0;
  std::int64_t faceLimit_ = 0;
  std::int64_t farLimit_ = 0;
  int window_ = 0;
};

}  // namespace

bool isAlertCell(const DistanceMap& map, int x, int y, const AlertSettings& settings) {
  if (!map.grid().inBounds(x, y) || map.grid().blocked(x, y)) return false;
  return AlertClassifier(map, settings).alert(x, y, map.squaredCellDistance(x, y));
}

Grid planningGrid(const DistanceMap& map, const AlertSettings& settings) {
  Grid planning = map.grid();
  const AlertClassifier classifier(map, settings);
  const auto& squared = map.squaredCellDistances();
  for (int y = 0; y < planning.height(); ++y)
    for (int x = 0; x < planning.width(); ++x)
      if (classifier.alert(x, y, squared[planning.index(x, y)])) planning.setBlocked(x, y);
  return planning;
}

std::size_t alertCellCount(const DistanceMap& map, const AlertSettings& settings) {
  const AlertClassifier classifier(map, settings);
  const Grid& grid = map.grid();
  const auto& squared = map.squaredCellDistances();
  std::size_t count = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) count += classifier.alert(x, y, squared[grid.index(x, y)]);
  return count;
}

}  // namespace sgrl
