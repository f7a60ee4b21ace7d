// setGoal against NavAsset::findPath (an independent query of the same asset), snapping,
// unreachable goals and PathNotFound, arrival across the office and its events,
// remainingDistance, clearGoal and teleport.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

/// The independent query: the asset's own findPath between the cells of two points.
GridPath assetPath(const NavAsset& asset, Vec2 from, Vec2 to, int snapRadius = kDefaultSnapRadius) {
  NavQueryWorkspace workspace;
  GridPath path;
  path.status =
      asset.findPath(asset.grid().worldToCell(from), asset.grid().worldToCell(to), workspace, path, snapRadius);
  return path;
}

/// The plan and the agent's subgoals are the asset's path: the waypoints after the start
/// as cell centres, the last one replaced by the goal point (or the snapped goal's centre).
void expectPlanIsTheAssetPath(const NavWorld& world, AgentId id, const GoalPlan& plan, Vec2 goal) {
  const NavAsset& asset = world.asset();
  const AgentState s = stateOf(world, id);
  const GridPath path = assetPath(asset, at(s.pose), goal, world.def().snapRadius);
  ASSERT_EQ(path.status, PathStatus::Found);
  EXPECT_EQ(plan.pathStatus, PathStatus::Found);
  EXPECT_EQ(plan.status, AgentStatus::Moving);
  EXPECT_EQ(plan.startSnapped, path.startSnapped);
  EXPECT_EQ(plan.goalSnapped, path.goalSnapped);
  const Vec2 expectedGoal = path.goalSnapped ? asset.grid().cellCenter(path.goal.x, path.goal.y) : goal;
  EXPECT_EQ(plan.goal, expectedGoal);
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(plan.subgoalCount, path.waypoints.size() - 1);
  ASSERT_EQ(s.subgoals.size(), plan.subgoalCount);
  if (!path.startSnapped) {
    for (std::size_t i = 0; i + 1 < s.subgoals.size(); ++i) {
      const Cell c = path.waypoints[i + 1];
      EXPECT_EQ(s.subgoals[i], asset.grid().cellCenter(c.x, c.y)) << "subgoal " << i;
    }
  }
  EXPECT_EQ(s.subgoals.back(), expectedGoal);
  // Length of the subgoal sequence from the pose: the straight segments between them.
  const double along = remainingAlong(at(s.pose), s.subgoals, 0);
  EXPECT_NEAR(plan.pathLength, along, 1e-9 * along);
  EXPECT_NEAR(s.remainingDistance, along, 1e-9 * along);
  // The grid path is the octile length of the same corners, cell centres to cell centres:
  // never shorter than the straight segments through them (up to the offsets of the ends).
  const double ends = dist(at(s.pose), asset.grid().cellCenter(path.start.x, path.start.y)) +
                      dist(expectedGoal, asset.grid().cellCenter(path.goal.x, path.goal.y));
  EXPECT_LE(plan.pathLength, path.length * asset.grid().cellSize() + ends + 1e-9);
  EXPECT_GE(plan.pathLength + 1e-9, dist(at(s.pose), expectedGoal));
  EXPECT_EQ(s.status, AgentStatus::Moving);
  EXPECT_EQ(s.subgoalIndex, 0u);
  EXPECT_EQ(s.decisions, 0u);
  EXPECT_EQ(s.blockedMoves, 0u);
}

TEST(NavWorldGoal, SetGoalPlansTheSubgoalsOfNavAssetFindPath) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  struct Query {
    Vec2 from, to;
  };
  // Room to room across the office; goals off the cell centres are kept as given.
  const Query queries[] = {
      {{3.5, 3.5}, {46.3, 46.6}},   {{16.5, 18.5}, {5.5, 44.5}}, {{44.5, 5.5}, {15.5, 35.5}},
      {{24.5, 44.5}, {32.5, 17.5}}, {{5.5, 25.5}, {44.5, 25.5}},
  };
  for (const Query& q : queries) {
    SCOPED_TRACE(::testing::Message() << q.from.x << "," << q.from.y << " -> " << q.to.x << "," << q.to.y);
    Result<AgentId> id = world.addAgent(agentAt(q.from.x, q.from.y));
    ASSERT_TRUE(id.ok()) << id.message();
    Result<GoalPlan> plan = world.setGoal(*id, q.to);
    ASSERT_TRUE(plan.ok()) << plan.message();
    EXPECT_FALSE(plan->startSnapped);
    EXPECT_FALSE(plan->goalSnapped);
    expectPlanIsTheAssetPath(world, *id, *plan, q.to);
    ASSERT_TRUE(world.removeAgent(*id).ok());
  }
}

