#pragma once
// PhysicsScene: the Box2D world the robots sense and collide with (paper 3.1, conventions 1, 6).
//
// What it holds (all in one zero-gravity b2World, Box2D 2.4 pointer API):
//   * Map geometry: the blocked cells of a Grid, merged into few axis-aligned boxes
//     (greedy maximal rectangles: grow right, then up; disjoint, exact cover). One
//     static body. staticRects() lists the rectangles.
//   * Map boundary: outside the map is blocked (conventions 2), so four thick static boxes
//     frame the map's world rectangle (thickness: the larger map side, at least 1 unit).
//   * Obstacles: box (with angle), circle, convex polygon; added, teleported and removed
//     at run time. Static bodies: they never move on their own, the scene is never stepped.
//   * Agents: robots registered as circles so that OTHER robots' sensors and collision
//     checks see them. The ray casts and overlap tests take a body to ignore (the robot
//     doing the sensing).
//
// Handles: BodyId is a value handle, slot index + generation (Box2D v3 style). The
// all-zero BodyId is null; a handle whose body was removed is stale, and every call
// detects it (Status error, or "ignores nothing" for the ignore arguments).
//
// Queries:
//   * rayCast / rayDistance: the closest hit along a segment (b2World::RayCast with a
//     callback that clips the fraction). castFan: many rays from one origin (the sensors).
//   * diskOverlap / overlapsDisk: does a disk touch anything (b2World::QueryAABB, then
//     GJK b2Distance per candidate fixture). A free-space index of the scene's own (map
//     clearance per cell, agent circles in buckets, obstacle boxes) first proves, where
//     it can, that nothing is within the radius plus a margin beyond float rounding;
//     there the exact query is skipped. The answers are the same bits either way.
//
// Box2D's polygon skin (b2_polygonRadius = 2 * b2_linearSlop = 0.01 world units): Box2D
// polygon ray casts use the exact polygon (no skin), but b2TestOverlap inflates every
// polygon by the skin. The overlap test here therefore runs b2Distance WITHOUT radii and
// compares the core distance itself: polygons and boxes are exact, circles use their
// true radius. Measured distances are exact up to float rounding (Box2D stores floats:
// about 1e-7 relative to the coordinates, i.e. < 1e-4 on a 512-cell map).
//
// Units: world units (conventions 1; a cell is cellSize units), angles in radians CCW.
// Threading: the const queries may run concurrently from several threads, except that
// diskOverlap's exact path calls Box2D's b2Distance, which bumps unsynchronised global
// counters (b2_gjkCalls): run overlap tests from one thread at a time. add / move /
// remove need exclusive access. Results are deterministic: same scene, same calls,
// same bits.
//
// Example:
//     sgrl::PhysicsScene scene(grid);
//     sgrl::BodyId crate = *scene.addObstacle(sgrl::BoxShape{0.5, 0.25}, {{4.0, 6.0}, 0.3});
//     sgrl::BodyId me = *scene.addAgent(0.3, {2.5, 2.5});
//     double d = scene.rayDistance({2.5, 2.5}, {1.0, 0.0}, 5.0, me);   // 5.0 if nothing hit
//     bool hit = scene.overlapsDisk({2.5, 2.5}, 0.3, me);
//     (void)scene.move(crate, {{4.0, 7.0}, 0.0});
//     (void)scene.remove(crate);                                       // crate is now stale

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/result.h"
#include "sgrl/span.h"

namespace sgrl {

/// Handle of an obstacle or agent body. Zero is null; removed bodies' handles are stale.
struct BodyId {
  std::uint32_t index1 = 0;      ///< slot index + 1; 0 = null
  std::uint32_t generation = 0;  ///< bumped each time the slot is reused
  bool isNull() const { return index1 == 0; }
  explicit operator bool() const { return !isNull(); }
  friend constexpr bool operator==(const BodyId& a, const BodyId& b) {
    return a.index1 == b.index1 && a.generation == b.generation;
  }
  friend constexpr bool operator!=(const BodyId& a, const BodyId& b) { return !(a == b); }
};

/// Position (world units) and rotation (radians CCW) of a body's local frame.
struct Placement {
  Vec2 position{};
  double angle = 0.0;
};

/// Box centred on its placement, rotated by the placement's angle.
struct BoxShape {
  double halfWidth = 0.5;   ///< world units, > 0
  double halfHeight = 0.5;  ///< world units, > 0
};
/// Circle centred on its placement.
struct CircleShape {
  double radius = 0.5;  ///< world units, > 0
};
/// Convex polygon in the local frame of its placement: 3 to 8 vertices, either
/// winding, strictly convex (no three collinear), vertices at least 0.005 apart.
struct PolygonShape {
  std::vector<Vec2> vertices;
};
using ObstacleShape = std::variant<BoxShape, CircleShape, PolygonShape>;

/// What a query touched.
enum class BodyKind : std::uint8_t {
  Map,       ///< the merged blocked cells
  Boundary,  ///< the frame outside the map
  Obstacle,  ///< a run-time obstacle
  Agent,     ///< a registered robot
};

/// A ray's closest hit.
struct RayHit {
  double distance = 0.0;  ///< from the ray's start, world units
  Vec2 point{};           ///< world position of the hit
  Vec2 normal{};          ///< unit surface normal at the hit
  BodyKind kind = BodyKind::Map;
  BodyId body{};  ///< null for Map and Boundary
};

/// What a disk touched (the first overlapping fixture found; Box2D tree order).
struct DiskContact {
  BodyKind kind = BodyKind::Map;
  BodyId body{};  ///< null for Map and Boundary
};

/// How castFan finds candidate shapes (both give bit-identical results).
enum class FanCastMethod : std::uint8_t {
  LocalCandidates,  ///< one QueryAABB for the fan; each ray tests those fixtures nearest
                    ///< first and stops when none left can be nearer than its best hit
                    ///< (more than 256 candidates: falls back to PerRayTree)
  PerRayTree,       ///< one b2World::RayCast per ray (tree walk each time)
};

class PhysicsScene {
 public:
  /// Builds the map geometry and boundary of grid (cell size and origin respected).
  /// An empty grid (0 cells) gives a scene with no geometry and no boundary.
  explicit PhysicsScene(const Grid& grid);
  ~PhysicsScene();
  PhysicsScene(PhysicsScene&&) noexcept;
  PhysicsScene& operator=(PhysicsScene&&) noexcept;
  PhysicsScene(const PhysicsScene&) = delete;
  PhysicsScene& operator=(const PhysicsScene&) = delete;

