// Alert areas are a threshold on the exact squared distances, compared in integers
// so that one map serves every radius without rounding surprises.
#include "sgrl/alert_areas.h"

#include <algorithm>
#include <cmath>

namespace sgrl {

std::int64_t alertSquaredLimit(double threshold, double cellSize) {
  if (!(threshold > 0.0) || !(cellSize > 0.0)) return 0;
  const double cells = threshold / cellSize;
  const double squared = std::min(cells * cells, 1e18);
  // Squared distances within relative 1e-9 of the threshold are ties, not alerts:
  // decimal inputs such as 1.2 m / 0.05 m do not divide exactly in binary.
  return static_cast<std::int64_t>(std::ceil(squared - 1e-9 * std::max(1.0, squared)));
}

namespace {

bool alertSquared(std::int32_t squared, std::int64_t limit) {
  return squared > 0 && squared != DistanceMap::kNoObstacle && squared < limit;
}

}  // namespace

bool isAlertCell(const DistanceMap& map, int x, int y, const AlertSettings& settings) {
  if (!map.grid().inBounds(x, y) || map.grid().blocked(x, y)) return false;
  return alertSquared(map.squaredCellDistance(x, y), alertSquaredLimit(settings.threshold(), map.grid().cellSize()));
}

Grid planningGrid(const DistanceMap& map, const AlertSettings& settings) {
  Grid planning = map.grid();
  const std::int64_t limit = alertSquaredLimit(settings.threshold(), planning.cellSize());
  const auto& squared = map.squaredCellDistances();
  for (int y = 0; y < planning.height(); ++y)
    for (int x = 0; x < planning.width(); ++x)
      if (alertSquared(squared[planning.index(x, y)], limit)) planning.setBlocked(x, y);
  return planning;
}

std::size_t alertCellCount(const DistanceMap& map, const AlertSettings& settings) {
  const std::int64_t limit = alertSquaredLimit(settings.threshold(), map.grid().cellSize());
  return static_cast<std::size_t>(std::count_if(map.squaredCellDistances().begin(), map.squaredCellDistances().end(),
                                                [&](std::int32_t squared) { return alertSquared(squared, limit); }));
}

}  // namespace sgrl