TEST(NavWorldGoal, SnappedStartsAndGoalsAreReported) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  // (1.5, 5.5) is free on the map but an alert cell (1 cell from the wall) on the
  // planning grid; (48.5, 45.5) likewise by the east wall.
  ASSERT_TRUE(asset->grid().free(1, 5));
  ASSERT_TRUE(asset->planningGrid().blocked(1, 5));
  ASSERT_TRUE(asset->grid().free(48, 45));
  ASSERT_TRUE(asset->planningGrid().blocked(48, 45));

  Result<AgentId> nearWall = world.addAgent(agentAt(1.5, 5.5));
  ASSERT_TRUE(nearWall.ok()) << nearWall.message();
  Result<GoalPlan> startSnap = world.setGoal(*nearWall, {16.5, 16.5});
  ASSERT_TRUE(startSnap.ok()) << startSnap.message();
  EXPECT_TRUE(startSnap->startSnapped);
  EXPECT_FALSE(startSnap->goalSnapped);
  expectPlanIsTheAssetPath(world, *nearWall, *startSnap, {16.5, 16.5});

  Result<AgentId> inRoom = world.addAgent(agentAt(31.5, 32.5));
  ASSERT_TRUE(inRoom.ok());
  Result<GoalPlan> goalSnap = world.setGoal(*inRoom, {48.5, 45.5});
  ASSERT_TRUE(goalSnap.ok()) << goalSnap.message();
  EXPECT_FALSE(goalSnap->startSnapped);
  EXPECT_TRUE(goalSnap->goalSnapped);
  const std::optional<Cell> snapped = snapToFreeCell(asset->planningGrid(), {48, 45}, kDefaultSnapRadius);
  ASSERT_TRUE(snapped.has_value());
  EXPECT_EQ(goalSnap->goal, asset->grid().cellCenter(snapped->x, snapped->y));
  expectPlanIsTheAssetPath(world, *inRoom, *goalSnap, {48.5, 45.5});
}

/// Steps once and expects one PathNotFound for id (with its user data) and no motion.
void expectPathNotFoundNextStep(NavWorld& world, AgentId id, std::uint64_t userData) {
  const AgentState before = stateOf(world, id);
  stepOnce(world);
  const std::vector<NavEvent> events = copyEvents(world);
  int found = 0;
  for (const NavEvent& e : events)
    if (e.agent == id) {
      EXPECT_EQ(e.kind, NavEventKind::PathNotFound) << navEventKindName(e.kind);
      EXPECT_EQ(e.userData, userData);
      ++found;
    }
  EXPECT_EQ(found, 1) << "PathNotFound events for the agent in the step after setGoal";
  // Once only, and the agent stays put.
  for (int i = 0; i < 10; ++i) {
    stepOnce(world);
    for (const NavEvent& e : copyEvents(world))
      EXPECT_FALSE(e.agent == id) << "later event " << navEventKindName(e.kind) << " for the unreachable agent";
    for (const AgentId& m : copyMoved(world)) EXPECT_FALSE(m == id) << "the unreachable agent moved";
  }
  const AgentState after = stateOf(world, id);
  EXPECT_TRUE(sameBits(after.pose, before.pose)) << str(before.pose) << " -> " << str(after.pose);
  EXPECT_EQ(after.status, AgentStatus::Unreachable);
  EXPECT_EQ(after.velocity.linear, 0.0);
  EXPECT_EQ(after.velocity.angular, 0.0);
}

