#pragma once
// Shared pieces of the NavWorld tests: the office asset (baked in-process as `sgrl bake`
// does by default: robot radius 0.3, safety 0.9), small synthetic assets, stepping
// helpers, and an independent geometry of the scene (blocked cells, the outside of the
// map, the obstacles a test added, the agents) computed here from the asset's grid, not
// through the world or its physics scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "../asset/nav_test_support.h"
#include "bake/bake.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "sgrl/robot.h"
#include "test_paths.h"

namespace sgrl::test {

// ------------------------------------------------------------------------ assets

/// The bundled office (samples/office/office.tmj), baked with the `sgrl bake` defaults
/// (robot radius 0.3, safety 0.9, hierarchy graph). Baked once per test program; null
/// (and a failure recorded) if baking fails.
inline std::shared_ptr<const NavAsset> officeAsset() {
  static const std::shared_ptr<const NavAsset> asset = []() -> std::shared_ptr<const NavAsset> {
    tools::BakeOptions options;
    options.mapPath = sourcePath("samples/office/office.tmj");
    Result<tools::BakeOutput> baked = tools::bakeLevel(options);
    if (!baked.ok()) {
      ADD_FAILURE() << "baking the office failed: " << baked.message();
      return nullptr;
    }
    return std::make_shared<const NavAsset>(std::move(baked->asset));
  }();
  return asset;
}

/// An asset of rows (top row first, '@' blocked), the bundled policies, alert 0.3 + 0.9.
inline std::shared_ptr<const NavAsset> assetFromRows(const std::vector<std::string>& rows,
                                                     NavGraphKind kind = NavGraphKind::Simple) {
  Result<NavAsset> built = NavAsset::build(makeInput(gridFromRows(rows), kind, AlertSettings{0.3, 0.9}));
  if (!built.ok()) {
    ADD_FAILURE() << "building the synthetic asset failed: " << built.message();
    return nullptr;
  }
  return std::make_shared<const NavAsset>(std::move(*built));
}

/// side x side cells, walls on the border only.
inline std::vector<std::string> openRoomRows(int side) {
  std::vector<std::string> rows(static_cast<std::size_t>(side), std::string(static_cast<std::size_t>(side), '.'));
  for (int i = 0; i < side; ++i) {
    rows.front()[static_cast<std::size_t>(i)] = '@';
    rows.back()[static_cast<std::size_t>(i)] = '@';
    rows[static_cast<std::size_t>(i)].front() = '@';
    rows[static_cast<std::size_t>(i)].back() = '@';
  }
  return rows;
}

/// Two 9 x 8 rooms side by side, separated by a solid wall (column 10): not connected.
inline std::vector<std::string> twoRoomsRows() {
  return {
      "@@@@@@@@@@@@@@@@@@@@@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@.........@.........@",  //
      "@@@@@@@@@@@@@@@@@@@@@",  //
  };
}

/// Declares `NavWorld& name` made by NavWorld::create(args...), or fails the test.
#define SGRL_MAKE_WORLD(name, ...)                                                     \
  ::sgrl::Result<::sgrl::NavWorld> name##Made = ::sgrl::NavWorld::create(__VA_ARGS__); \
  ASSERT_TRUE(name##Made.ok()) << name##Made.message();                                \
  ::sgrl::NavWorld& name = *name##Made

inline AgentDef agentAt(double x, double y, double theta = 0.0, std::uint64_t userData = 0) {
  AgentDef def;
  def.pose = {x, y, theta};
  def.userData = userData;
  return def;
}

// ------------------------------------------------------------------------ small helpers

inline bool sameBits(const RobotPose& a, const RobotPose& b) {
  return std::memcmp(&a.x, &b.x, sizeof a.x) == 0 && std::memcmp(&a.y, &b.y, sizeof a.y) == 0 &&
         std::memcmp(&a.theta, &b.theta, sizeof a.theta) == 0;
}

inline std::string str(const RobotPose& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return out.str();
}

inline std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

inline bool contains(const std::string& text, const std::string& needle) {
  return lower(text).find(lower(needle)) != std::string::npos;
}

/// FNV-1a over raw bytes.
struct Hash64 {
  std::uint64_t value = 1469598103934665603ULL;
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      value ^= p[i];
      value *= 1099511628211ULL;
    }
  }
  void add(double v) { bytes(&v, sizeof v); }
  void add(std::uint64_t v) { bytes(&v, sizeof v); }
  void add(const RobotPose& p) {
    add(p.x);
    add(p.y);
    add(p.theta);
  }
};

inline double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline Vec2 at(const RobotPose& p) { return {p.x, p.y}; }

