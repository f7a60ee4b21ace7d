#pragma once
// Alert areas (docs/conventions.md section 3, paper 3.3): free cells closer to an obstacle than
// robot radius + safety distance. They are a threshold on one distance map, so any
// radius is served without a rebuild. The planning grid blocks obstacles and alert
// cells; policies never see it (sensors see the real geometry).

#include <cstddef>
#include <cstdint>

#include "sgrl/distance_map.h"
#include "sgrl/grid.h"

namespace sgrl {

struct AlertSettings {
  double robotRadius = 0.3;     ///< world units, > 0
  double safetyDistance = 0.9;  ///< world units, >= 0
  double threshold() const { return robotRadius + safetyDistance; }
};

/// A free cell whose distance (world units, cell centre to nearest blocked cell
/// centre) is below settings.threshold() is an alert cell. Distances equal to the
/// threshold (up to rounding of the decimal inputs, relative 1e-9) are not alert.
/// Blocked and out-of-bounds cells are never alert cells.
bool isAlertCell(const DistanceMap& map, int x, int y, const AlertSettings& settings);
/// The planning grid: obstacles plus alert cells blocked; same size, cell size, origin.
Grid planningGrid(const DistanceMap& map, const AlertSettings& settings);
/// Number of alert cells on the map.
std::size_t alertCellCount(const DistanceMap& map, const AlertSettings& settings);
/// Squared cell distances strictly below this value are alert (for callers that scan
/// squaredCellDistances() directly). 0 when the threshold is <= 0.
std::int64_t alertSquaredLimit(double threshold, double cellSize);

}  // namespace sgrl