TEST(NavWorldGoal, AGoalBlockedBeyondTheSnapRadiusIsUnreachable) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5, 0.0, 9));
  ASSERT_TRUE(id.ok());
  // Far outside the map: no free cell within 3 cells.
  Result<GoalPlan> outside = world.setGoal(*id, {-10.0, -10.0});
  ASSERT_TRUE(outside.ok()) << outside.message();
  EXPECT_EQ(outside->status, AgentStatus::Unreachable);
  EXPECT_EQ(outside->pathStatus, PathStatus::GoalBlocked);
  EXPECT_EQ(assetPath(*asset, {3.5, 3.5}, {-10.0, -10.0}).status, PathStatus::GoalBlocked);
  EXPECT_EQ(stateOf(world, *id).status, AgentStatus::Unreachable);
  expectPathNotFoundNextStep(world, *id, 9);

  // A moving agent given an unreachable goal stops where it is.
  ASSERT_TRUE(world.setGoal(*id, {46.5, 46.5}).ok());
  for (int i = 0; i < 7; ++i) stepOnce(world);
  ASSERT_NE(stateOf(world, *id).velocity.linear, 0.0);
  Result<GoalPlan> away = world.setGoal(*id, {-10.0, -10.0});
  ASSERT_TRUE(away.ok()) << away.message();
  EXPECT_EQ(away->status, AgentStatus::Unreachable);
  expectPathNotFoundNextStep(world, *id, 9);

  // A goal in the middle of a 9 x 9 block of wall: 4 cells from free space.
  std::vector<std::string> rows = openRoomRows(24);
  for (int r = 7; r < 16; ++r)
    for (int c = 7; c < 16; ++c) rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = '@';
  const std::shared_ptr<const NavAsset> block = assetFromRows(rows);
  ASSERT_NE(block, nullptr);
  SGRL_MAKE_WORLD(blockWorld, block);
  Result<AgentId> b = blockWorld.addAgent(agentAt(3.5, 3.5, 0.0, 4));
  ASSERT_TRUE(b.ok()) << b.message();
  Result<GoalPlan> inBlock = blockWorld.setGoal(*b, {11.5, 11.5});
  ASSERT_TRUE(inBlock.ok()) << inBlock.message();
  EXPECT_EQ(inBlock->status, AgentStatus::Unreachable);
  EXPECT_EQ(inBlock->pathStatus, PathStatus::GoalBlocked);
  expectPathNotFoundNextStep(blockWorld, *b, 4);
}

TEST(NavWorldGoal, TheWorldsSnapRadiusIsTheOneUsed) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  NavWorldDef def;
  def.snapRadius = 0;
  SGRL_MAKE_WORLD(world, asset, def);
  Result<AgentId> id = world.addAgent(agentAt(31.5, 32.5, 0.0, 5));
  ASSERT_TRUE(id.ok());
  // The alert cell a radius of 3 snaps from (previous test) cannot be snapped with 0.
  Result<GoalPlan> plan = world.setGoal(*id, {48.5, 45.5});
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_EQ(plan->status, AgentStatus::Unreachable);
  EXPECT_EQ(plan->pathStatus, PathStatus::GoalBlocked);
  expectPathNotFoundNextStep(world, *id, 5);
  // Nor a start in an alert cell.
  Result<AgentId> nearWall = world.addAgent(agentAt(1.5, 5.5, 0.0, 6));
  ASSERT_TRUE(nearWall.ok());
  Result<GoalPlan> start = world.setGoal(*nearWall, {16.5, 16.5});
  ASSERT_TRUE(start.ok()) << start.message();
  EXPECT_EQ(start->status, AgentStatus::Unreachable);
  EXPECT_EQ(start->pathStatus, PathStatus::StartBlocked);
  expectPathNotFoundNextStep(world, *nearWall, 6);
}

