#pragma once
// Seeded start-goal pairs for `sgrl run --pairs` and `--agents`: cell centres of the
// largest connected component of a planning grid (conventions 2 moves: 8-connected, no
// corner cutting), so that every start and goal is plannable and a path joins them.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "sgrl/distance_map.h"
#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// The free cells of the largest 8-connected component of planning, in row-major order
/// (ties: the component met first in row-major order).
std::vector<Cell> largestComponent(const Grid& planning);

/// The cells of component where a disk of radius (world units) at the cell centre clears
/// every blocked cell of the level: the exact centre distance to the nearest blocked cell
/// centre is at least radius + half a cell diagonal. In the paper's regime every free
/// planning cell passes; on fine grids with a small safety distance the alert edge does
/// not (NavWorld would refuse an agent there).
std::vector<Cell> cellsThatFit(const std::vector<Cell>& component, const DistanceMap& distances, double radius);

/// The obstacle seed of route i of a run of seeded routes: distinct per route, fixed by seed.
inline std::uint64_t routeSeed(std::uint64_t seed, std::size_t route) {
  return seed ^ (0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(route) + 1));
}

struct RoutePair {
  Vec2 from{};
  Vec2 to{};
};

/// Draws pairs from one component, one after the other on rng: a start uniform over the
/// component, then a goal uniform over its cells at least minLength (world units,
/// straight line) from the start; a start with no such goal is drawn again.
class RoutePairDraws {
 public:
  RoutePairDraws(const Grid& planning, std::vector<Cell> component, double minLength, std::uint64_t seed);
  /// The next pair. Error (naming --min-length) when 100 starts in a row had no goal far
  /// enough, or the component is empty.
  Result<RoutePair> next();
  /// Straight-line extent of the component's bounding box, world units (an upper bound
  /// on any pair's length).
  double span() const { return span_; }

 private:
  const Grid& planning_;
  std::vector<Cell> component_;
  double minLength_;
  double span_ = 0.0;
  std::mt19937_64 rng_;
};

}  // namespace sgrl::cli
