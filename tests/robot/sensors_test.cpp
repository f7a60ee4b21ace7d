// The six cone sensors against independent ray geometry: layout, analytic distances
// to boxes and circles, cone edges, the range cap, self and other agents, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "../physics/geometry_oracle.h"
#include "../physics/test_maps.h"
#include "sgrl/sensors.h"

namespace sgrl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The ray layout of docs/conventions.md section 6 written out independently: sensor i
// (0-based) casts n rays spread evenly over [90 - 30 i, 90 - 30 (i + 1)] degrees, edges
// included.
std::vector<double> specRayAngles(int sensor, int n) {
  const double left = 90.0 - 30.0 * sensor;
  if (n == 1) return {(left - 15.0) * kDeg};
  std::vector<double> angles;
  for (int k = 0; k < n; ++k) angles.push_back((left - 30.0 * k / (n - 1)) * kDeg);
  return angles;
}

struct World {
  Vec2 min, max;  // the map rectangle (outside is blocked)
  std::vector<test::OrientedBox> boxes;
  std::vector<test::Circle> circles;
  double distance(Vec2 o, Vec2 d) const {
    double t = test::rayExitRect(o, d, min, max);
    for (const auto& b : boxes) t = std::min(t, test::rayBox(o, d, b));
    for (const auto& c : circles) t = std::min(t, test::rayCircle(o, d, c));
    return t;
  }
};

// Expected readings: the minimum over each cone's rays, capped at the range.
SensorReadings expectedReadings(const World& world, const RobotPose& pose, const SensorSettings& settings) {
  SensorReadings r{};
  for (int i = 0; i < kSensorCount; ++i) {
    double best = settings.range;
    for (double a : specRayAngles(i, settings.raysPerSensor)) {
      const Vec2 d{std::cos(pose.theta + a), std::sin(pose.theta + a)};
      best = std::min(best, world.distance({pose.x, pose.y}, d));
    }
    r[static_cast<std::size_t>(i)] = best;
  }
  return r;
}

void expectReadingsNear(const SensorReadings& actual, const SensorReadings& expected, double tolerance = 1e-4) {
  for (int i = 0; i < kSensorCount; ++i)
    EXPECT_NEAR(actual[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(i)], tolerance)
        << "sensor S" << i + 1;
}

PhysicsScene sceneOf(const World& world) {
  PhysicsScene scene(
      Grid(static_cast<int>(world.max.x - world.min.x), static_cast<int>(world.max.y - world.min.y), 1.0, world.min));
  for (const auto& b : world.boxes) (void)scene.addObstacle(BoxShape{b.halfWidth, b.halfHeight}, {b.centre, b.angle});
  for (const auto& c : world.circles) (void)scene.addObstacle(CircleShape{c.radius}, {c.centre, 0.0});
  return scene;
}

TEST(Sensors, ConesAndRaysFollowTheSpecLayout) {
  for (int i = 0; i < kSensorCount; ++i) {
    EXPECT_NEAR(sensorCone(i).left, (90.0 - 30.0 * i) * kDeg, 1e-15);
    EXPECT_NEAR(sensorCone(i).right, (90.0 - 30.0 * (i + 1)) * kDeg, 1e-15);
  }
  for (int n : {1, 2, 3, 5, 9}) {
    SensorSettings settings;
    settings.raysPerSensor = n;
    const RangeSensors sensors = RangeSensors::create(settings).value();
    EXPECT_EQ(sensors.rayAngles().size(), static_cast<std::size_t>(n == 1 ? 6 : 6 * (n - 1) + 1));
    for (int i = 0; i < kSensorCount; ++i) {
      const auto expected = specRayAngles(i, n);
      for (int k = 0; k < n; ++k)
        EXPECT_NEAR(sensors.rayAngles()[static_cast<std::size_t>(sensors.firstRay(i) + k)],
                    expected[static_cast<std::size_t>(k)], 1e-14)
            << "n " << n << " sensor " << i << " ray " << k;
    }
  }
  EXPECT_EQ(RangeSensors().rayAngles().size(), 25u);
}

TEST(Sensors, SettingsAreValidated) {
  EXPECT_TRUE(SensorSettings{}.validate().ok());
  EXPECT_NE((SensorSettings{0.0, 5}).validate().message().find("range"), std::string::npos);
  EXPECT_NE((SensorSettings{5.0, 0}).validate().message().find("raysPerSensor"), std::string::npos);
  EXPECT_NE((SensorSettings{5.0, 65}).validate().message().find("raysPerSensor"), std::string::npos);
  // Bad settings are refused, not clamped.
  const Result<RangeSensors> tooMany = RangeSensors::create(SensorSettings{5.0, 65});
  ASSERT_FALSE(tooMany.ok());
  EXPECT_EQ(tooMany.code(), ErrorCode::BadArgument);
  EXPECT_NE(tooMany.message().find("raysPerSensor"), std::string::npos);
  EXPECT_FALSE(RangeSensors::create(SensorSettings{-1.0, 5}).ok());
}

