// NavWorld handles (null, removed, reused slot, other world, forged), counts, failed adds
// that leak nothing, and the checks of create / addAgent / NavWorldDef::validate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

static_assert(!std::is_convertible_v<AgentId, ObstacleId>, "an AgentId must not pass for an ObstacleId");
static_assert(!std::is_convertible_v<ObstacleId, AgentId>, "an ObstacleId must not pass for an AgentId");
static_assert(!std::is_constructible_v<ObstacleId, AgentId>, "no conversion between the handle types");
static_assert(!std::is_constructible_v<AgentId, ObstacleId>, "no conversion between the handle types");
static_assert(std::is_trivially_copyable_v<AgentId> && std::is_trivially_copyable_v<ObstacleId>,
              "handles are plain values");

/// Every agent call with `id` answers StaleHandle (isValid false), and changes nothing.
void expectStaleAgent(NavWorld& world, AgentId id, const char* what) {
  SCOPED_TRACE(what);
  const std::size_t count = world.agentCount();
  EXPECT_FALSE(world.isValid(id));
  Result<AgentState> state = world.agent(id);
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.code(), ErrorCode::StaleHandle) << state.message();
  Status removed = world.removeAgent(id);
  ASSERT_FALSE(removed.ok());
  EXPECT_EQ(removed.code(), ErrorCode::StaleHandle) << removed.message();
  Result<GoalPlan> plan = world.setGoal(id, {10.5, 10.5});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.code(), ErrorCode::StaleHandle) << plan.message();
  Status cleared = world.clearGoal(id);
  ASSERT_FALSE(cleared.ok());
  EXPECT_EQ(cleared.code(), ErrorCode::StaleHandle) << cleared.message();
  Result<AgentStatus> teleported = world.teleport(id, {12.5, 12.5, 0.0});
  ASSERT_FALSE(teleported.ok());
  EXPECT_EQ(teleported.code(), ErrorCode::StaleHandle) << teleported.message();
  EXPECT_EQ(world.agentCount(), count);
}

void expectStaleObstacle(NavWorld& world, ObstacleId id, const char* what) {
  SCOPED_TRACE(what);
  const std::size_t count = world.obstacleCount();
  EXPECT_FALSE(world.isValid(id));
  Status moved = world.moveObstacle(id, {{30.5, 30.5}, 0.0});
  ASSERT_FALSE(moved.ok());
  EXPECT_EQ(moved.code(), ErrorCode::StaleHandle) << moved.message();
  Status removed = world.removeObstacle(id);
  ASSERT_FALSE(removed.ok());
  EXPECT_EQ(removed.code(), ErrorCode::StaleHandle) << removed.message();
  EXPECT_EQ(world.obstacleCount(), count);
}

TEST(NavWorldHandles, TheOfficeAssetIsBakedWithTheBakeDefaults) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  EXPECT_EQ(asset->alert().robotRadius, 0.3);
  EXPECT_EQ(asset->alert().safetyDistance, 0.9);
  EXPECT_EQ(asset->grid().width(), 50);
  EXPECT_EQ(asset->grid().height(), 50);
  EXPECT_EQ(asset->grid().cellSize(), 1.0);
  // The start and goal the tests use are free on the planning grid.
  EXPECT_TRUE(asset->planningGrid().free(3, 3));
  EXPECT_TRUE(asset->planningGrid().free(46, 46));
}

TEST(NavWorldHandles, NullHandlesAreStaleEverywhere) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  EXPECT_TRUE(AgentId{}.isNull());
  EXPECT_FALSE(static_cast<bool>(AgentId{}));
  EXPECT_TRUE(ObstacleId{}.isNull());
  expectStaleAgent(world, AgentId{}, "null agent, empty world");
  expectStaleObstacle(world, ObstacleId{}, "null obstacle, empty world");
  // Also with live objects in slot 0.
  ASSERT_TRUE(world.addAgent(agentAt(3.5, 3.5)).ok());
  ASSERT_TRUE(world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0}).ok());
  expectStaleAgent(world, AgentId{}, "null agent, one agent");
  expectStaleObstacle(world, ObstacleId{}, "null obstacle, one obstacle");
  EXPECT_EQ(world.agentCount(), 1u);
  EXPECT_EQ(world.obstacleCount(), 1u);
}

