#pragma once
// Boxes dropped on a planned subgoal sequence after planning (paper Figure 7, SPEC.md
// section 9, docs/conventions.md section 9.3): obstacles the plan did not know about,
// placed so that a robot that avoids them can pass and one that follows the plan cannot.
//
// A candidate is an axis-aligned box centred on a point of a long subgoal segment (one
// that holds the box clear of its ends, and at least minSegment long), its footprint at
// least endClearance from the segment's ends (so it covers no subgoal) and from the start
// and the goal. It is kept only where the obstacle grid leaves a passage beside it, on at
// least one side across the segment, passageWidth wide and as long as the box, free of
// blocked cells and of the boxes dropped before it; boxes also keep passageWidth apart.
// Candidates are tried in a seeded order (std::mt19937_64 with an explicit Fisher-Yates
// shuffle, the same on every standard library) until `count` are placed; where fewer
// fit, fewer are placed.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "sgrl/grid.h"

namespace sgrl::tools {

struct ObstacleDropSettings {
  int count = 0;            ///< boxes wanted, >= 0
  double halfWidth = 1.0;   ///< box half extent along x, world units, > 0 (a 2 x 2 box by default)
  double halfHeight = 1.0;  ///< box half extent along y, world units, > 0
  /// Only segments at least this long get a box, world units, >= 0. A segment must also hold
  /// the box with endClearance at both ends, which is the only limit at the default 0.
  double minSegment = 0.0;
  double passageWidth = 1.2;  ///< free width beside the box, world units, > 0 (two diameters of a 0.3 robot)
  /// Gap from the box to the segment's ends (the subgoals), the start and the goal, world
  /// units, >= 0; at the default subgoal tolerance (1.5) every subgoal stays reachable.
  double endClearance = 1.5;
  double candidateStep = 0.5;  ///< spacing of candidate centres along a segment, world units, > 0
  std::uint64_t seed = 0;      ///< the candidates' order
};

struct DroppedBox {
  Vec2 centre{};
  double halfWidth = 1.0;
  double halfHeight = 1.0;
  std::size_t segment = 0;  ///< index i of the segment plan[i] -> plan[i + 1] it lies on
};

/// Segments plan[i] -> plan[i + 1] at least minSegment long (Euclidean), by index i.
std::vector<std::size_t> longSegments(const std::vector<Vec2>& plan, double minSegment);

/// True when obstacles leaves a free strip passageWidth wide beside box on at least one
/// side across the direction of segment a -> b, and the strip overlaps none of others.
bool passageBeside(const Grid& obstacles, const DroppedBox& box, Vec2 a, Vec2 b, double passageWidth,
                   const std::vector<DroppedBox>& others);

/// Drops up to settings.count boxes on plan (world points: the start, then the subgoals,
/// the goal last) over the blocked cells of obstacles. place(box) adds a box to the scene
/// and says whether it was taken (a scene may refuse, e.g. a box on an agent); refused
/// candidates are skipped. Returns the boxes placed, in the order placed.
std::vector<DroppedBox> dropBoxesOnPlan(const Grid& obstacles, const std::vector<Vec2>& plan,
                                        const ObstacleDropSettings& settings,
                                        const std::function<bool(const DroppedBox&)>& place);

}  // namespace sgrl::tools