/// The state of an agent, failing the test (and returning a default) if it is stale.
inline AgentState stateOf(const NavWorld& world, AgentId id) {
  Result<AgentState> s = world.agent(id);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.message());
  return s.ok() ? *s : AgentState{};
}

/// One step of exactly one fixed step (the frame equals the fixed step).
inline NavStepInfo stepOnce(NavWorld& world) {
  Result<NavStepInfo> info = world.step(world.def().fixedStepSeconds);
  EXPECT_TRUE(info.ok()) << (info.ok() ? "" : info.message());
  if (!info.ok()) return {};
  EXPECT_EQ(info->fixedSteps, 1);
  return *info;
}

inline std::vector<NavEvent> copyEvents(const NavWorld& world) {
  const Span<const NavEvent> events = world.events();
  return std::vector<NavEvent>(events.begin(), events.end());
}

inline std::vector<AgentId> copyMoved(const NavWorld& world) {
  const Span<const AgentId> moved = world.movedAgents();
  return std::vector<AgentId>(moved.begin(), moved.end());
}

// ------------------------------------------------------------------------ geometry

/// An obstacle as the test placed it (boxes and circles only).
struct PlacedObstacle {
  ObstacleShape shape;
  Placement placement;
};

/// Distance from p to the closed box (0 inside).
inline double distanceToBox(Vec2 p, const BoxShape& box, const Placement& placement) {
  const double c = std::cos(placement.angle), s = std::sin(placement.angle);
  const double dx = p.x - placement.position.x, dy = p.y - placement.position.y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return std::hypot(std::max(std::abs(lx) - box.halfWidth, 0.0), std::max(std::abs(ly) - box.halfHeight, 0.0));
}

/// Distance from p to the obstacle's shape (0 inside).
inline double distanceToObstacle(Vec2 p, const PlacedObstacle& o) {
  if (const auto* box = std::get_if<BoxShape>(&o.shape)) return distanceToBox(p, *box, o.placement);
  if (const auto* circle = std::get_if<CircleShape>(&o.shape))
    return std::max(dist(p, o.placement.position) - circle->radius, 0.0);
  ADD_FAILURE() << "the test geometry knows boxes and circles only";
  return 0.0;
}

/// Distance from p to the nearest blocked cell square of grid within `reach` (world
/// units; larger values are reported as reach).
inline double distanceToBlockedCells(const Grid& grid, Vec2 p, double reach) {
  const double s = grid.cellSize();
  const Vec2 o = grid.origin();
  const int x0 = static_cast<int>(std::floor((p.x - reach - o.x) / s)) - 1;
  const int x1 = static_cast<int>(std::floor((p.x + reach - o.x) / s)) + 1;
  const int y0 = static_cast<int>(std::floor((p.y - reach - o.y) / s)) - 1;
  const int y1 = static_cast<int>(std::floor((p.y + reach - o.y) / s)) + 1;
  double best = reach;
  for (int y = std::max(y0, 0); y <= std::min(y1, grid.height() - 1); ++y)
    for (int x = std::max(x0, 0); x <= std::min(x1, grid.width() - 1); ++x) {
      if (!grid.blocked(x, y)) continue;
      const double minX = o.x + x * s, minY = o.y + y * s;
      const double ex = std::max({minX - p.x, 0.0, p.x - (minX + s)});
      const double ey = std::max({minY - p.y, 0.0, p.y - (minY + s)});
      best = std::min(best, std::hypot(ex, ey));
    }
  return best;
}

/// Distance from p to the outside of the map (0 outside).
inline double distanceToOutside(const Grid& grid, Vec2 p) {
  const Vec2 lo = grid.origin();
  const Vec2 hi{lo.x + grid.worldSize().x, lo.y + grid.worldSize().y};
  return std::max(0.0, std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y}));
}

/// Box2D keeps positions and shapes as floats (about 1e-7 relative: < 1e-5 on this 50-unit
/// map) and its GJK distance adds rounding of the same order; physics_scene.h bounds the
/// error of the overlap test by 1e-4 on a 512-cell map. A pose the scene judged free may
/// therefore be up to ~1e-4 inside by exact geometry, never 1e-3.
inline constexpr double kGeometrySlack = 1e-3;