TEST(NavWorldHandles, LiveHandlesAreNonNullAndTaggedWithTheirWorld) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(a.ok()) << a.message();
  EXPECT_FALSE(a->isNull());
  EXPECT_TRUE(static_cast<bool>(*a));
  EXPECT_NE(a->world, 0u);
  EXPECT_TRUE(world.isValid(*a));
  Result<ObstacleId> o = world.addObstacle(CircleShape{0.4}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_FALSE(o->isNull());
  EXPECT_NE(o->world, 0u);
  EXPECT_TRUE(world.isValid(*o));
}

TEST(NavWorldHandles, RemovedHandlesAndTheirCopiesAreStale) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5));
  Result<AgentId> b = world.addAgent(agentAt(5.5, 3.5));
  ASSERT_TRUE(a.ok() && b.ok());
  const AgentId copy = *a;
  ASSERT_TRUE(world.removeAgent(*a).ok());
  expectStaleAgent(world, copy, "removed agent");
  EXPECT_TRUE(world.isValid(*b));
  EXPECT_EQ(world.agentCount(), 1u);

  Result<ObstacleId> o = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o.ok()) << o.message();
  const ObstacleId obstacleCopy = *o;
  ASSERT_TRUE(world.removeObstacle(*o).ok());
  expectStaleObstacle(world, obstacleCopy, "removed obstacle");
  EXPECT_EQ(world.obstacleCount(), 0u);
  // The survivor still works.
  Result<GoalPlan> plan = world.setGoal(*b, {16.5, 16.5});
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_EQ(plan->status, AgentStatus::Moving);
}

TEST(NavWorldHandles, AReusedSlotBumpsTheGenerationAndTheOldHandleStaysStale) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> keep = world.addAgent(agentAt(16.5, 16.5));
  ASSERT_TRUE(keep.ok());
  std::vector<AgentId> old;
  Result<AgentId> first = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(first.ok());
  old.push_back(*first);
  for (int cycle = 0; cycle < 20; ++cycle) {
    ASSERT_TRUE(world.removeAgent(old.back()).ok());
    // Same spot again: the only free slot is the one just freed.
    Result<AgentId> again = world.addAgent(agentAt(3.5, 3.5, 0.0, static_cast<std::uint64_t>(cycle)));
    ASSERT_TRUE(again.ok()) << again.message();
    EXPECT_EQ(again->index1, old.back().index1) << "the freed slot was not reused (cycle " << cycle << ")";
    EXPECT_NE(again->generation, old.back().generation) << "cycle " << cycle;
    EXPECT_NE(*again, old.back());
    for (const AgentId& stale : old) EXPECT_FALSE(world.isValid(stale));
    EXPECT_TRUE(world.isValid(*again));
    EXPECT_EQ(stateOf(world, *again).userData, static_cast<std::uint64_t>(cycle));
    old.push_back(*again);
  }
  expectStaleAgent(world, old.front(), "first generation of the reused slot");
  EXPECT_TRUE(world.isValid(*keep));
  EXPECT_EQ(world.agentCount(), 2u);

  // The same for obstacles.
  Result<ObstacleId> o1 = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o1.ok());
  ASSERT_TRUE(world.removeObstacle(*o1).ok());
  Result<ObstacleId> o2 = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o2.ok());
  EXPECT_EQ(o2->index1, o1->index1);
  EXPECT_NE(o2->generation, o1->generation);
  expectStaleObstacle(world, *o1, "first generation of the reused obstacle slot");
  EXPECT_TRUE(world.isValid(*o2));
}