TEST(Sensors, ReadingsMatchAnalyticDistancesToBoxesAndCircles) {
  World world{{0, 0}, {30, 30}, {}, {}};
  world.boxes = {{{14.0, 13.0}, 1.0, 0.5, 0.3}, {{10.0, 17.5}, 2.0, 0.4, 0.0}, {{7.0, 11.0}, 0.5, 1.5, -0.7}};
  world.circles = {{{12.5, 10.0}, 0.6}, {{8.0, 14.5}, 0.4}};
  const PhysicsScene scene = sceneOf(world);
  for (int n : {1, 3, 5}) {
    SensorSettings settings;
    settings.raysPerSensor = n;
    const RangeSensors sensors = RangeSensors::create(settings).value();
    for (const RobotPose pose : {RobotPose{10.0, 12.0, 0.0}, RobotPose{10.0, 12.0, 1.1}, RobotPose{9.5, 13.2, -2.4},
                                 RobotPose{11.0, 15.0, kPi}, RobotPose{1.5, 2.0, -2.0}}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " pose " << pose.x << "," << pose.y << "," << pose.theta);
      expectReadingsNear(sensors.read(scene, pose), expectedReadings(world, pose, settings));
    }
  }
  // Many random poses in free space.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> coord(1.0, 29.0), angle(-kPi, kPi);
  const RangeSensors sensors;
  int checked = 0;
  while (checked < 300) {
    const RobotPose pose{coord(rng), coord(rng), angle(rng)};
    bool inside = false;
    for (const auto& b : world.boxes) inside |= test::pointBoxDistance({pose.x, pose.y}, b) == 0.0;
    for (const auto& c : world.circles) inside |= std::hypot(pose.x - c.centre.x, pose.y - c.centre.y) <= c.radius;
    if (inside) continue;
    expectReadingsNear(sensors.read(scene, pose), expectedReadings(world, pose, sensors.settings()));
    ++checked;
  }
}

TEST(Sensors, AnObstacleJustInsideAConeEdgeIsSeenAndJustOutsideIsNot) {
  // Robot at (20, 20) heading +x: S6's right edge ray points straight down (x = 20).
  const RobotPose pose{20.0, 20.0, 0.0};
  const RangeSensors sensors;
  for (double farEdge : {20.01, 19.99}) {
    PhysicsScene scene(Grid(40, 40));
    // A box below the robot spanning x in [19.5, farEdge], y in [17, 18]: top face 2 away.
    (void)scene.addObstacle(BoxShape{(farEdge - 19.5) / 2, 0.5}, {{(19.5 + farEdge) / 2, 17.5}, 0.0});
    const SensorReadings r = sensors.read(scene, pose);
    if (farEdge > 20.0) {
      EXPECT_NEAR(r[5], 2.0, 1e-4) << "crosses the -90 degree edge ray: inside S6";
    } else {
      EXPECT_DOUBLE_EQ(r[5], 5.0) << "behind the edge ray: outside every cone";
    }
    for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(r[static_cast<std::size_t>(i)], 5.0);
  }
  // A small disc on the shared 60 degree edge ray is seen by S1 and S2 only; one on
  // the 0 degree ray by S3 and S4 only.
  for (double edgeDeg : {60.0, 0.0}) {
    PhysicsScene scene(Grid(40, 40));
    const Vec2 c{20.0 + 3.0 * std::cos(edgeDeg * kDeg), 20.0 + 3.0 * std::sin(edgeDeg * kDeg)};
    (void)scene.addObstacle(CircleShape{0.1}, {c, 0.0});
    const SensorReadings r = sensors.read(scene, pose);
    const int first = edgeDeg == 60.0 ? 0 : 2;
    for (int i = 0; i < kSensorCount; ++i) {
      const bool sees = i == first || i == first + 1;
      EXPECT_NEAR(r[static_cast<std::size_t>(i)], sees ? 2.9 : 5.0, 1e-4) << "edge " << edgeDeg << " S" << i + 1;
    }
  }
}

