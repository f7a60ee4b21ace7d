// The agent options for levels a few robot widths across (docs/real-scale.md):
// AgentDef::lookAhead (moves checked before they are taken, the escape turn),
// AgentDef::straightenPlan and HandOverRule::BlockedWay. Truth: the test's own geometry
// of the map (world_test_support.h), an exact segment / closed-square test for the
// straight legs, the plain plan of a world without the option, and a swept disk sampled
// along the way for "the way is clear".
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

// A dungeon at tile scale: one tile = one world unit, a room, a corridor two tiles wide
// with a turn, a second room; the NPC is 0.35 tiles in radius (a third of a tile).
const std::vector<std::string> kDungeonRows = {
    "@@@@@@@@@@@@@@@@@@@@",  //
    "@......@@@@@@@@@@@@@",  //
    "@......@@@@@@@@@@@@@",  //
    "@..................@",  //
    "@..................@",  //
    "@......@@@@@@@@@..@@",  //
    "@......@@@@@@@@@..@@",  //
    "@@@@@@@@@@@@@@@@..@@",  //
    "@@@@@@@@@@@@......@@",  //
    "@@@@@@@@@@@@......@@",  //
    "@@@@@@@@@@@@......@@",  //
    "@@@@@@@@@@@@@@@@@@@@",  //
};
constexpr double kNpcRadius = 0.35;
constexpr double kNpcSafety = 0.1;

std::shared_ptr<const NavAsset> dungeonAsset() {
  static const std::shared_ptr<const NavAsset> asset = []() -> std::shared_ptr<const NavAsset> {
    Result<NavAsset> built = NavAsset::build(makeInput(gridFromRows(kDungeonRows), NavGraphKind::Simple,
                                                       AlertSettings{kNpcRadius, kNpcSafety, ClearanceRule::CellFaces}));
    if (!built.ok()) {
      ADD_FAILURE() << built.message();
      return nullptr;
    }
    return std::make_shared<const NavAsset>(std::move(*built));
  }();
  return asset;
}

AgentDef npcAt(double x, double y, double theta, bool lookAhead) {
  AgentDef def = agentAt(x, y, theta);
  def.robot.radius = kNpcRadius;
  def.lookAhead = lookAhead;
  def.straightenPlan = true;
  def.arbitration.subgoalTolerance = 0.5;
  def.arbitration.handOver = HandOverRule::BlockedWay;
  return def;
}

struct Drive {
  AgentStatus status = AgentStatus::Idle;
  std::size_t blockedMoves = 0;
  bool turnedInPlace = false;
  bool movedWhileTurning = false;
  std::vector<RobotPose> poses;
};

/// Drives one NPC to goal for at most `seconds`, recording its pose every fixed step.
Drive drive(const AgentDef& def, Vec2 goal, double seconds) {
  Drive result;
  Result<NavWorld> made = NavWorld::create(dungeonAsset());
  EXPECT_TRUE(made.ok()) << made.message();
  if (!made.ok()) return result;
  NavWorld& world = *made;
  const AgentId npc = *world.addAgent(def);
  EXPECT_TRUE(world.setGoal(npc, goal).ok());
  for (int step = 0; step < static_cast<int>(seconds / 0.1); ++step) {
    const RobotPose before = world.agent(npc)->pose;
    EXPECT_TRUE(world.step(0.1).ok());
    for (const NavEvent& event : world.events()) result.blockedMoves += event.kind == NavEventKind::BlockedMove;
    const AgentState state = *world.agent(npc);
    result.poses.push_back(state.pose);
    if (state.turningInPlace) {
      result.turnedInPlace = true;
      if (state.pose.x != before.x || state.pose.y != before.y) result.movedWhileTurning = true;
    }
    result.status = state.status;
    if (state.status != AgentStatus::Moving) break;
  }
  return result;
}

