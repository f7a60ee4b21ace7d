// Run-time obstacles and agents: handles, add / move / remove, validation, and exact
// geometry against the independent oracle (including Box2D's polygon skin).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry_oracle.h"
#include "sgrl/physics_scene.h"

namespace sgrl {
namespace {

constexpr double kPi = 3.14159265358979323846;

PhysicsScene openScene() { return PhysicsScene(Grid(40, 40)); }

TEST(Obstacles, HandlesAreNullStaleOrLive) {
  PhysicsScene scene = openScene();
  EXPECT_TRUE(BodyId{}.isNull());
  EXPECT_FALSE(scene.contains(BodyId{}));
  EXPECT_FALSE(scene.remove(BodyId{}).ok());
  EXPECT_FALSE(scene.move(BodyId{}, {}).ok());

  const BodyId a = *scene.addObstacle(BoxShape{1.0, 0.5}, {{10.0, 10.0}, 0.0});
  const BodyId b = *scene.addObstacle(CircleShape{0.5}, {{20.0, 10.0}, 0.0});
  EXPECT_FALSE(a.isNull());
  EXPECT_NE(a, b);
  EXPECT_EQ(scene.bodyCount(), 2u);
  EXPECT_EQ(scene.kindOf(a), BodyKind::Obstacle);

  ASSERT_TRUE(scene.remove(a).ok());
  EXPECT_FALSE(scene.contains(a));
  EXPECT_FALSE(scene.kindOf(a).has_value());
  EXPECT_FALSE(scene.placementOf(a).has_value());
  const Status again = scene.remove(a);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.message().find("stale"), std::string::npos) << again.message();
  EXPECT_FALSE(scene.move(a, {{1.0, 1.0}, 0.0}).ok());

  // The freed slot is reused with a new generation: the old handle stays stale.
  const BodyId c = *scene.addAgent(0.3, {5.0, 5.0});
  EXPECT_EQ(c.index1, a.index1);
  EXPECT_NE(c.generation, a.generation);
  EXPECT_FALSE(scene.contains(a));
  EXPECT_TRUE(scene.contains(c));
  EXPECT_EQ(scene.kindOf(c), BodyKind::Agent);
  EXPECT_FALSE(scene.remove(a).ok());
  EXPECT_TRUE(scene.contains(c));  // removing through the stale handle did not touch c
  EXPECT_EQ(scene.bodyCount(), 2u);
  EXPECT_FALSE(scene.contains(BodyId{99, 1}));
}

TEST(Obstacles, BadShapesAndPlacementsAreRejectedWithAMessage) {
  PhysicsScene scene = openScene();
  auto rejects = [&](const ObstacleShape& shape, Placement placement, const char* words) {
    const Result<BodyId> r = scene.addObstacle(shape, placement);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.message().find(words), std::string::npos) << r.message();
  };
  rejects(BoxShape{0.0, 1.0}, {}, "halfWidth");
  rejects(CircleShape{-1.0}, {}, "radius");
  rejects(CircleShape{1.0}, {{NAN, 0.0}, 0.0}, "finite");
  rejects(PolygonShape{{{0, 0}, {1, 0}}}, {}, "vertices");
  rejects(PolygonShape{{{0, 0}, {1, 0}, {2, 0}, {1, 1}}}, {}, "convex");            // collinear
  rejects(PolygonShape{{{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}}, {}, "convex");  // reflex vertex
  rejects(PolygonShape{{{0, 0}, {1, 0}, {1, 0.001}, {0, 1}}}, {}, "closer");
  std::vector<Vec2> nine;
  for (int i = 0; i < 9; ++i) nine.push_back({std::cos(i * 2 * kPi / 9), std::sin(i * 2 * kPi / 9)});
  rejects(PolygonShape{nine}, {}, "vertices");
  EXPECT_FALSE(scene.addAgent(0.0, {1.0, 1.0}).ok());
  EXPECT_EQ(scene.bodyCount(), 0u);
  // Clockwise convex polygons are fine (Box2D reorders them).
  EXPECT_TRUE(scene.addObstacle(PolygonShape{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}, {{5, 5}, 0}).ok());
}

TEST(Obstacles, RaysSeeAddedMovedAndRemovedObstaclesAtExactDistances) {
  PhysicsScene scene = openScene();
  const test::OrientedBox box{{15.0, 20.0}, 1.5, 0.5, 0.4};
  const BodyId id = *scene.addObstacle(BoxShape{box.halfWidth, box.halfHeight}, {box.centre, box.angle});
  const Vec2 from{10.0, 20.2};
  const Vec2 east{1.0, 0.0};
  EXPECT_NEAR(scene.rayDistance(from, east, 10.0), test::rayBox(from, east, box), 1e-5);
  const auto hit = scene.rayCast(from, {20.0, 20.2});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, BodyKind::Obstacle);
  EXPECT_EQ(hit->body, id);