TEST(NavWorldGoal, DisconnectedRoomsAreUnreachableUntilAGoalInTheSameRoom) {
  const std::shared_ptr<const NavAsset> asset = assetFromRows(twoRoomsRows());
  ASSERT_NE(asset, nullptr);
  ASSERT_TRUE(asset->planningGrid().free(4, 4));
  ASSERT_TRUE(asset->planningGrid().free(15, 4));
  EXPECT_EQ(assetPath(*asset, {4.5, 4.5}, {15.5, 4.5}).status, PathStatus::Unreachable);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(4.5, 4.5, 0.0, 3));
  ASSERT_TRUE(id.ok()) << id.message();
  Result<GoalPlan> plan = world.setGoal(*id, {15.5, 4.5});
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_EQ(plan->status, AgentStatus::Unreachable);
  EXPECT_EQ(plan->pathStatus, PathStatus::Unreachable);
  EXPECT_EQ(plan->subgoalCount, 0u);
  EXPECT_TRUE(stateOf(world, *id).subgoals.empty());
  expectPathNotFoundNextStep(world, *id, 3);
  // A reachable goal afterwards plans and moves.
  Result<GoalPlan> again = world.setGoal(*id, {7.5, 6.5});
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_EQ(again->status, AgentStatus::Moving);
  const RobotPose before = stateOf(world, *id).pose;
  stepOnce(world);
  EXPECT_FALSE(sameBits(stateOf(world, *id).pose, before));
}

TEST(NavWorldGoal, AGoalWithinTheFinalToleranceIsArrivedAtOnce) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(5.5, 5.5));
  ASSERT_TRUE(id.ok());
  Result<GoalPlan> plan = world.setGoal(*id, {5.7, 5.6});
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_EQ(plan->status, AgentStatus::Arrived);
  EXPECT_EQ(stateOf(world, *id).status, AgentStatus::Arrived);
  int goalEvents = 0;
  for (int i = 0; i < 10; ++i) {
    stepOnce(world);
    for (const NavEvent& e : copyEvents(world)) goalEvents += e.kind == NavEventKind::GoalReached ? 1 : 0;
    EXPECT_TRUE(copyMoved(world).empty());
  }
  EXPECT_EQ(goalEvents, 1) << "GoalReached: exactly once per setGoal, also when already there";
  EXPECT_TRUE(sameBits(stateOf(world, *id).pose, RobotPose{5.5, 5.5, 0.0}));
  // Another goal there: once more.
  Result<GoalPlan> again = world.setGoal(*id, {5.4, 5.5});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->status, AgentStatus::Arrived);
  for (int i = 0; i < 5; ++i) {
    stepOnce(world);
    for (const NavEvent& e : copyEvents(world)) goalEvents += e.kind == NavEventKind::GoalReached ? 1 : 0;
  }
  EXPECT_EQ(goalEvents, 2);
}