TEST(NavWorldHandles, AnAgentInAReusedSlotStartsFresh) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  AgentDef first = agentAt(3.5, 3.5, 0.0, 1);
  first.robot.decisionInterval = 0.3;
  Result<AgentId> a = world.addAgent(first);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(world.setGoal(*a, {46.5, 46.5}).ok());
  for (int i = 0; i < 12; ++i) stepOnce(world);
  ASSERT_GT(stateOf(world, *a).decisions, 0u);
  ASSERT_TRUE(world.removeAgent(*a).ok());
  Result<AgentId> b = world.addAgent(agentAt(16.5, 18.5, 1.0, 2));
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b->index1, a->index1);
  const AgentState s = stateOf(world, *b);
  EXPECT_TRUE(sameBits(s.pose, RobotPose{16.5, 18.5, 1.0}));
  EXPECT_EQ(s.status, AgentStatus::Idle);
  EXPECT_TRUE(s.subgoals.empty());
  EXPECT_FALSE(s.action.has_value());
  EXPECT_EQ(s.decisions, 0u);
  EXPECT_EQ(s.actionChanges, 0u);
  EXPECT_EQ(s.blockedMoves, 0u);
  EXPECT_EQ(s.replans, 0u);
  EXPECT_EQ(s.userData, 2u);
  EXPECT_EQ(s.velocity.linear, 0.0);
  // It decides on its own interval (the default 5 steps), not the old agent's 3.
  ASSERT_TRUE(world.setGoal(*b, {5.5, 5.5}).ok());
  for (int i = 0; i < 5; ++i) stepOnce(world);
  EXPECT_EQ(stateOf(world, *b).decisions, 1u);
  stepOnce(world);
  EXPECT_EQ(stateOf(world, *b).decisions, 2u);
  // No stale motion report for the old occupant: a step with the new agent idle moves nobody.
  ASSERT_TRUE(world.clearGoal(*b).ok());
  stepOnce(world);
  EXPECT_TRUE(copyMoved(world).empty());
}

TEST(NavWorldHandles, HandlesOfAnotherWorldAreRejected) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(first, asset);
  SGRL_MAKE_WORLD(second, asset);
  // The same calls in both worlds: the handles differ only by their world tag.
  Result<AgentId> a = first.addAgent(agentAt(3.5, 3.5));
  Result<AgentId> b = second.addAgent(agentAt(3.5, 3.5));
  Result<ObstacleId> oa = first.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  Result<ObstacleId> ob = second.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(a.ok() && b.ok() && oa.ok() && ob.ok());
  EXPECT_NE(a->world, b->world);
  EXPECT_NE(*a, *b);
  EXPECT_NE(*oa, *ob);
  expectStaleAgent(second, *a, "first world's agent in the second world");
  expectStaleAgent(first, *b, "second world's agent in the first world");
  expectStaleObstacle(second, *oa, "first world's obstacle in the second world");
  expectStaleObstacle(first, *ob, "second world's obstacle in the first world");
  EXPECT_TRUE(first.isValid(*a));
  EXPECT_TRUE(second.isValid(*b));
  EXPECT_EQ(first.agentCount(), 1u);
  EXPECT_EQ(second.agentCount(), 1u);
  EXPECT_EQ(first.obstacleCount(), 1u);
  EXPECT_EQ(second.obstacleCount(), 1u);
}

TEST(NavWorldHandles, ForgedHandlesAreRejectedWithoutACrash) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5));
  Result<ObstacleId> o = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(a.ok() && o.ok());
  expectStaleAgent(world, AgentId{a->index1, static_cast<std::uint16_t>(a->generation + 1), a->world}, "generation");
  expectStaleAgent(world, AgentId{a->index1, a->generation, 0}, "world tag 0");
  expectStaleAgent(world, AgentId{a->index1 + 1, a->generation, a->world}, "index past the live slots");
  expectStaleAgent(world, AgentId{0xFFFFFFFFu, a->generation, a->world}, "huge index");
  expectStaleObstacle(world, ObstacleId{o->index1, static_cast<std::uint16_t>(o->generation + 1), o->world},
                      "obstacle generation");
  expectStaleObstacle(world, ObstacleId{0xFFFFFFFFu, o->generation, o->world}, "huge obstacle index");
  EXPECT_TRUE(world.isValid(*a));
  EXPECT_TRUE(world.isValid(*o));
}