  const test::OrientedBox moved{{15.0, 25.0}, 1.5, 0.5, -0.3};
  ASSERT_TRUE(scene.move(id, {moved.centre, moved.angle}).ok());
  EXPECT_DOUBLE_EQ(scene.rayDistance(from, east, 10.0), 10.0);  // gone from the old place
  const Vec2 from2{10.0, 25.1};
  EXPECT_NEAR(scene.rayDistance(from2, east, 10.0), test::rayBox(from2, east, moved), 1e-5);
  EXPECT_NEAR(scene.placementOf(id)->angle, -0.3, 1e-6);

  ASSERT_TRUE(scene.remove(id).ok());
  EXPECT_DOUBLE_EQ(scene.rayDistance(from2, east, 10.0), 10.0);
}

TEST(Obstacles, ATurnByMoveEqualsAddingAtThatAngleBitForBit) {
  // Rotations are applied to the fixture's vertices (Box2D bodies stay at angle 0, so its
  // CPU-dependent sinf/cosf never run); a turn rebuilds them.
  const PolygonShape triangle{{{-1.0, -0.5}, {1.2, -0.4}, {0.1, 1.3}}};
  for (const ObstacleShape& shape : {ObstacleShape{BoxShape{1.5, 0.4}}, ObstacleShape{triangle}}) {
    PhysicsScene turned = openScene(), placed = openScene();
    const BodyId a = *turned.addObstacle(shape, {{20.0, 20.0}, 0.0});
    ASSERT_TRUE(turned.move(a, {{20.0, 20.0}, 0.7}).ok());
    (void)*placed.addObstacle(shape, {{20.0, 20.0}, 0.7});
    EXPECT_EQ(turned.placementOf(a)->angle, 0.7);
    for (int i = 0; i < 64; ++i) {
      const double heading = 2.0 * kPi * i / 64.0;
      const Vec2 from{20.0 + 6.0 * std::cos(heading), 20.0 + 6.0 * std::sin(heading)};
      const Vec2 towards{-std::cos(heading + 0.05), -std::sin(heading + 0.05)};
      const double t = turned.rayDistance(from, towards, 12.0), p = placed.rayDistance(from, towards, 12.0);
      EXPECT_EQ(t, p) << "ray " << i;
      EXPECT_LT(t, 12.0) << "ray " << i << " misses the obstacle";
    }
  }
}

TEST(Obstacles, ManyTeleportsKeepQueriesRight) {
  PhysicsScene scene = openScene();
  const BodyId id = *scene.addObstacle(CircleShape{0.5}, {{5.0, 5.0}, 0.0});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(2.0, 38.0);
  for (int i = 0; i < 2000; ++i) {  // crosses the broad-phase flush threshold many times
    const Vec2 c{coord(rng), coord(rng)};
    ASSERT_TRUE(scene.move(id, {c, 0.0}).ok());
    ASSERT_TRUE(scene.overlapsDisk({c.x + 0.79, c.y}, 0.3));
    ASSERT_FALSE(scene.overlapsDisk({c.x + 0.81, c.y}, 0.3));
  }
}

