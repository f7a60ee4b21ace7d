// The free-space index in front of diskOverlap (physics/free_space_index.h) only ever
// skips exact queries that would find nothing: after many moves, removals and re-adds
// of agents and obstacles (agents jumping across its buckets), every disk's answer still
// matches the independent geometry of the oracle wherever the margin exceeds the slack.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry_oracle.h"
#include "sgrl/physics_scene.h"
#include "test_maps.h"

namespace sgrl {
namespace {

// Box2D stores floats: answers are exact up to ~1e-4 on these coordinates.
constexpr double kSlack = 2e-3;

struct LiveAgent {
  BodyId body;
  test::Circle circle;
};

/// Distance from p to the blocked cells and the outside of grid (0 inside either).
double distanceToMap(const Grid& grid, Vec2 p) {
  const Vec2 lo = grid.origin();
  const Vec2 hi{lo.x + grid.worldSize().x, lo.y + grid.worldSize().y};
  double best = std::max(0.0, std::min({p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y}));
  const double s = grid.cellSize();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.blocked(x, y)) continue;
      const double minX = lo.x + x * s, minY = lo.y + y * s;
      const double dx = std::max({minX - p.x, 0.0, p.x - (minX + s)});
      const double dy = std::max({minY - p.y, 0.0, p.y - (minY + s)});
      best = std::min(best, std::hypot(dx, dy));
    }
  return best;
}

void checkScene(const Grid& grid, Vec2 origin, double unit, std::uint64_t seed) {
  PhysicsScene scene(grid);
  std::mt19937_64 rng(seed);
  const Vec2 size = grid.worldSize();
  std::uniform_real_distribution<double> px(origin.x, origin.x + size.x), py(origin.y, origin.y + size.y);
  std::uniform_real_distribution<double> radius(0.15 * unit, 0.45 * unit), unitDist(0.0, 1.0);
  std::vector<LiveAgent> agents;
  const auto addAgent = [&] {
    const test::Circle c{{px(rng), py(rng)}, radius(rng)};
    agents.push_back({*scene.addAgent(c.radius, c.centre), c});
  };
  for (int i = 0; i < 80; ++i) addAgent();
  // One obstacle of each kind, moved now and then.
  test::OrientedBox box{{px(rng), py(rng)}, 0.6 * unit, 0.3 * unit, 0.5};
  test::Circle disk{{px(rng), py(rng)}, 0.5 * unit};
  const BodyId boxBody = *scene.addObstacle(BoxShape{box.halfWidth, box.halfHeight}, {box.centre, box.angle});
  BodyId diskBody = *scene.addObstacle(CircleShape{disk.radius}, {disk.centre, 0.0});
  bool diskAlive = true;

  int overlapsSeen = 0, freeSeen = 0;
  for (int round = 0; round < 40; ++round) {
    // Moves: most agents a small step (often staying in their bucket), some a jump.
    for (LiveAgent& a : agents) {
      const bool jump = unitDist(rng) < 0.2;
      a.circle.centre = jump ? Vec2{px(rng), py(rng)}
                             : Vec2{a.circle.centre.x + (unitDist(rng) - 0.5) * unit,
                                    a.circle.centre.y + (unitDist(rng) - 0.5) * unit};
      ASSERT_TRUE(scene.move(a.body, {a.circle.centre, 0.0}).ok());
    }
    // Remove and re-add a few (slots are reused).
    for (int k = 0; k < 5; ++k) {
      const std::size_t i = static_cast<std::size_t>(rng() % agents.size());
      ASSERT_TRUE(scene.remove(agents[i].body).ok());
      agents.erase(agents.begin() + static_cast<std::ptrdiff_t>(i));
      addAgent();
    }
    box.centre = {px(rng), py(rng)};
    box.angle += 0.3;
    ASSERT_TRUE(scene.move(boxBody, {box.centre, box.angle}).ok());
    if (round % 10 == 9) {
      if (diskAlive) {
        ASSERT_TRUE(scene.remove(diskBody).ok());
      } else {
        disk.centre = {px(rng), py(rng)};
        diskBody = *scene.addObstacle(CircleShape{disk.radius}, {disk.centre, 0.0});
      }
      diskAlive = !diskAlive;
    }
    // Disks near agents (the index's buckets) and anywhere.
    for (int q = 0; q < 300; ++q) {
      const LiveAgent& near = agents[static_cast<std::size_t>(rng() % agents.size())];
      const double r = radius(rng);
      const Vec2 c = q % 2 == 0 ? Vec2{near.circle.centre.x + (unitDist(rng) - 0.5) * 2.0 * unit,
                                       near.circle.centre.y + (unitDist(rng) - 0.5) * 2.0 * unit}
                                : Vec2{px(rng), py(rng)};
      const bool ignoreNear = q % 3 == 0;
      double d = std::min(distanceToMap(grid, c), test::pointBoxDistance(c, box));
      if (diskAlive) d = std::min(d, std::max(0.0, std::hypot(c.x - disk.centre.x, c.y - disk.centre.y) - disk.radius));
      for (const LiveAgent& a : agents) {
        if (ignoreNear && a.body == near.body) continue;
        d = std::min(d, std::max(0.0, std::hypot(c.x - a.circle.centre.x, c.y - a.circle.centre.y) - a.circle.radius));
      }
      const bool overlaps = scene.overlapsDisk(c, r, ignoreNear ? near.body : BodyId{});
      if (d < r - kSlack * unit) {
        ASSERT_TRUE(overlaps) << "round " << round << ": disk (" << c.x << ", " << c.y << ") r " << r << " is " << d
                              << " from something";
        ++overlapsSeen;
      } else if (d > r + kSlack * unit) {
        ASSERT_FALSE(overlaps) << "round " << round << ": disk (" << c.x << ", " << c.y << ") r " << r << " is " << d
                               << " from everything";
        ++freeSeen;
      }
    }
  }
  EXPECT_GT(overlapsSeen, 1000);
  EXPECT_GT(freeSeen, 1000);
}

TEST(FreeSpaceIndex, DiskAnswersMatchTheGeometryAfterManyMovesNearTheOrigin) {
  checkScene(test::randomGrid(30, 24, 0.12, 5), {0.0, 0.0}, 1.0, 1);
}

TEST(FreeSpaceIndex, DiskAnswersMatchTheGeometryFarFromTheOriginWithSmallCells) {
  // Large coordinates (the index's margin grows with them) and cells of 0.25 units.
  const Vec2 origin{-3000.0, 1500.0};
  checkScene(test::randomGrid(40, 40, 0.1, 6, 0.25, origin), origin, 0.5, 2);
}

}  // namespace
}  // namespace sgrl