TEST(Sensors, ReadingsAreCappedAtTheRange) {
  const RobotPose pose{10.0, 20.0, 0.0};
  for (double face : {5.2, 4.9}) {
    PhysicsScene scene(Grid(40, 40));
    (void)scene.addObstacle(BoxShape{0.5, 0.5}, {{10.0 + face + 0.5, 20.0}, 0.0});
    const SensorReadings r = RangeSensors().read(scene, pose);
    EXPECT_NEAR(r[2], std::min(face, 5.0), 1e-4);  // S3 includes the 0 degree ray
    EXPECT_NEAR(r[3], std::min(face, 5.0), 1e-4);
    for (double v : r) EXPECT_LE(v, 5.0);
  }
  SensorSettings longRange;
  longRange.range = 12.0;
  PhysicsScene scene(Grid(40, 40));
  const RangeSensors longSensors = RangeSensors::create(longRange).value();
  EXPECT_NEAR(longSensors.read(scene, pose)[3], 12.0, 0.0);
  EXPECT_NEAR(longSensors.read(scene, {32.0, 20.0, 0.0})[3], 8.0, 1e-4);  // the map edge
}

TEST(Sensors, TheRobotsOwnBodyIsNeverSeenAndAnotherRobotIs) {
  World world{{0, 0}, {40, 40}, {{{24.0, 21.0}, 0.5, 2.0, 0.0}}, {}};
  PhysicsScene scene = sceneOf(world);
  const RobotPose pose{20.0, 20.0, 0.3};
  const RangeSensors sensors;
  const SensorReadings before = sensors.read(scene, pose);
  const BodyId self = *scene.addAgent(0.3, {pose.x, pose.y});
  EXPECT_EQ(sensors.read(scene, pose, self), before);
  EXPECT_EQ(sensors.read(scene, pose), before);  // Box2D skips a shape containing the ray start too
  // A self body that does not contain the ray origin (here 1 unit ahead, where every
  // ray of S3 and S4 would hit it) is still never seen when passed as self.
  ASSERT_TRUE(scene.remove(self).ok());
  const BodyId wide = *scene.addAgent(0.3, {pose.x + std::cos(pose.theta), pose.y + std::sin(pose.theta)});
  EXPECT_EQ(sensors.read(scene, pose, wide), before);
  EXPECT_NEAR(sensors.read(scene, pose)[3], 0.7, 1e-4);  // without the filter it is seen

  const test::Circle other{{21.5, 22.0}, 0.3};
  (void)scene.addAgent(other.radius, other.centre);
  world.circles.push_back(other);
  const SensorReadings withOther = sensors.read(scene, pose, wide);
  expectReadingsNear(withOther, expectedReadings(world, pose, sensors.settings()));
  EXPECT_LT(withOther[1], 5.0);  // S2 sees it
}

TEST(Sensors, BothFanMethodsGiveTheSameBits) {
  std::vector<Grid> maps{test::randomGrid(50, 50, 0.05, 1), test::officeGrid(),
                         test::randomGrid(40, 40, 0.3, 3),        // cluttered: dozens of candidates, pruned
                         test::randomGrid(60, 60, 0.5, 2, 0.2)};  // dense: overflows the candidate list
  std::mt19937_64 rng(9);
  for (const Grid& grid : maps) {
    PhysicsScene scene(grid);
    std::uniform_real_distribution<double> x(0.0, grid.worldSize().x), y(0.0, grid.worldSize().y), a(-kPi, kPi);
    for (int i = 0; i < 10; ++i) (void)scene.addObstacle(CircleShape{0.4}, {{x(rng), y(rng)}, 0.0});
    const RangeSensors sensors;
    for (int i = 0; i < 500; ++i) {
      const RobotPose pose{x(rng), y(rng), a(rng)};
      const SensorReadings local = sensors.read(scene, pose, {}, FanCastMethod::LocalCandidates);
      const SensorReadings tree = sensors.read(scene, pose, {}, FanCastMethod::PerRayTree);
      ASSERT_EQ(std::memcmp(local.data(), tree.data(), sizeof local), 0) << "pose " << i;
    }
  }
}

TEST(Sensors, SameInputsGiveTheSameBits) {
  auto build = [] {
    PhysicsScene scene(test::officeGrid());
    const BodyId box = *scene.addObstacle(BoxShape{0.4, 0.3}, {{10.0, 11.0}, 0.2});
    (void)scene.addObstacle(CircleShape{0.5}, {{30.0, 12.0}, 0.0});
    (void)scene.move(box, {{12.0, 11.5}, 0.9});
    return scene;
  };
  const PhysicsScene a = build(), b = build();
  const RangeSensors sensors;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(1.0, 54.0), y(1.0, 22.0), angle(-kPi, kPi);
  for (int i = 0; i < 300; ++i) {
    const RobotPose pose{x(rng), y(rng), angle(rng)};
    const SensorReadings ra = sensors.read(a, pose), rb = sensors.read(b, pose), again = sensors.read(a, pose);
    ASSERT_EQ(std::memcmp(ra.data(), rb.data(), sizeof ra), 0);
    ASSERT_EQ(std::memcmp(ra.data(), again.data(), sizeof ra), 0);
  }
}

}  // namespace
}  // namespace sgrl