/// What, by the test's own geometry, the disk (centre, radius) overlaps (by more than
/// slack; a negative slack asks "within |slack| of overlapping").
inline std::vector<BodyKind> overlapsByGeometry(const Grid& grid, const std::vector<PlacedObstacle>& obstacles,
                                                const std::vector<Vec2>& otherAgents, double otherRadius, Vec2 centre,
                                                double radius, double slack) {
  std::vector<BodyKind> hits;
  if (distanceToBlockedCells(grid, centre, radius + 2.0) < radius - slack) hits.push_back(BodyKind::Map);
  if (distanceToOutside(grid, centre) < radius - slack) hits.push_back(BodyKind::Boundary);
  for (const PlacedObstacle& o : obstacles)
    if (distanceToObstacle(centre, o) < radius - slack) {
      hits.push_back(BodyKind::Obstacle);
      break;
    }
  for (Vec2 other : otherAgents)
    if (dist(centre, other) < radius + otherRadius - slack) {
      hits.push_back(BodyKind::Agent);
      break;
    }
  return hits;
}

inline const char* kindName(BodyKind kind) {
  switch (kind) {
    case BodyKind::Map: return "map";
    case BodyKind::Boundary: return "boundary";
    case BodyKind::Obstacle: return "obstacle";
    case BodyKind::Agent: return "agent";
  }
  return "(not a BodyKind)";
}

/// Every pair of agents at least r_i + r_j apart and every agent clear of the map, the
/// outside and the obstacles, by the test's geometry (up to kGeometrySlack). Empty when
/// all is well, else a description of the first violations.
inline std::string overlapViolations(const Grid& grid, const std::vector<PlacedObstacle>& obstacles,
                                     const std::vector<RobotPose>& poses, double radius) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Vec2 c = at(poses[i]);
    const double toMap = distanceToBlockedCells(grid, c, radius + 2.0);
    if (toMap < radius - kGeometrySlack)
      out << "agent " << i << " at " << str(poses[i]) << " is " << toMap << " from a blocked cell (radius " << radius
          << "); ";
    const double toOutside = distanceToOutside(grid, c);
    if (toOutside < radius - kGeometrySlack)
      out << "agent " << i << " at " << str(poses[i]) << " is " << toOutside << " from the map edge; ";
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const double d = distanceToObstacle(c, obstacles[k]);
      if (d < radius - kGeometrySlack)
        out << "agent " << i << " at " << str(poses[i]) << " is " << d << " from obstacle " << k << "; ";
    }
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      const double d = dist(c, at(poses[j]));
      if (d < 2 * radius - kGeometrySlack)
        out << "agents " << i << " and " << j << " are " << d << " apart (< " << 2 * radius << "); ";
    }
  }
  return out.str();
}

/// Whether segment a-b meets the closed square [x0, x1] x [y0, y1] (Liang-Barsky).
inline bool segmentMeetsSquare(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {x0 - a.x, y0 - a.y};
  const double hi[2] = {x1 - a.x, y1 - a.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (lo[axis] > 0.0 || hi[axis] < 0.0) return false;
      continue;
    }
    double enter = lo[axis] / d[axis], leave = hi[axis] / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

/// Every cell whose closed square the segment meets is inside the grid and free.
inline bool clearByBruteForce(const Grid& grid, Vec2 a, Vec2 b) {
  const double s = grid.cellSize();
  const Vec2 o = grid.origin();
  const Vec2 size = grid.worldSize();
  if (std::min(a.x, b.x) < o.x || std::max(a.x, b.x) > o.x + size.x || std::min(a.y, b.y) < o.y ||
      std::max(a.y, b.y) > o.y + size.y)
    return false;
  const int xlo = static_cast<int>(std::floor((std::min(a.x, b.x) - o.x) / s)) - 1;
  const int xhi = static_cast<int>(std::floor((std::max(a.x, b.x) - o.x) / s)) + 1;
  const int ylo = static_cast<int>(std::floor((std::min(a.y, b.y) - o.y) / s)) - 1;
  const int yhi = static_cast<int>(std::floor((std::max(a.y, b.y) - o.y) / s)) + 1;
  for (int y = ylo; y <= yhi; ++y)
    for (int x = xlo; x <= xhi; ++x)
      if (grid.blocked(x, y) &&
          segmentMeetsSquare(a, b, o.x + x * s, o.y + y * s, o.x + (x + 1) * s, o.y + (y + 1) * s))
        return false;
  return true;
}

/// The subgoal sequence's length from pos: straight to subgoals[index], then along them.
inline double remainingAlong(Vec2 pos, const std::vector<Vec2>& subgoals, std::size_t index) {
  if (index >= subgoals.size()) return 0.0;
  double length = dist(pos, subgoals[index]);
  for (std::size_t i = index + 1; i < subgoals.size(); ++i) length += dist(subgoals[i - 1], subgoals[i]);
  return length;
}

}  // namespace sgrl::test