TEST(Obstacles, OverlapIgnoresBox2DsPolygonSkin) {
  // b2TestOverlap inflates polygons by b2_polygonRadius (0.01); the scene must not.
  PhysicsScene scene = openScene();
  (void)scene.addObstacle(BoxShape{1.0, 1.0}, {{10.0, 10.0}, 0.0});  // face at x = 11
  const double r = 0.3;
  EXPECT_FALSE(scene.overlapsDisk({11.0 + r + 0.002, 10.0}, r));
  EXPECT_TRUE(scene.overlapsDisk({11.0 + r - 0.002, 10.0}, r));
  // Near the corner (11, 11) the distance is Euclidean.
  const double diag = (r + 0.002) / std::sqrt(2.0);
  EXPECT_FALSE(scene.overlapsDisk({11.0 + diag, 11.0 + diag}, r));
  const double diagIn = (r - 0.002) / std::sqrt(2.0);
  EXPECT_TRUE(scene.overlapsDisk({11.0 + diagIn, 11.0 + diagIn}, r));
  // Map cells carry the same skin in Box2D: blocked cell (20, 20) has its face at x = 21.
  Grid grid(40, 40);
  grid.setBlocked(20, 20);
  const PhysicsScene cells(grid);
  EXPECT_FALSE(cells.overlapsDisk({21.0 + r + 0.002, 20.5}, r));
  EXPECT_TRUE(cells.overlapsDisk({21.0 + r - 0.002, 20.5}, r));
}

TEST(Obstacles, DiskOverlapMatchesTheOracleForEveryShapeKind) {
  PhysicsScene scene = openScene();
  const test::OrientedBox box{{10.0, 10.0}, 2.0, 0.7, 0.6};
  const test::Circle circle{{25.0, 12.0}, 1.3};
  // A convex pentagon given clockwise to the scene, placed rotated (the oracle wants CCW).
  const std::vector<Vec2> clockwise{{0.0, 2.0}, {1.9, 0.6}, {1.2, -1.6}, {-1.2, -1.6}, {-1.9, 0.6}};
  const Placement polygonPlace{{18.0, 28.0}, 0.9};
  const std::vector<Vec2> local(clockwise.rbegin(), clockwise.rend());
  (void)scene.addObstacle(BoxShape{box.halfWidth, box.halfHeight}, {box.centre, box.angle});
  (void)scene.addObstacle(CircleShape{circle.radius}, {circle.centre, 0.0});
  (void)scene.addObstacle(PolygonShape{clockwise}, polygonPlace);
  test::ConvexPolygon polygon;
  for (Vec2 v : local) {
    const Vec2 r = test::rotate(v, polygonPlace.angle);
    polygon.vertices.push_back({r.x + polygonPlace.position.x, r.y + polygonPlace.position.y});
  }

  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> coord(3.0, 37.0);
  const double radius = 0.3;
  int near = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p{coord(rng), coord(rng)};
    const double gap =
        std::min({test::pointBoxDistance(p, box),
                  std::max(0.0, std::hypot(p.x - circle.centre.x, p.y - circle.centre.y) - circle.radius),
                  test::pointPolygonDistance(p, polygon)});
    if (std::abs(gap - radius) < 1e-4) continue;  // too close to call in floats
    near += std::abs(gap - radius) < 0.05;
    ASSERT_EQ(scene.overlapsDisk(p, radius), gap < radius) << p.x << "," << p.y << " gap " << gap;
  }
  EXPECT_GT(near, 50);  // the band where a skin error would show was sampled
}