TEST(NavWorldHandles, AgentAndObstacleSlotsAreSeparate) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(a.ok());
  // An obstacle handle with the agent's numbers names no obstacle (there is none).
  expectStaleObstacle(world, ObstacleId{a->index1, a->generation, a->world}, "agent numbers as an obstacle");
  EXPECT_TRUE(world.isValid(*a));
  Result<ObstacleId> o = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o.ok());
  // Removing the obstacle does not touch the agent, and the other way round.
  ASSERT_TRUE(world.removeObstacle(*o).ok());
  EXPECT_TRUE(world.isValid(*a));
  expectStaleAgent(world, AgentId{o->index1 + 5, o->generation, o->world}, "obstacle numbers as an agent");
  EXPECT_EQ(world.agentCount(), 1u);
}

TEST(NavWorldHandles, CountsFollowAddsAndRemovesAndTheSceneHoldsOneBodyEach) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  EXPECT_EQ(world.agentCount(), 0u);
  EXPECT_EQ(world.obstacleCount(), 0u);
  EXPECT_EQ(world.scene().bodyCount(), 0u);
  std::vector<AgentId> agents;
  for (int i = 0; i < 6; ++i) {
    Result<AgentId> a = world.addAgent(agentAt(3.5 + 2.0 * i, 3.5));
    ASSERT_TRUE(a.ok()) << a.message();
    agents.push_back(*a);
  }
  std::vector<ObstacleId> obstacles;
  for (int i = 0; i < 3; ++i) {
    Result<ObstacleId> o = world.addObstacle(BoxShape{0.4, 0.4}, {{4.5 + 3.0 * i, 16.5}, 0.0});
    ASSERT_TRUE(o.ok()) << o.message();
    obstacles.push_back(*o);
  }
  EXPECT_EQ(world.agentCount(), 6u);
  EXPECT_EQ(world.obstacleCount(), 3u);
  EXPECT_EQ(world.scene().bodyCount(), 9u);
  // Agents are circles of their radius at their pose in the scene.
  EXPECT_TRUE(world.scene().overlapsDisk({3.5 + 0.25, 3.5}, 0.01));
  EXPECT_FALSE(world.scene().overlapsDisk({3.5 + 0.35, 3.5}, 0.01));
  ASSERT_TRUE(world.removeAgent(agents[2]).ok());
  ASSERT_TRUE(world.removeObstacle(obstacles[1]).ok());
  EXPECT_EQ(world.agentCount(), 5u);
  EXPECT_EQ(world.obstacleCount(), 2u);
  EXPECT_EQ(world.scene().bodyCount(), 7u);
  EXPECT_FALSE(world.scene().overlapsDisk({3.5 + 4.0, 3.5}, 0.2)) << "the removed agent's body is still there";
  EXPECT_FALSE(world.scene().overlapsDisk({4.5 + 3.0, 16.5}, 0.2)) << "the removed obstacle is still there";
  EXPECT_FALSE(world.removeAgent(agents[2]).ok());
  EXPECT_EQ(world.agentCount(), 5u);
}

TEST(NavWorldHandles, FailedAddsLeakNoSlotAndNoBody) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  AgentDef inWall = agentAt(0.5, 0.5);
  AgentDef badRadius = agentAt(3.5, 3.5);
  badRadius.robot.radius = -1.0;
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(world.addAgent(inWall).ok());
    EXPECT_FALSE(world.addAgent(badRadius).ok());
    EXPECT_FALSE(world.addObstacle(BoxShape{-1.0, 0.5}, {{10.5, 5.5}, 0.0}).ok());
    EXPECT_FALSE(world.addObstacle(CircleShape{0.5}, {{kNaN, 5.5}, 0.0}).ok());
  }
  EXPECT_EQ(world.agentCount(), 0u);
  EXPECT_EQ(world.obstacleCount(), 0u);
  EXPECT_EQ(world.scene().bodyCount(), 0u);
  // The next adds take the first slots.
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(a.ok()) << a.message();
  EXPECT_EQ(a->index1, 1u) << "a failed add kept a slot";
  Result<ObstacleId> o = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o->index1, 1u) << "a failed add kept an obstacle slot";
  // Failing next to live objects leaks nothing either.
  EXPECT_FALSE(world.addAgent(agentAt(3.7, 3.5)).ok());   // overlaps the agent
  EXPECT_FALSE(world.addAgent(agentAt(10.5, 5.5)).ok());  // inside the obstacle
  EXPECT_EQ(world.agentCount(), 1u);
  EXPECT_EQ(world.scene().bodyCount(), 2u);
  Result<AgentId> b = world.addAgent(agentAt(5.5, 3.5));
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->index1, 2u);
}

