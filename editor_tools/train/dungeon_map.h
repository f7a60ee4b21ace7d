#pragma once
// Dungeon-like tilemaps (issue 16): rooms joined by corridors, at the scale of a game's
// tiles, for measuring and training NPCs in corridors and doors a few NPC widths across.
//
// One cell is one tile. Everything starts blocked; rooms (rectangles) are carved where
// they keep a wall of at least two tiles from each other and one from the map's edge;
// each room after the first is joined to the nearest room placed before it by an
// L-shaped corridor corridorWidth tiles wide (so every room is reachable and every door
// is as wide as the corridor), and a share of the rooms get a second corridor to a
// random other room, which makes loops. Corridors may cross rooms and each other.
//
// Deterministic: every draw comes from std::mt19937_64(seed) by plain modular
// arithmetic (no std::uniform_int_distribution, whose results differ between standard
// libraries), so a seed gives the same map on every machine.

#include <cstdint>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::tools {

struct DungeonMapSettings {
  int width = 64;                 ///< tiles, 16..4096
  int height = 48;                ///< tiles, 16..4096
  int rooms = 10;                 ///< rooms to place, 2..4096; fewer when the map is full
  int minRoomSide = 4;            ///< tiles, >= 2
  int maxRoomSide = 10;           ///< tiles, >= minRoomSide
  int corridorWidth = 2;          ///< tiles, 1..minRoomSide
  double loopShare = 0.25;        ///< share of rooms given a second corridor, in [0, 1]
  /// Ok, or an error naming the first bad field, its value and the limits.
  Status validate() const;
};

/// A dungeon drawn with std::mt19937_64(seed). Errors: settings out of range, or fewer
/// than two rooms fit.
Result<Grid> dungeonMap(const DungeonMapSettings& settings, std::uint64_t seed);

}  // namespace sgrl::tools