/// The first pose of poses whose disk overlaps the map by the test's geometry, or "".
std::string firstPoseOverlapping(const std::vector<RobotPose>& poses) {
  for (const RobotPose& pose : poses) {
    std::string violation = overlapViolations(dungeonAsset()->grid(), {}, {pose}, kNpcRadius);
    if (!violation.empty()) return violation;
  }
  return "";
}

TEST(NavWorldLookAhead, NpcsCrossTheDungeonWithoutOneBlockedMoveFromAnyHeading) {
  ASSERT_NE(dungeonAsset(), nullptr);
  int headingsThatNeededIt = 0;
  for (int k = 0; k < 8; ++k) {
    const double heading = -std::numbers::pi + k * std::numbers::pi / 4.0;
    SCOPED_TRACE("heading " + std::to_string(heading));
    const Drive with = drive(npcAt(3.5, 8.5, heading, true), {15.0, 2.5}, 200.0);
    EXPECT_EQ(with.status, AgentStatus::Arrived);
    EXPECT_EQ(with.blockedMoves, 0u);
    EXPECT_EQ(firstPoseOverlapping(with.poses), "");
    const Drive without = drive(npcAt(3.5, 8.5, heading, false), {15.0, 2.5}, 200.0);
    headingsThatNeededIt += without.status != AgentStatus::Arrived || without.blockedMoves > 0;
  }
  // The route is one where checking moves matters: without it some heading bumps a wall.
  EXPECT_GT(headingsThatNeededIt, 0);
}

TEST(NavWorldLookAhead, AnNpcNoseToTheWallTurnsOnTheSpotAndThenDrivesAway) {
  ASSERT_NE(dungeonAsset(), nullptr);
  // The east end of the corridor, facing its end wall 0.5 away: every action drives
  // forward at least 0.24 towards it, so none is clear.
  const Drive escape = drive(npcAt(18.5, 7.5, 0.0, true), {3.5, 8.5}, 200.0);
  EXPECT_TRUE(escape.turnedInPlace);
  EXPECT_FALSE(escape.movedWhileTurning);
  EXPECT_EQ(escape.blockedMoves, 0u);
  EXPECT_EQ(escape.status, AgentStatus::Arrived);
  EXPECT_EQ(firstPoseOverlapping(escape.poses), "");
}

TEST(NavWorldLookAhead, RefusesABadMargin) {
  ASSERT_NE(dungeonAsset(), nullptr);
  SGRL_MAKE_WORLD(world, dungeonAsset());
  AgentDef def = npcAt(3.5, 8.5, 0.0, true);
  def.lookAheadMargin = -0.1;
  const Result<AgentId> added = world.addAgent(def);
  ASSERT_FALSE(added.ok());
  EXPECT_NE(added.message().find("lookAheadMargin"), std::string::npos) << added.message();
}

/// The agent's subgoals right after setGoal from pose to goal.
std::vector<Vec2> planned(const std::shared_ptr<const NavAsset>& asset, RobotPose pose, Vec2 goal, bool straighten) {
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return {};
  AgentDef def = agentAt(pose.x, pose.y, pose.theta);
  def.straightenPlan = straighten;
  const AgentId agent = *made->addAgent(def);
  EXPECT_TRUE(made->setGoal(agent, goal).ok());
  return made->agent(agent)->subgoals;
}

