#pragma once
// Training maps with random obstacle cells (paper 4.2.2, conventions 8.6): cells are
// drawn one at a time, uniformly over the whole map, and blocked until the blocked
// ratio is met. Cells outside the map are blocked (Grid), so the map boundary is a
// wall for the sampler as well.

#include <cstdint>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::tools {

struct RandomMapSettings {
  int width = 50;               ///< cells, 1..4096
  int height = 50;              ///< cells, 1..4096
  double obstacleRatio = 0.05;  ///< blocked cells / all cells, in [0, 1)
};

/// Number of cells a map of `cellCount` cells blocks at `ratio`: round(ratio * cellCount)
/// (125 for 50 x 50 at 5 %).
std::size_t randomObstacleTarget(std::size_t cellCount, double ratio);

/// An all-free map in which randomObstacleTarget() cells are blocked, drawn one at a time
/// with std::mt19937_64(seed) (a cell drawn twice is drawn again). Same seed, same map.
/// Errors: sizes or ratio out of range.
Result<Grid> randomObstacleMap(const RandomMapSettings& settings, std::uint64_t seed);

}  // namespace sgrl::tools