TEST(NavWorldHandles, HandlesStayValidWhenTheWorldIsMoved) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> a = world.addAgent(agentAt(3.5, 3.5, 0.0, 42));
  ASSERT_TRUE(a.ok());
  NavWorld moved = std::move(world);
  EXPECT_TRUE(moved.isValid(*a));
  EXPECT_EQ(stateOf(moved, *a).userData, 42u);
  EXPECT_EQ(moved.agentCount(), 1u);
}

// --------------------------------------------------------------------- addAgent refusals

TEST(NavWorldAddAgent, RefusesPosesOverlappingTheMapAnAgentOrAnObstacleAndSaysWhich) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  ASSERT_TRUE(world.addAgent(agentAt(5.5, 5.5)).ok());
  ASSERT_TRUE(world.addObstacle(BoxShape{0.5, 0.5}, {{12.5, 5.5}, 0.0}).ok());

  // Wall column x = 0 covers [0, 1): a centre 0.2 from it overlaps a 0.3 disk.
  Result<AgentId> map = world.addAgent(agentAt(1.2, 5.5));
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(map.message(), "map")) << map.message();
  // Inside a blocked cell.
  Result<AgentId> inWall = world.addAgent(agentAt(21.5, 5.5));
  ASSERT_FALSE(inWall.ok());
  EXPECT_EQ(inWall.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(inWall.message(), "map")) << inWall.message();

  Result<AgentId> agent = world.addAgent(agentAt(5.5 + 0.59, 5.5));
  ASSERT_FALSE(agent.ok());
  EXPECT_EQ(agent.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(agent.message(), "agent")) << agent.message();

  Result<AgentId> obstacle = world.addAgent(agentAt(12.5 - 0.5 - 0.29, 5.5));
  ASSERT_FALSE(obstacle.ok());
  EXPECT_EQ(obstacle.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(obstacle.message(), "obstacle")) << obstacle.message();

  // "Naming which": the three messages are not one generic text.
  EXPECT_NE(map.message(), agent.message());
  EXPECT_NE(map.message(), obstacle.message());
  EXPECT_NE(agent.message(), obstacle.message());
  EXPECT_EQ(world.agentCount(), 1u);

  // Each agent's own radius counts: 0.5 + 0.3 = 0.8 from the first agent.
  AgentDef big = agentAt(5.5, 5.5 + 0.79);
  big.robot.radius = 0.5;
  EXPECT_FALSE(world.addAgent(big).ok());
  big.pose.y = 5.5 + 0.81;
  EXPECT_TRUE(world.addAgent(big).ok());
  EXPECT_EQ(world.agentCount(), 2u);
  AgentDef small = agentAt(5.5 - 0.39, 5.5);
  small.robot.radius = 0.1;
  EXPECT_FALSE(world.addAgent(small).ok());
  small.pose.x = 5.5 - 0.41;
  EXPECT_TRUE(world.addAgent(small).ok());
  EXPECT_EQ(world.agentCount(), 3u);
  // Just clear of each (0.01 more than touching) is accepted.
  EXPECT_TRUE(world.addAgent(agentAt(1.31, 15.5)).ok());
  EXPECT_TRUE(world.addAgent(agentAt(5.5 + 0.61, 5.5)).ok());
  EXPECT_TRUE(world.addAgent(agentAt(12.5 - 0.5 - 0.31, 5.5)).ok());
  EXPECT_EQ(world.agentCount(), 6u);
}

