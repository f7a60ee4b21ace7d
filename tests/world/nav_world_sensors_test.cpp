// NavWorld::sensors(): the sensors agents decide with, read at an agent's pose, give the
// distances to the walls that plain geometry of the room gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sgrl/portable_math.h"
#include "world_test_support.h"

namespace sgrl::test {
namespace {

/// Distance from p along the unit direction d to the inside walls of the free square
/// [lo, hi]^2 (p inside it).
double distanceToRoomWalls(Vec2 p, Vec2 d, double lo, double hi) {
  double nearest = std::numeric_limits<double>::infinity();
  if (d.x > 1e-12) nearest = std::min(nearest, (hi - p.x) / d.x);
  if (d.x < -1e-12) nearest = std::min(nearest, (lo - p.x) / d.x);
  if (d.y > 1e-12) nearest = std::min(nearest, (hi - p.y) / d.y);
  if (d.y < -1e-12) nearest = std::min(nearest, (lo - p.y) / d.y);
  return nearest;
}

TEST(NavWorldSensors, ReadAtAnAgentsPoseTheyGiveTheDistancesToTheRoomWalls) {
  // 12 x 12 cells of size 1, walls on the border: the free square is [1, 11]^2.
  const std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(12));
  ASSERT_NE(asset, nullptr);
  Result<NavWorld> world = NavWorld::create(asset);
  ASSERT_TRUE(world.ok()) << world.message();
  AgentDef def;
  def.pose = {4.0, 4.5, 0.0};  // 3.5 above the bottom wall, facing +x
  Result<AgentId> agent = world->addAgent(def);
  ASSERT_TRUE(agent.ok()) << agent.message();

  const RangeSensors& sensors = world->sensors();
  // D_max is the one the OA policy was trained for.
  EXPECT_EQ(sensors.settings().range, asset->oaPolicy().policy.basisSpec().inputs.front().scale);
  const RobotPose pose = world->agent(*agent)->pose;
  const SensorReadings readings = sensors.read(world->scene(), pose);
  const double range = sensors.settings().range;
  for (int s = 0; s < kSensorCount; ++s) {
    double expected = range;
    for (int r = 0; r < sensors.settings().raysPerSensor; ++r) {
      const double angle = pose.theta + sensors.rayAngles()[static_cast<std::size_t>(sensors.firstRay(s) + r)];
      const Vec2 direction{std::cos(angle), std::sin(angle)};
      expected = std::min(expected, distanceToRoomWalls({pose.x, pose.y}, direction, 1.0, 11.0));
    }
    // The agent's own disk (radius 0.3 round the ray origin) is never seen. Box2D casts in
    // single precision: a few 1e-8 of a unit.
    EXPECT_NEAR(readings[static_cast<std::size_t>(s)], expected, 1e-5) << "sensor S" << s + 1;
  }
  // S6 looks straight down at the bottom wall, 3.5 away; S1 up at the top wall, beyond the range.
  EXPECT_NEAR(readings[5], 3.5, 1e-5);
  EXPECT_EQ(readings[0], range);
}

}  // namespace
}  // namespace sgrl::test