  // --- map ---------------------------------------------------------------------
  int gridWidth() const { return width_; }
  int gridHeight() const { return height_; }
  double cellSize() const { return cellSize_; }
  /// World rectangle of the map: [min, max].
  Vec2 worldMin() const { return worldMin_; }
  Vec2 worldMax() const { return worldMax_; }
  bool insideMap(Vec2 p) const {
    return p.x >= worldMin_.x && p.y >= worldMin_.y && p.x < worldMax_.x && p.y < worldMax_.y;
  }
  /// The merged rectangles of blocked cells (disjoint; their union = the blocked cells).
  const std::vector<CellRect>& staticRects() const { return staticRects_; }
  /// Box2D fixtures of the map geometry (= staticRects().size()), boundary excluded.
  std::size_t mapFixtureCount() const { return staticRects_.size(); }

  // --- obstacles and agents ------------------------------------------------------
  /// Adds a static obstacle. Errors: non-finite placement, bad shape dimensions,
  /// polygon not convex / wrong vertex count.
  Result<BodyId> addObstacle(const ObstacleShape& shape, Placement placement);
  /// Registers a robot as a circle of radius (world units, > 0) at centre.
  Result<BodyId> addAgent(double radius, Vec2 centre);
  /// Teleports a body. Error on a null / stale handle or a non-finite placement.
  Status move(BodyId body, Placement placement);
  /// Removes a body; its handle (and copies of it) become stale.
  Status remove(BodyId body);
  /// True while body refers to a live obstacle or agent.
  bool contains(BodyId body) const;
  /// Obstacle or Agent; nullopt for a null / stale handle.
  std::optional<BodyKind> kindOf(BodyId body) const;
  /// Current placement; nullopt for a null / stale handle.
  std::optional<Placement> placementOf(BodyId body) const;
  /// Live obstacles plus agents.
  std::size_t bodyCount() const { return liveBodies_; }

  // --- queries (const; see Threading above for which may run concurrently) ------
  /// Closest hit on the segment from -> to, skipping body `ignore` (null or stale:
  /// skips nothing). Shapes containing `from` are not hit (Box2D ray-cast rule).
  std::optional<RayHit> rayCast(Vec2 from, Vec2 to, BodyId ignore = {}) const;
  /// Distance to the closest hit along unit `direction` from `from`, capped at
  /// maxDistance (> 0; returned when nothing is hit). Same rules as rayCast.
  double rayDistance(Vec2 from, Vec2 direction, double maxDistance, BodyId ignore = {}) const;
  /// rayDistance for many unit directions from one origin: distances[i] for
  /// directions[i] (the spans must have equal sizes).
  void castFan(Vec2 from, Span<const Vec2> directions, double maxDistance, BodyId ignore, Span<double> distances,
               FanCastMethod method = FanCastMethod::LocalCandidates) const;
  /// True when the open disk (centre, radius > 0) overlaps map geometry, the boundary,
  /// an obstacle or an agent other than `ignore`. Touching (distance == radius) is not
  /// an overlap.
  bool overlapsDisk(Vec2 centre, double radius, BodyId ignore = {}) const {
    return diskOverlap(centre, radius, ignore).has_value();
  }
  /// As overlapsDisk, and says what was touched.
  std::optional<DiskContact> diskOverlap(Vec2 centre, double radius, BodyId ignore = {}) const;

  /// Shapes in the physics engine's broad phase (every fixture of every body, the map's
  /// boundary boxes included), as the engine itself counts them: for statistics and tests.
  std::size_t broadPhaseShapeCount() const;

 private:
  struct Slot;
  struct Impl;
  const Slot* liveSlot(BodyId body) const;
  Slot* liveSlot(BodyId body);
  Result<BodyId> insertBody(BodyKind kind, const ObstacleShape& shape, Placement placement);

  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
  double cellSize_ = 1.0;
  Vec2 worldMin_{};
  Vec2 worldMax_{};
  std::vector<CellRect> staticRects_;
  std::size_t liveBodies_ = 0;
};

/// Greedy maximal-rectangle cover of the blocked cells (exposed for tests and tools):
/// scanning rows bottom-up and cells left to right, each uncovered blocked cell starts
/// a rectangle grown right as far as possible, then up while the whole row span is
/// blocked and uncovered. Disjoint, exact, deterministic.
std::vector<CellRect> mergeBlockedCells(const Grid& grid);

}  // namespace sgrl