TEST(NavWorldAddAgent, RefusesAPoseOutsideTheMap) {
  const std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(12));
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  // Outside the map is blocked (conventions 2), however far out: beyond the physics
  // scene's boundary frame (as thick as the map's larger side) as well as on it.
  const Vec2 outside[] = {{-5.0, -5.0}, {6.0, 12.2}, {100.0, 6.0}, {6.0, -30.0}, {-1e6, 1e6}};
  for (const Vec2 p : outside) {
    Result<AgentId> out = world.addAgent(agentAt(p.x, p.y));
    EXPECT_FALSE(out.ok()) << "addAgent at " << p.x << ", " << p.y;
    if (!out.ok()) {
      EXPECT_EQ(out.code(), ErrorCode::BadArgument);
    }
  }
  EXPECT_EQ(world.agentCount(), 0u);
  // Nor may an agent be teleported there (a fresh world: no agent left outside above).
  SGRL_MAKE_WORLD(other, asset);
  Result<AgentId> inside = other.addAgent(agentAt(6.5, 6.5));
  ASSERT_TRUE(inside.ok()) << inside.message();
  for (const Vec2 p : outside) {
    Result<AgentStatus> out = other.teleport(*inside, {p.x, p.y, 0.0});
    EXPECT_FALSE(out.ok()) << "teleport to " << p.x << ", " << p.y;
  }
  EXPECT_TRUE(sameBits(stateOf(other, *inside).pose, RobotPose{6.5, 6.5, 0.0}));
}

TEST(NavWorldAddAgent, RefusesInvalidRobotSettingsNamingTheField) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  struct Case {
    const char* field;
    void (*spoil)(RobotSettings&);
  };
  const Case cases[] = {
      {"radius", [](RobotSettings& r) { r.radius = 0.0; }},
      {"radius", [](RobotSettings& r) { r.radius = -0.3; }},
      {"radius", [](RobotSettings& r) { r.radius = kNaN; }},
      {"wheelRadius", [](RobotSettings& r) { r.wheelRadius = 0.0; }},
      {"trackWidth", [](RobotSettings& r) { r.trackWidth = -1.0; }},
      {"decisionInterval", [](RobotSettings& r) { r.decisionInterval = kInf; }},
  };
  for (const Case& c : cases) {
    AgentDef def = agentAt(3.5, 3.5);
    c.spoil(def.robot);
    Result<AgentId> added = world.addAgent(def);
    ASSERT_FALSE(added.ok()) << c.field;
    EXPECT_EQ(added.code(), ErrorCode::BadArgument) << added.message();
    EXPECT_TRUE(contains(added.message(), c.field)) << added.message();
  }
  EXPECT_EQ(world.agentCount(), 0u);
}

TEST(NavWorldAddAgent, TheDecisionIntervalMustBeAWholeNumberOfFixedSteps) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);  // fixed step 0.1 s
  for (double interval : {0.45, 0.15, 0.55, 0.05}) {
    AgentDef def = agentAt(3.5, 3.5);
    def.robot.decisionInterval = interval;
    if (interval < def.robot.integrationStep) def.robot.integrationStep = interval;
    Result<AgentId> added = world.addAgent(def);
    ASSERT_FALSE(added.ok()) << "decision interval " << interval << " s with 0.1 s fixed steps";
    EXPECT_EQ(added.code(), ErrorCode::BadArgument);
    EXPECT_TRUE(contains(added.message(), "decisionInterval")) << added.message();
  }
  EXPECT_EQ(world.agentCount(), 0u);
  // Whole numbers written as decimals (0.3 / 0.1 = 2.9999999999999996 in doubles) are whole.
  double x = 3.5;
  for (double interval : {0.1, 0.2, 0.3, 0.5, 0.7, 1.0}) {
    AgentDef def = agentAt(x, 3.5);
    x += 2.0;
    def.robot.decisionInterval = interval;
    Result<AgentId> added = world.addAgent(def);
    EXPECT_TRUE(added.ok()) << "decision interval " << interval << ": " << (added.ok() ? "" : added.message());
  }

  // With 0.25 s fixed steps, 0.5 s is two steps and 0.3 s is not whole.
  NavWorldDef coarse;
  coarse.fixedStepSeconds = 0.25;
  SGRL_MAKE_WORLD(coarseWorld, asset, coarse);
  AgentDef two = agentAt(3.5, 3.5);
  two.robot.integrationStep = 0.25;
  EXPECT_TRUE(coarseWorld.addAgent(two).ok());
  AgentDef notWhole = agentAt(5.5, 3.5);
  notWhole.robot.integrationStep = 0.25;
  notWhole.robot.decisionInterval = 0.3;
  Result<AgentId> refused = coarseWorld.addAgent(notWhole);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(contains(refused.message(), "decisionInterval")) << refused.message();
}

