#pragma once
// A conservative "surely free" test in front of PhysicsScene's exact disk-overlap query.
// Private to the physics module.
//
// The exact query (Box2D QueryAABB, then GJK per fixture) is the cost of every agent move
// in a crowd. Most moves are in open ground, far from everything; this index proves that
// cheaply, from its own copy of the geometry in doubles:
//   * the map: per cell, a lower bound of the distance from any point of the cell to a
//     blocked cell or the outside of the map (0, 1, sqrt 2 or 2 cells: the blocked cells
//     within two cells, square to square);
//   * agents: their circles in a uniform bucket grid (by centre);
//   * obstacles: their bounding boxes, in a list (beyond kMaxListedObstacles the index
//     answers "not sure" everywhere).
// surelyFree(centre, radius) is true only when every one of those is farther than the
// radius plus a margin that exceeds Box2D's float rounding, so that the exact query
// would have found nothing either. Otherwise PhysicsScene runs the exact query as
// before. The answers of diskOverlap are therefore unchanged, bit for bit (including
// which fixture it reports: the index only ever skips queries that find none).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sgrl/grid.h"

namespace sgrl::physics {

/// An axis-aligned box, world units.
struct Bounds {
  Vec2 min{};
  Vec2 max{};
};

class FreeSpaceIndex {
 public:
  /// Obstacles beyond this many make surelyFree answer false (a linear scan would cost
  /// more than it saves).
  static constexpr std::size_t kMaxListedObstacles = 64;

  FreeSpaceIndex() = default;
  explicit FreeSpaceIndex(const Grid& grid);

  /// Body slot `slot` is an agent circle (centre and radius as Box2D stores them).
  void placeAgent(std::uint32_t slot, Vec2 centre, double radius);
  /// Body slot `slot` is an obstacle inside bounds (conservative: may be larger).
  void placeObstacle(std::uint32_t slot, Bounds bounds);
  /// Forgets body slot `slot` (an agent or an obstacle; nothing if unknown).
  void remove(std::uint32_t slot);

  /// True only if the open disk overlaps no map cell, no outside, and no listed agent or
  /// obstacle other than body slot ignoreSlot (-1: none), with margin to spare.
  bool surelyFree(Vec2 centre, double radius, std::int64_t ignoreSlot) const;

 private:
  struct Entry {
    enum class Kind : std::uint8_t { None, Agent, Obstacle } kind = Kind::None;
    Vec2 centre{};                      // agent
    double radius = 0.0;                // agent
    std::int32_t bucket = -1;           // agent
    std::int32_t prev = -1, next = -1;  // agent: neighbours in its bucket's list
    std::uint32_t listIndex = 0;        // obstacle: index in obstacles_
  };
  struct ListedObstacle {
    std::uint32_t slot;
    Bounds bounds;
  };

  Entry& entry(std::uint32_t slot);
  void unlinkAgent(std::uint32_t slot);
  int bucketX(double x) const;
  int bucketY(double y) const;
  double cellClearance(Vec2 p) const;

  // Map.
  int width_ = 0, height_ = 0;
  double cellSize_ = 1.0;
  Vec2 origin_{};
  std::vector<std::uint8_t> clearanceCode_;  ///< per cell: 0, 1, 2 or 3 -> 0, 1, sqrt 2, 2 cells
  // Agents.
  double bucketSide_ = 1.0;
  int bucketsX_ = 0, bucketsY_ = 0;
  std::vector<std::int32_t> bucketHead_;  ///< first slot of each bucket's list, -1 if empty
  double maxAgentRadius_ = 0.0;           ///< of every agent placed so far
  // Obstacles and per-slot data.
  std::vector<ListedObstacle> obstacles_;
  std::vector<Entry> entries_;  ///< by body slot
};

}  // namespace sgrl::physics