TEST(NavWorldGoal, ArrivesAcrossTheOfficeAndReportsEachSubgoalAndTheGoalOnce) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const Vec2 goal{46.5, 46.5};
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5, 0.0, 77));
  ASSERT_TRUE(id.ok()) << id.message();
  Result<GoalPlan> plan = world.setGoal(*id, goal);
  ASSERT_TRUE(plan.ok()) << plan.message();
  ASSERT_EQ(plan->status, AgentStatus::Moving);
  const std::vector<Vec2> subgoals = stateOf(world, *id).subgoals;
  ASSERT_GE(subgoals.size(), 3u) << "the office path turns several corners";
  ASSERT_EQ(subgoals.back(), goal);

  // The path is ~74 units; at 0.25-0.5 units/s that is 150-300 s. Allow 400 s.
  const int kMaxSteps = 4000;
  std::vector<std::size_t> subgoalEvents;
  int goalEvents = 0;
  int arrivedStep = -1;
  std::size_t blockedEvents = 0;
  std::vector<double> remaining{stateOf(world, *id).remainingDistance};
  RobotPose arrivedPose{};
  for (int k = 1; k <= kMaxSteps; ++k) {
    stepOnce(world);
    ASSERT_NEAR(world.simulatedSeconds(), k * 0.1, 1e-9);
    for (const NavEvent& e : copyEvents(world)) {
      EXPECT_EQ(e.agent, *id);
      EXPECT_EQ(e.userData, 77u);
      switch (e.kind) {
        case NavEventKind::SubgoalReached: subgoalEvents.push_back(e.subgoalIndex); break;
        case NavEventKind::GoalReached:
          ++goalEvents;
          EXPECT_EQ(arrivedStep < 0 ? k : arrivedStep, k) << "GoalReached again after arriving";
          break;
        case NavEventKind::BlockedMove: ++blockedEvents; break;
        case NavEventKind::PathNotFound: ADD_FAILURE() << "PathNotFound for a reachable goal"; break;
        case NavEventKind::Replanned:
          ADD_FAILURE() << "re-planned at step " << k << " (no progress for 10 s) at " << str(stateOf(world, *id).pose);
          break;
        case NavEventKind::Stuck: ADD_FAILURE() << "stuck at step " << k; break;
      }
    }
    const AgentState s = stateOf(world, *id);
    if (s.status == AgentStatus::Moving) {
      ASSERT_LT(s.subgoalIndex, s.subgoals.size());
      const double expected = remainingAlong(at(s.pose), s.subgoals, s.subgoalIndex);
      ASSERT_NEAR(s.remainingDistance, expected, 1e-9 * std::max(1.0, expected)) << "step " << k;
      if (k % 100 == 0) remaining.push_back(s.remainingDistance);
    } else if (arrivedStep < 0) {
      ASSERT_EQ(s.status, AgentStatus::Arrived) << agentStatusName(s.status) << " at step " << k;
      arrivedStep = k;
      arrivedPose = s.pose;
      EXPECT_EQ(goalEvents, 1) << "GoalReached comes with the step that arrives";
    }
    if (arrivedStep > 0 && k >= arrivedStep + 50) break;  // keep stepping a while after arriving
  }
  std::printf("office crossing: arrived after %.1f s, path %.2f units, %zu subgoals, %zu blocked moves\n",
              arrivedStep * 0.1, plan->pathLength, subgoals.size(), blockedEvents);
  ASSERT_GT(arrivedStep, 0) << "not arrived within " << kMaxSteps * 0.1 << " s; at " << str(stateOf(world, *id).pose);
  const AgentState s = stateOf(world, *id);
  EXPECT_EQ(s.status, AgentStatus::Arrived);
  EXPECT_EQ(goalEvents, 1);
  EXPECT_LT(dist(at(s.pose), goal), 0.5);
  EXPECT_EQ(s.subgoalIndex, s.subgoals.size());
  EXPECT_LT(s.remainingDistance, 0.5);
  EXPECT_GE(s.remainingDistance, 0.0);
  EXPECT_TRUE(sameBits(s.pose, arrivedPose)) << "moved after arriving";
  EXPECT_EQ(s.velocity.linear, 0.0);
  EXPECT_EQ(s.velocity.angular, 0.0);
  EXPECT_EQ(s.blockedMoves, blockedEvents);
  // A decision at least every 5 fixed steps while moving.
  EXPECT_GE(s.decisions, static_cast<std::size_t>(arrivedStep / 5));
  EXPECT_LE(s.actionChanges, s.decisions);
  // Every intermediate subgoal once, in order: 0, 1, 2, ..., n - 2.
  std::vector<std::size_t> expectedIndices(subgoals.size() - 1);
  for (std::size_t i = 0; i < expectedIndices.size(); ++i) expectedIndices[i] = i;
  EXPECT_EQ(subgoalEvents, expectedIndices);
  // The remaining distance goes down overall: every sample of the last quarter is below
  // every sample of the first quarter, and the start is the plan's length.
  ASSERT_GE(remaining.size(), 4u);
  EXPECT_NEAR(remaining.front(), plan->pathLength, 1e-9 * plan->pathLength);
  const std::size_t q = remaining.size() / 4;
  const double firstQuarterMin = *std::min_element(remaining.begin(), remaining.begin() + static_cast<long>(q) + 1);
  const double lastQuarterMax = *std::max_element(remaining.end() - static_cast<long>(q) - 1, remaining.end());
  EXPECT_LT(lastQuarterMax, firstQuarterMin);
}