TEST(NavWorldAddAgent, RefusesBadArbitrationSettingsAndNonFinitePoses) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  AgentDef safe = agentAt(3.5, 3.5);
  safe.arbitration.safeDistance = -1.0;
  Result<AgentId> a = world.addAgent(safe);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(a.message(), "safeDistance")) << a.message();
  AgentDef tolerance = agentAt(3.5, 3.5);
  tolerance.arbitration.finalGoalTolerance = kNaN;
  Result<AgentId> b = world.addAgent(tolerance);
  ASSERT_FALSE(b.ok());
  EXPECT_TRUE(contains(b.message(), "finalGoalTolerance")) << b.message();
  for (const double seconds : {-1.0, kNaN, kInf}) {
    AgentDef def = agentAt(3.5, 3.5);
    def.stuckSeconds = seconds;
    Result<AgentId> d = world.addAgent(def);
    ASSERT_FALSE(d.ok()) << seconds;
    EXPECT_TRUE(contains(d.message(), "stuckSeconds")) << d.message();
  }
  for (const RobotPose pose : {RobotPose{kNaN, 3.5, 0.0}, RobotPose{3.5, kInf, 0.0}, RobotPose{3.5, 3.5, kNaN}}) {
    AgentDef def;
    def.pose = pose;
    Result<AgentId> c = world.addAgent(def);
    ASSERT_FALSE(c.ok()) << str(pose);
    EXPECT_EQ(c.code(), ErrorCode::BadArgument);
  }
  EXPECT_EQ(world.agentCount(), 0u);
  EXPECT_EQ(world.scene().bodyCount(), 0u);
}

TEST(NavWorldAddAgent, RefusesBadObstacleShapesAndPlacements) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const ObstacleShape bad[] = {BoxShape{0.0, 0.5}, BoxShape{0.5, -1.0}, CircleShape{0.0}, CircleShape{kNaN},
                               PolygonShape{{{0, 0}, {1, 0}}}};
  for (const ObstacleShape& shape : bad) {
    Result<ObstacleId> o = world.addObstacle(shape, {{10.5, 5.5}, 0.0});
    ASSERT_FALSE(o.ok());
    EXPECT_EQ(o.code(), ErrorCode::BadArgument) << o.message();
  }
  Result<ObstacleId> nanAngle = world.addObstacle(BoxShape{}, {{10.5, 5.5}, kNaN});
  EXPECT_FALSE(nanAngle.ok());
  EXPECT_EQ(world.obstacleCount(), 0u);
  Result<ObstacleId> good = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 5.5}, 0.0});
  ASSERT_TRUE(good.ok());
  Status badMove = world.moveObstacle(*good, {{kInf, 5.5}, 0.0});
  ASSERT_FALSE(badMove.ok());
  EXPECT_EQ(badMove.code(), ErrorCode::BadArgument);
  // A refused move leaves it where it was.
  EXPECT_TRUE(world.scene().overlapsDisk({10.5, 5.5}, 0.1));
}

// ------------------------------------------------------------------- def and create