TEST(Obstacles, RaysMatchTheOracleForEveryShapeKind) {
  PhysicsScene scene(Grid(60, 60));
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coord(5.0, 55.0), size(0.3, 2.0), angle(-kPi, kPi);
  std::vector<test::OrientedBox> boxes;
  std::vector<test::Circle> circles;
  std::vector<test::ConvexPolygon> polygons;
  for (int i = 0; i < 15; ++i) {
    boxes.push_back({{coord(rng), coord(rng)}, size(rng), size(rng), angle(rng)});
    (void)scene.addObstacle(BoxShape{boxes.back().halfWidth, boxes.back().halfHeight},
                            {boxes.back().centre, boxes.back().angle});
    circles.push_back({{coord(rng), coord(rng)}, size(rng)});
    (void)scene.addObstacle(CircleShape{circles.back().radius}, {circles.back().centre, 0.0});
    // A regular hexagon, rotated.
    const Vec2 c{coord(rng), coord(rng)};
    const double r = size(rng), a = angle(rng);
    std::vector<Vec2> local;
    test::ConvexPolygon world;
    for (int k = 0; k < 6; ++k) {
      local.push_back({r * std::cos(k * kPi / 3), r * std::sin(k * kPi / 3)});
      const Vec2 w = test::rotate(local.back(), a);
      world.vertices.push_back({c.x + w.x, c.y + w.y});
    }
    polygons.push_back(world);
    (void)scene.addObstacle(PolygonShape{local}, {c, a});
  }
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 o{coord(rng), coord(rng)};
    const double a = angle(rng);
    const Vec2 d{std::cos(a), std::sin(a)};
    double expected = test::rayExitRect(o, d, {0, 0}, {60, 60});
    bool inside = false;
    for (const auto& b : boxes) {
      expected = std::min(expected, test::rayBox(o, d, b));
      inside |= test::pointBoxDistance(o, b) == 0.0;
    }
    for (const auto& c : circles) {
      expected = std::min(expected, test::rayCircle(o, d, c));
      inside |= std::hypot(o.x - c.centre.x, o.y - c.centre.y) <= c.radius;
    }
    for (const auto& p : polygons) {
      expected = std::min(expected, test::rayPolygon(o, d, p));
      inside |= test::pointPolygonDistance(o, p) == 0.0;
    }
    if (inside) continue;  // Box2D skips shapes containing the start: not a sensor case
    const double range = 8.0;
    expected = std::min(expected, range);
    hits += expected < range;
    ASSERT_NEAR(scene.rayDistance(o, d, range), expected, 2e-4) << "ray " << i;
  }
  EXPECT_GT(hits, 500);
}

TEST(Obstacles, AgentsAreSeenByOthersAndIgnoredByThemselves) {
  PhysicsScene scene = openScene();
  const BodyId me = *scene.addAgent(0.3, {10.0, 10.0});
  const BodyId other = *scene.addAgent(0.3, {13.0, 10.0});
  // From inside my own disk, my body is not seen; with it ignored, the other agent is.
  EXPECT_NEAR(scene.rayDistance({10.0, 10.0}, {1.0, 0.0}, 5.0, me), 2.7, 1e-5);
  const auto hit = scene.rayCast({10.0, 10.0}, {15.0, 10.0}, me);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, BodyKind::Agent);
  EXPECT_EQ(hit->body, other);
  // From just outside my disk my body would be hit unless ignored.
  EXPECT_NEAR(scene.rayDistance({9.0, 10.0}, {1.0, 0.0}, 5.0), 0.7, 1e-5);
  EXPECT_NEAR(scene.rayDistance({9.0, 10.0}, {1.0, 0.0}, 5.0, me), 3.7, 1e-5);
  EXPECT_FALSE(scene.overlapsDisk({10.0, 10.0}, 0.3, me));
  EXPECT_TRUE(scene.overlapsDisk({10.0, 10.0}, 0.3, other));  // my own disk, seen by the other
  const auto contact = scene.diskOverlap({12.5, 10.0}, 0.3, me);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->kind, BodyKind::Agent);
  EXPECT_EQ(contact->body, other);
  // A stale ignore handle ignores nothing.
  ASSERT_TRUE(scene.remove(other).ok());
  EXPECT_NEAR(scene.rayDistance({9.0, 10.0}, {1.0, 0.0}, 5.0, other), 0.7, 1e-5);
}

}  // namespace
}  // namespace sgrl