TEST(NavWorldGoal, ANewGoalReplacesThePlanAndTheCounters) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(id.ok());
  ASSERT_TRUE(world.setGoal(*id, {46.5, 46.5}).ok());
  for (int i = 0; i < 30; ++i) stepOnce(world);
  ASSERT_GT(stateOf(world, *id).decisions, 0u);
  Result<GoalPlan> plan = world.setGoal(*id, {16.5, 18.5});
  ASSERT_TRUE(plan.ok()) << plan.message();
  expectPlanIsTheAssetPath(world, *id, *plan, {16.5, 18.5});
  for (int i = 0; i < 5; ++i) {
    stepOnce(world);
    for (const NavEvent& e : copyEvents(world)) EXPECT_NE(e.kind, NavEventKind::GoalReached);
  }
  EXPECT_EQ(stateOf(world, *id).subgoals.back(), (Vec2{16.5, 18.5}));
}

TEST(NavWorldGoal, ClearGoalStopsTheAgentWhereItIs) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5));
  Result<AgentId> other = world.addAgent(agentAt(16.5, 4.5));
  ASSERT_TRUE(id.ok() && other.ok());
  ASSERT_TRUE(world.setGoal(*id, {46.5, 46.5}).ok());
  ASSERT_TRUE(world.setGoal(*other, {4.5, 18.5}).ok());
  for (int i = 0; i < 20; ++i) stepOnce(world);
  const RobotPose stopped = stateOf(world, *id).pose;
  ASSERT_FALSE(sameBits(stopped, RobotPose{3.5, 3.5, 0.0})) << "it should have moved before the clear";
  ASSERT_TRUE(world.clearGoal(*id).ok());
  AgentState s = stateOf(world, *id);
  EXPECT_EQ(s.status, AgentStatus::Idle);
  EXPECT_TRUE(sameBits(s.pose, stopped));
  for (int i = 0; i < 30; ++i) {
    stepOnce(world);
    for (const AgentId& m : copyMoved(world)) EXPECT_FALSE(m == *id) << "the idle agent moved";
    for (const NavEvent& e : copyEvents(world)) EXPECT_FALSE(e.agent == *id) << navEventKindName(e.kind);
  }
  s = stateOf(world, *id);
  EXPECT_EQ(s.status, AgentStatus::Idle);
  EXPECT_TRUE(sameBits(s.pose, stopped));
  EXPECT_EQ(s.velocity.linear, 0.0);
  EXPECT_EQ(s.velocity.angular, 0.0);
  // The other agent kept going.
  EXPECT_EQ(stateOf(world, *other).status, AgentStatus::Moving);
  // Clearing again is fine; a goal starts it again.
  EXPECT_TRUE(world.clearGoal(*id).ok());
  ASSERT_TRUE(world.setGoal(*id, {46.5, 46.5}).ok());
  stepOnce(world);
  EXPECT_FALSE(sameBits(stateOf(world, *id).pose, stopped));
}

