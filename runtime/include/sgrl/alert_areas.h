#pragma once
// Alert areas (docs/conventions.md section 3, paper 3.3): free cells closer to an obstacle than
// robot radius + safety distance. They are a threshold on one distance map, so any
// radius is served without a rebuild. The planning grid blocks obstacles and alert
// cells; policies never see it (sensors see the real geometry).
//
// Closer is measured from the free cell's centre either to the blocked cells' centres
// (the paper's rule, the default) or to their squares (ClearanceRule::CellFaces), which
// keeps the threshold from every wall face: on cells that are large against the robot
// the centre rule leaves up to half a cell less real clearance than the threshold.

#include <cstddef>
#include <cstdint>

#include "sgrl/distance_map.h"
#include "sgrl/grid.h"

namespace sgrl {

/// What the alert threshold is measured to, from a free cell's centre.
enum class ClearanceRule : std::uint8_t {
  /// The nearest blocked cell's centre (conventions 3; the paper's rule).
  CellCentres = 0,
  /// The nearest point of a blocked cell's square (its faces and corners; cells outside
  /// the map too when the distance map counts them as blocked).
  CellFaces = 1,
};

/// "centres" or "faces".
const char* clearanceRuleName(ClearanceRule rule);

struct AlertSettings {
  double robotRadius = 0.3;     ///< world units, > 0
  double safetyDistance = 0.9;  ///< world units, >= 0
  ClearanceRule clearance = ClearanceRule::CellCentres;
  double threshold() const { return robotRadius + safetyDistance; }
};

/// A free cell whose distance (world units, from its centre to the nearest blocked
/// cell's centre, or square with ClearanceRule::CellFaces) is below
/// settings.threshold() is an alert cell. Distances equal to the threshold (up to
/// rounding of the decimal inputs, relative 1e-9) are not alert. Blocked and
/// out-of-bounds cells are never alert cells.
bool isAlertCell(const DistanceMap& map, int x, int y, const AlertSettings& settings);
/// The planning grid: obstacles plus alert cells blocked; same size, cell size, origin.
Grid planningGrid(const DistanceMap& map, const AlertSettings& settings);
/// Number of alert cells on the map.
std::size_t alertCellCount(const DistanceMap& map, const AlertSettings& settings);
/// Squared cell distances strictly below this value are alert under
/// ClearanceRule::CellCentres (for callers that scan squaredCellDistances() directly).
/// 0 when the threshold is <= 0.
std::int64_t alertSquaredLimit(double threshold, double cellSize);

}  // namespace sgrl