TEST(NavWorldDef, ValidateNamesTheBadFieldItsValueAndLimits) {
  EXPECT_TRUE(NavWorldDef{}.validate().ok());
  struct Case {
    const char* field;
    const char* value;  // text the message should show, or "" to skip
    void (*spoil)(NavWorldDef&);
  };
  const Case cases[] = {
      {"fixedStepSeconds", "0", [](NavWorldDef& d) { d.fixedStepSeconds = 0.0; }},
      {"fixedStepSeconds", "-0.1", [](NavWorldDef& d) { d.fixedStepSeconds = -0.1; }},
      {"fixedStepSeconds", "", [](NavWorldDef& d) { d.fixedStepSeconds = kNaN; }},
      {"fixedStepSeconds", "", [](NavWorldDef& d) { d.fixedStepSeconds = kInf; }},
      {"maxFixedStepsPerCall", "0", [](NavWorldDef& d) { d.maxFixedStepsPerCall = 0; }},
      {"maxFixedStepsPerCall", "-3", [](NavWorldDef& d) { d.maxFixedStepsPerCall = -3; }},
      {"snapRadius", "-1", [](NavWorldDef& d) { d.snapRadius = -1; }},
      {"snapRadius", "65", [](NavWorldDef& d) { d.snapRadius = 65; }},
  };
  for (const Case& c : cases) {
    NavWorldDef def;
    c.spoil(def);
    const Status s = def.validate();
    ASSERT_FALSE(s.ok()) << c.field << " " << c.value;
    EXPECT_EQ(s.code(), ErrorCode::BadArgument);
    EXPECT_TRUE(contains(s.message(), c.field)) << s.message();
    if (*c.value != '\0') {
      EXPECT_TRUE(contains(s.message(), c.value)) << s.message();
    }
  }
  // The limits themselves are allowed.
  NavWorldDef edges;
  edges.snapRadius = 0;
  edges.maxFixedStepsPerCall = 1;
  EXPECT_TRUE(edges.validate().ok()) << edges.validate().message();
  edges.snapRadius = 64;
  EXPECT_TRUE(edges.validate().ok()) << edges.validate().message();
  edges.fixedStepSeconds = 0.5;
  EXPECT_TRUE(edges.validate().ok()) << edges.validate().message();
  // The snapRadius message names its limits.
  NavWorldDef far;
  far.snapRadius = 65;
  EXPECT_TRUE(contains(far.validate().message(), "64")) << far.validate().message();
}

TEST(NavWorldCreate, RefusesANullAssetABadDefAndAnAssetWithoutPolicies) {
  Result<NavWorld> none = NavWorld::create(nullptr);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.code(), ErrorCode::BadArgument);

  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  NavWorldDef bad;
  bad.maxFixedStepsPerCall = 0;
  Result<NavWorld> badDef = NavWorld::create(asset, bad);
  ASSERT_FALSE(badDef.ok());
  EXPECT_EQ(badDef.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(badDef.message(), "maxFixedStepsPerCall")) << badDef.message();

  Result<NavWorld> empty = NavWorld::create(std::make_shared<const NavAsset>());
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.code(), ErrorCode::BadArgument);

  // A good one keeps the asset alive and reports its def.
  NavWorldDef def;
  def.maxFixedStepsPerCall = 7;
  std::shared_ptr<const NavAsset> local = assetFromRows(openRoomRows(12));
  ASSERT_NE(local, nullptr);
  const NavAsset* raw = local.get();
  Result<NavWorld> world = NavWorld::create(std::move(local), def);
  ASSERT_TRUE(world.ok()) << world.message();
  EXPECT_EQ(&world->asset(), raw);
  EXPECT_EQ(world->def().maxFixedStepsPerCall, 7);
  EXPECT_EQ(world->asset().grid().width(), 12);  // alive although `local` let go
  EXPECT_EQ(world->simulatedSeconds(), 0.0);
  EXPECT_EQ(world->scene().gridWidth(), 12);
}

TEST(NavWorldNames, StatusAndEventKindNames) {
  EXPECT_STREQ(agentStatusName(AgentStatus::Idle), "idle");
  EXPECT_STREQ(agentStatusName(AgentStatus::Moving), "moving");
  EXPECT_STREQ(agentStatusName(AgentStatus::Arrived), "arrived");
  EXPECT_STREQ(agentStatusName(AgentStatus::Unreachable), "unreachable");
  EXPECT_STREQ(agentStatusName(AgentStatus::Stuck), "stuck");
  EXPECT_STREQ(navEventKindName(NavEventKind::SubgoalReached), "subgoal reached");
  EXPECT_STREQ(navEventKindName(NavEventKind::GoalReached), "goal reached");
  EXPECT_STREQ(navEventKindName(NavEventKind::PathNotFound), "path not found");
  EXPECT_STREQ(navEventKindName(NavEventKind::BlockedMove), "blocked move");
  EXPECT_STREQ(navEventKindName(NavEventKind::Replanned), "replanned");
  EXPECT_STREQ(navEventKindName(NavEventKind::Stuck), "stuck");
}

}  // namespace
}  // namespace sgrl::test