TEST(NavWorldStraightenPlan, KeepsALaterSubgoalOnlyWhereNoStraightFreeLegReachesPastIt) {
  const std::shared_ptr<const NavAsset> office = officeAsset();
  ASSERT_NE(office, nullptr);
  const Grid& planning = office->planningGrid();
  const struct {
    Vec2 from, to;
  } routes[] = {{{3.5, 3.5}, {46.5, 46.5}}, {{5.5, 25.5}, {44.5, 5.5}}, {{44.5, 44.5}, {4.5, 18.5}}};
  for (const auto& route : routes) {
    const std::vector<Vec2> plain = planned(office, {route.from.x, route.from.y, 0.0}, route.to, false);
    const std::vector<Vec2> straight = planned(office, {route.from.x, route.from.y, 0.0}, route.to, true);
    ASSERT_FALSE(plain.empty());
    ASSERT_FALSE(straight.empty());
    EXPECT_LT(straight.size(), plain.size()) << "the office's plans have corners a straight leg can skip";
    EXPECT_EQ(straight.back(), plain.back());
    // A subsequence of the plain plan, every leg over free cells, and each kept
    // subgoal (but the last) one that no straight free leg from the point before passes.
    Vec2 from = route.from;
    std::size_t at = 0;
    for (const Vec2 kept : straight) {
      while (at < plain.size() && plain[at] != kept) ++at;
      ASSERT_LT(at, plain.size()) << "kept subgoal " << kept.x << "," << kept.y << " is not in the plain plan";
      EXPECT_TRUE(clearByBruteForce(planning, from, kept));
      if (at + 1 < plain.size()) {
        EXPECT_FALSE(clearByBruteForce(planning, from, plain[at + 1]));
      }
      from = kept;
    }
    EXPECT_LE(remainingAlong(route.from, straight, 0), remainingAlong(route.from, plain, 0) + 1e-9);
  }
}

/// True when the disk swept from a towards b keeps off the map, by the test's geometry
/// sampled every 0.01 units.
bool sweptClearByGeometry(const Grid& grid, Vec2 a, Vec2 b, double radius) {
  const double length = dist(a, b);
  const int samples = static_cast<int>(std::ceil(length / 0.01));
  for (int i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    const Vec2 c{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
    if (!overlapsByGeometry(grid, {}, {}, 0.0, c, radius, 0.0).empty()) return false;
  }
  return true;
}

/// Which policy the agent's first decision took, in the corridor.
MdpKind firstPolicy(HandOverRule rule, bool boxOnTheWay) {
  Result<NavWorld> made = NavWorld::create(dungeonAsset());
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return MdpKind::SubgoalApproaching;
  NavWorld& world = *made;
  AgentDef def = npcAt(8.5, 8.0, 0.0, false);
  def.arbitration.handOver = rule;
  const AgentId npc = *world.addAgent(def);
  EXPECT_TRUE(world.setGoal(npc, {16.0, 8.0}).ok());
  if (boxOnTheWay) {
    EXPECT_TRUE(world.addObstacle(BoxShape{0.3, 0.9}, {{12.0, 8.0}, 0.0}, ObstaclePlanning::SensedOnly).ok());
  }
  EXPECT_TRUE(world.step(0.1).ok());
  return world.agent(npc)->mdp;
}

TEST(NavWorldHandOver, BlockedWayLeavesSaInChargeWhileTheWayToTheSubgoalIsClear) {
  ASSERT_NE(dungeonAsset(), nullptr);
  // In the corridor both walls are 1.0 from the centre line: nearer than D_sa = 1.5, so
  // the paper's rule hands over to OA; the swept disk to the subgoal touches nothing.
  ASSERT_TRUE(sweptClearByGeometry(dungeonAsset()->grid(), {8.5, 8.0}, {16.0, 8.0}, kNpcRadius));
  EXPECT_EQ(firstPolicy(HandOverRule::NearestReading, false), MdpKind::ObstacleAvoiding);
  EXPECT_EQ(firstPolicy(HandOverRule::BlockedWay, false), MdpKind::SubgoalApproaching);
  // A box across the corridor 3.5 ahead, inside the sensor range: OA acts under both.
  EXPECT_EQ(firstPolicy(HandOverRule::NearestReading, true), MdpKind::ObstacleAvoiding);
  EXPECT_EQ(firstPolicy(HandOverRule::BlockedWay, true), MdpKind::ObstacleAvoiding);
}

}  // namespace
}  // namespace sgrl::test