TEST(NavWorldTeleport, KeepsTheHandleAndTheGoalAndPlansAgain) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const Vec2 goal{46.5, 46.5};
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5, 0.0, 12));
  ASSERT_TRUE(id.ok());
  ASSERT_TRUE(world.setGoal(*id, goal).ok());
  for (int i = 0; i < 30; ++i) stepOnce(world);
  const RobotPose left = stateOf(world, *id).pose;
  const RobotPose target{31.5, 32.5, 1.0};
  Result<AgentStatus> status = world.teleport(*id, target);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(*status, AgentStatus::Moving);
  ASSERT_TRUE(world.isValid(*id));
  const AgentState s = stateOf(world, *id);
  EXPECT_TRUE(sameBits(s.pose, target)) << str(s.pose);
  EXPECT_TRUE(sameBits(s.previousPose, target)) << "no motion between: nothing to interpolate";
  EXPECT_EQ(s.status, AgentStatus::Moving);
  EXPECT_EQ(s.userData, 12u);
  // The new plan is the asset's path from the new pose to the same goal.
  const GridPath path = assetPath(*asset, at(target), goal);
  ASSERT_EQ(path.status, PathStatus::Found);
  ASSERT_EQ(s.subgoals.size(), path.waypoints.size() - 1);
  for (std::size_t i = 0; i + 1 < s.subgoals.size(); ++i)
    EXPECT_EQ(s.subgoals[i], asset->grid().cellCenter(path.waypoints[i + 1].x, path.waypoints[i + 1].y));
  EXPECT_EQ(s.subgoals.back(), goal);
  EXPECT_EQ(s.subgoalIndex, 0u);
  EXPECT_NEAR(s.remainingDistance, remainingAlong(at(target), s.subgoals, 0), 1e-9);
  // The scene's body went along.
  EXPECT_TRUE(world.scene().overlapsDisk({31.5, 32.5}, 0.1));
  EXPECT_FALSE(world.scene().overlapsDisk(at(left), 0.05)) << "the agent's body stayed behind at " << str(left);
  stepOnce(world);
  EXPECT_FALSE(sameBits(stateOf(world, *id).pose, target)) << "it drives on after the teleport";
}

TEST(NavWorldTeleport, RefusesOverlappingPosesAndChangesNothing) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5));
  Result<AgentId> other = world.addAgent(agentAt(16.5, 4.5));
  Result<ObstacleId> box = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 16.5}, 0.0});
  ASSERT_TRUE(id.ok() && other.ok() && box.ok());
  ASSERT_TRUE(world.setGoal(*id, {46.5, 46.5}).ok());
  for (int i = 0; i < 10; ++i) stepOnce(world);
  const AgentState before = stateOf(world, *id);
  struct Case {
    RobotPose pose;
    const char* names;
  };
  const Case cases[] = {
      {{0.5, 0.5, 0.0}, "map"},
      {{21.2, 5.5, 0.0}, "map"},
      {{16.5 + 0.5, 4.5, 0.0}, "agent"},
      {{10.5, 16.5 + 0.7, 0.0}, "obstacle"},
  };
  for (const Case& c : cases) {
    Result<AgentStatus> t = world.teleport(*id, c.pose);
    ASSERT_FALSE(t.ok()) << str(c.pose);
    EXPECT_EQ(t.code(), ErrorCode::BadArgument);
    EXPECT_TRUE(contains(t.message(), c.names)) << t.message();
    const AgentState s = stateOf(world, *id);
    EXPECT_TRUE(sameBits(s.pose, before.pose));
    EXPECT_EQ(s.status, AgentStatus::Moving);
    EXPECT_EQ(s.subgoals, before.subgoals);
    EXPECT_EQ(s.subgoalIndex, before.subgoalIndex);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Result<AgentStatus> bad = world.teleport(*id, {nan, 3.5, 0.0});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.code(), ErrorCode::BadArgument);
  // The agent may teleport onto the spot it occupies itself (it does not block itself).
  Result<AgentStatus> self = world.teleport(*id, {before.pose.x + 0.1, before.pose.y, before.pose.theta});
  EXPECT_TRUE(self.ok()) << (self.ok() ? "" : self.message());
}

TEST(NavWorldTeleport, AnIdleAgentStaysIdleWhereItWasPut) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> id = world.addAgent(agentAt(3.5, 3.5));
  ASSERT_TRUE(id.ok());
  Result<AgentStatus> status = world.teleport(*id, {44.5, 5.5, -2.0});
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(*status, AgentStatus::Idle);
  for (int i = 0; i < 10; ++i) stepOnce(world);
  const AgentState s = stateOf(world, *id);
  EXPECT_EQ(s.status, AgentStatus::Idle);
  EXPECT_TRUE(sameBits(s.pose, RobotPose{44.5, 5.5, -2.0}));
  // The old spot is free again: another agent fits there.
  EXPECT_TRUE(world.addAgent(agentAt(3.5, 3.5)).ok());
}

}  // namespace
}  // namespace sgrl::test
