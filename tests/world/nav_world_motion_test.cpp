// How agents move: decision timing and held actions, the kinematics of each fixed step,
// Figure 5's arbitration at each decision (predicted here from the scene's sensors and
// the asset's policies), blocked moves, movedAgents, a crowd that never overlaps
// anything (checked by the test's own geometry), and run-time obstacles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sgrl/mdp.h"
#include "sgrl/sensors.h"
#include "world_test_support.h"

namespace sgrl::test {
namespace {

void expectPoseNear(const RobotPose& got, const RobotPose& want, double tolerance, const std::string& where) {
  EXPECT_NEAR(got.x, want.x, tolerance) << where;
  EXPECT_NEAR(got.y, want.y, tolerance) << where;
  EXPECT_NEAR(wrapAngle(got.theta - want.theta), 0.0, tolerance) << where;
}

TEST(NavWorldMotion, DecidesOncePerIntervalHoldsTheActionAndIntegratesEachFixedStep) {
  const std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(30));
  ASSERT_NE(asset, nullptr);
  for (const int stepsPerDecision : {5, 3, 1}) {
    SCOPED_TRACE(::testing::Message() << stepsPerDecision << " fixed steps per decision");
    SGRL_MAKE_WORLD(world, asset);
    AgentDef def = agentAt(15.5, 15.5, 0.3);
    def.robot.decisionInterval = 0.1 * stepsPerDecision;
    Result<AgentId> id = world.addAgent(def);
    ASSERT_TRUE(id.ok()) << id.message();
    ASSERT_TRUE(world.setGoal(*id, {25.5, 25.5}).ok());
    EXPECT_FALSE(stateOf(world, *id).action.has_value()) << "no action before the first decision";
    std::size_t changes = 0;
    for (int k = 1; k <= 40; ++k) {
      const std::string where = "fixed step " + std::to_string(k);
      const AgentState before = stateOf(world, *id);
      stepOnce(world);
      const AgentState after = stateOf(world, *id);
      ASSERT_EQ(after.status, AgentStatus::Moving) << where;
      ASSERT_EQ(after.blockedMoves, 0u) << "nothing to hit in the middle of an open room";
      ASSERT_TRUE(after.action.has_value()) << where;
      EXPECT_EQ(after.decisions, static_cast<std::size_t>(1 + (k - 1) / stepsPerDecision)) << where;
      const bool decided = (k - 1) % stepsPerDecision == 0;
      if (!decided) {
        EXPECT_EQ(after.action, before.action) << where << ": the action is held for the interval";
      } else if (before.action && *before.action != *after.action) {
        ++changes;
      }
      EXPECT_EQ(after.actionChanges, changes) << where;
      // Far from everything (sensor range 5, walls 12 away): SA drives.
      EXPECT_EQ(after.mdp, MdpKind::SubgoalApproaching) << where;
      // One fixed step of the held action, integrated in closed form.
      const Twist expectedTwist = twist(wheelSpeeds(*after.action), def.robot);
      EXPECT_EQ(after.velocity.linear, expectedTwist.linear) << where;
      EXPECT_EQ(after.velocity.angular, expectedTwist.angular) << where;
      EXPECT_TRUE(sameBits(after.previousPose, before.pose)) << where;
      expectPoseNear(after.pose, stepPose(before.pose, *after.action, 0.1, def.robot), 1e-12, where);
    }
  }
}

/// What Figure 5 decides for an agent in state s on the world's scene as it is now.
struct Predicted {
  bool decides = false;
  MdpKind mdp = MdpKind::SubgoalApproaching;
  Action action = Action::Forward;
};

Predicted predictDecision(const NavWorld& world, const AgentState& s, bool useObstacleAvoidance,
                          const ArbitrationSettings& arbitration) {
  Predicted p;
  std::size_t index = s.subgoalIndex;
  while (index < s.subgoals.size() &&
         subgoalReached(dist(at(s.pose), s.subgoals[index]), index + 1 == s.subgoals.size(), arbitration))
    ++index;
  if (s.status != AgentStatus::Moving || index >= s.subgoals.size()) return p;
  p.decides = true;
  // The agent's own circle contains the rays' origin, so Box2D's rule already keeps the
  // sensors from seeing it; no body handle is needed.
  const RangeSensors sensors;
  const SensorReadings readings = sensors.read(world.scene(), s.pose);
  // Figure 5 with the release margin: OA that acted keeps acting up to D_sa + margin.
  const double sMin = *std::min_element(readings.begin(), readings.end());
  const bool oaActed = s.action.has_value() && s.mdp == MdpKind::ObstacleAvoiding;
  const double threshold = arbitration.safeDistance + (oaActed ? arbitration.releaseMargin : 0.0);
  p.mdp = useObstacleAvoidance && sMin < threshold ? MdpKind::ObstacleAvoiding : MdpKind::SubgoalApproaching;
  if (p.mdp == MdpKind::ObstacleAvoiding) {
    p.action = world.asset().oaPolicy().policy.greedyAction(readings, s.action).value();
  } else {
    const Vec2 g = s.subgoals[index];
    const double state[] = {dist(at(s.pose), g), signedAngleTo(s.pose.theta, g.x - s.pose.x, g.y - s.pose.y)};
    p.action = world.asset().saPolicy().policy.greedyAction(state, s.action).value();
  }
  return p;
}

TEST(NavWorldMotion, EachDecisionIsFigure5OnTheSceneAsItWasBeforeTheStep) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  struct Npc {
    Vec2 from, to;
    bool oa;
  };
  const Npc npcs[] = {
      {{3.5, 3.5}, {46.5, 46.5}, true},  {{5.5, 25.5}, {44.5, 25.5}, true},  {{44.5, 24.5}, {5.5, 24.5}, true},
      {{24.5, 5.5}, {24.5, 44.5}, true}, {{16.5, 18.5}, {5.5, 44.5}, false}, {{31.5, 32.5}, {44.5, 5.5}, true},
      {{20.5, 25.5}, {3.5, 3.5}, true},
  };
  ASSERT_TRUE(world.addObstacle(BoxShape{0.5, 0.5}, {{15.5, 25.5}, 0.0}).ok());
  std::vector<AgentId> ids;
  std::vector<bool> useOa;
  for (const Npc& n : npcs) {
    AgentDef def = agentAt(n.from.x, n.from.y);
    def.useObstacleAvoidance = n.oa;
    Result<AgentId> id = world.addAgent(def);
    ASSERT_TRUE(id.ok()) << id.message();
    Result<GoalPlan> plan = world.setGoal(*id, n.to);
    ASSERT_TRUE(plan.ok() && plan->status == AgentStatus::Moving);
    ids.push_back(*id);
    useOa.push_back(n.oa);
  }
  std::map<MdpKind, int> checked;
  for (int k = 1; k <= 300; ++k) {
    std::vector<AgentState> before;
    std::vector<Predicted> predicted;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      before.push_back(stateOf(world, ids[i]));
      predicted.push_back(predictDecision(world, before.back(), useOa[i], AgentDef{}.arbitration));
    }
    stepOnce(world);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const AgentState after = stateOf(world, ids[i]);
      ASSERT_LE(after.decisions, before[i].decisions + 1) << "agent " << i << " decided twice in one fixed step";
      if (after.decisions == before[i].decisions) continue;
      // A re-plan (stuck) may come before the decision in the same step: not predicted.
      if (after.replans != before[i].replans) continue;
      ASSERT_TRUE(predicted[i].decides) << "agent " << i << " decided at step " << k << " but had nothing to approach";
      ASSERT_TRUE(after.action.has_value());
      EXPECT_EQ(after.mdp, predicted[i].mdp) << "agent " << i << " at step " << k << " pose " << str(before[i].pose);
      EXPECT_EQ(*after.action, predicted[i].action)
          << "agent " << i << " at step " << k << " pose " << str(before[i].pose) << " ("
          << mdpKindName(predicted[i].mdp) << ")";
      if (!useOa[i]) {
        EXPECT_EQ(after.mdp, MdpKind::SubgoalApproaching) << "SA-only agent " << i;
      }
      ++checked[after.mdp];
    }
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("decisions checked: %d SA, %d OA\n", checked[MdpKind::SubgoalApproaching],
              checked[MdpKind::ObstacleAvoiding]);
  // Both policies were exercised.
  EXPECT_GT(checked[MdpKind::SubgoalApproaching], 50);
  EXPECT_GT(checked[MdpKind::ObstacleAvoiding], 5);
}

struct BlockedCase {
  const char* name;
  std::vector<std::string> rows;  // empty: the office
  std::vector<RobotPose> agents;
  std::vector<Vec2> goals;
  std::vector<std::pair<BoxShape, Placement>> boxes;
  BodyKind expected;
};

TEST(NavWorldMotion, ABlockedMoveIsNotTakenIsReportedAndTheAgentDecidesAgainNextStep) {
  const double pi = 3.141592653589793;
  std::vector<std::string> empty(10, std::string(10, '.'));
  // Each pose is 0.02 clear of what it faces: forward (0.05 per step) and both arcs
  // (0.025 per step, nearly straight) all overlap, so every fixed step is refused.
  const BlockedCase cases[] = {
      {"wall", {}, {{1.32, 25.5, pi}}, {{10.5, 25.5}}, {}, BodyKind::Map},
      {"boundary", empty, {{0.32, 5.5, pi}}, {{5.5, 5.5}}, {}, BodyKind::Boundary},
      {"obstacle",
       {},
       {{5.5, 25.5, 0.0}},
       {{10.5, 25.5}},
       {{BoxShape{0.5, 0.5}, {{6.32, 25.5}, 0.0}}},
       BodyKind::Obstacle},
      {"agent", {}, {{5.5, 25.5, 0.0}, {6.12, 25.5, pi}}, {{10.5, 25.5}, {2.5, 25.5}}, {}, BodyKind::Agent},
  };
  for (const BlockedCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::shared_ptr<const NavAsset> asset = c.rows.empty() ? officeAsset() : assetFromRows(c.rows);
    ASSERT_NE(asset, nullptr);
    SGRL_MAKE_WORLD(world, asset);
    for (const auto& [shape, placement] : c.boxes) ASSERT_TRUE(world.addObstacle(shape, placement).ok());
    std::vector<AgentId> ids;
    for (std::size_t i = 0; i < c.agents.size(); ++i) {
      AgentDef def;
      def.pose = c.agents[i];
      def.userData = 100 + i;
      Result<AgentId> id = world.addAgent(def);
      ASSERT_TRUE(id.ok()) << id.message();
      Result<GoalPlan> plan = world.setGoal(*id, c.goals[i]);
      ASSERT_TRUE(plan.ok()) << plan.message();
      ASSERT_EQ(plan->status, AgentStatus::Moving);
      ids.push_back(*id);
    }
    for (std::size_t k = 1; k <= 10; ++k) {
      stepOnce(world);
      EXPECT_TRUE(copyMoved(world).empty()) << "step " << k;
      const std::vector<NavEvent> events = copyEvents(world);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        int blocked = 0;
        for (const NavEvent& e : events)
          if (e.agent == ids[i] && e.kind == NavEventKind::BlockedMove) {
            ++blocked;
            EXPECT_EQ(e.blockedBy, c.expected) << "reported " << kindName(e.blockedBy) << " at step " << k;
            EXPECT_EQ(e.userData, 100 + i);
          }
        EXPECT_EQ(blocked, 1) << "agent " << i << " step " << k;
        const AgentState s = stateOf(world, ids[i]);
        EXPECT_TRUE(sameBits(s.pose, c.agents[i])) << "agent " << i << " moved to " << str(s.pose);
        EXPECT_EQ(s.status, AgentStatus::Moving);
        EXPECT_EQ(s.blockedMoves, k);
        EXPECT_EQ(s.decisions, k) << "a refused step is followed by a new decision at the next fixed step";
      }
    }
  }
}

TEST(NavWorldMotion, MovedAgentsListsExactlyTheAgentsWhosePoseChanged) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const double pi = 3.141592653589793;
  std::vector<AgentId> ids;
  auto add = [&](RobotPose pose, std::optional<Vec2> goal) {
    AgentDef def;
    def.pose = pose;
    Result<AgentId> id = world.addAgent(def);
    ASSERT_TRUE(id.ok()) << id.message();
    if (goal) {
      ASSERT_TRUE(world.setGoal(*id, *goal).ok());
    }
    ids.push_back(*id);
  };
  add({16.5, 16.5, 0.0}, std::nullopt);        // idle
  add({31.5, 32.5, 0.0}, Vec2{31.6, 32.5});    // arrived at once
  add({44.5, 17.5, 0.0}, Vec2{-10.0, -10.0});  // unreachable
  add({1.32, 25.5, pi}, Vec2{10.5, 25.5});     // blocked by the wall every step
  add({3.5, 3.5, 0.0}, Vec2{46.5, 46.5});      // movers
  add({44.5, 5.5, 0.0}, Vec2{5.5, 44.5});
  add({24.5, 44.5, -1.5}, Vec2{24.5, 5.5});
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  const double frames[] = {0.1, 0.35, 0.05, 0.0, 0.1, 0.45, 0.02};
  int everMoved = 0;
  for (int call = 0; call < 120; ++call) {
    if (call == 40) {
      ASSERT_TRUE(world.removeAgent(ids[5]).ok());
      ids.erase(ids.begin() + 5);
    }
    if (call == 41) add({44.5, 5.5, 0.0}, Vec2{44.5, 17.5});  // takes the freed slot
    std::map<std::uint32_t, RobotPose> before;
    for (const AgentId& id : ids) before[id.index1] = stateOf(world, id).pose;
    Result<NavStepInfo> info = world.step(frames[call % 7]);
    ASSERT_TRUE(info.ok()) << info.message();
    const std::vector<AgentId> moved = copyMoved(world);
    std::vector<AgentId> expected;
    for (const AgentId& id : ids)  // ids are in slot order apart from the re-added one
      if (!sameBits(stateOf(world, id).pose, before[id.index1])) expected.push_back(id);
    std::sort(expected.begin(), expected.end(), [](const AgentId& a, const AgentId& b) { return a.index1 < b.index1; });
    ASSERT_EQ(moved.size(), expected.size()) << "call " << call << " (" << info->fixedSteps << " fixed steps)";
    for (std::size_t i = 0; i < moved.size(); ++i) EXPECT_EQ(moved[i], expected[i]) << "call " << call;
    if (info->fixedSteps == 0) {
      EXPECT_TRUE(moved.empty());
    }
    everMoved += moved.empty() ? 0 : 1;
  }
  EXPECT_GT(everMoved, 50);
}

TEST(NavWorldGeometry, TheTestsOwnGeometryAgreesWithThePhysicsScene) {
  // The overlap checks below trust this file's geometry; check it first against the
  // scene on random disks (both must agree wherever the margin exceeds the slack).
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const std::vector<PlacedObstacle> obstacles = {
      {BoxShape{0.6, 0.3}, {{38.5, 25.5}, 0.6}},
      {CircleShape{0.4}, {{24.5, 15.5}, 0.0}},
      {BoxShape{0.5, 0.5}, {{8.5, 25.5}, 0.785}},
  };
  for (const PlacedObstacle& o : obstacles) ASSERT_TRUE(world.addObstacle(o.shape, o.placement).ok());
  EXPECT_TRUE(overlapViolations(asset->grid(), obstacles, {{3.5, 3.5, 0.0}, {4.5, 3.5, 0.0}}, 0.3).empty());
  EXPECT_FALSE(overlapViolations(asset->grid(), obstacles, {{1.2, 3.5, 0.0}}, 0.3).empty());
  EXPECT_FALSE(overlapViolations(asset->grid(), obstacles, {{3.5, 3.5, 0.0}, {4.0, 3.5, 0.0}}, 0.3).empty());
  EXPECT_FALSE(overlapViolations(asset->grid(), obstacles, {{24.5, 15.5 + 0.65, 0.0}}, 0.3).empty());
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> x(-2.0, 52.0);
  std::uniform_real_distribution<double> r(0.05, 1.0);
  int agreedOverlap = 0, agreedFree = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec2 c{x(random), x(random)};
    if (i % 4 == 0)
      c = {obstacles[i / 4 % 3].placement.position.x + x(random) / 25.0 - 1.0,
           obstacles[i / 4 % 3].placement.position.y + x(random) / 25.0 - 1.0};
    const double radius = r(random);
    const bool scene = world.scene().overlapsDisk(c, radius);
    const bool over = !overlapsByGeometry(asset->grid(), obstacles, {}, 0.0, c, radius, kGeometrySlack).empty();
    const bool clear = overlapsByGeometry(asset->grid(), obstacles, {}, 0.0, c, radius, -kGeometrySlack).empty();
    if (over) {
      ASSERT_TRUE(scene) << "the test geometry sees an overlap at " << c.x << ", " << c.y << " radius " << radius;
      ++agreedOverlap;
    }
    if (clear && distanceToOutside(asset->grid(), c) > 0.0) {
      ASSERT_FALSE(scene) << "the test geometry sees free space at " << c.x << ", " << c.y << " radius " << radius;
      ++agreedFree;
    }
  }
  EXPECT_GT(agreedOverlap, 5000);
  EXPECT_GT(agreedFree, 2000);
}

/// True when subgoals are the asset's path from `from` to the goal (the waypoints after
/// the start as cell centres, the goal point last).
bool isAssetPlan(const NavAsset& asset, Vec2 from, const std::vector<Vec2>& subgoals, int snapRadius) {
  if (subgoals.empty()) return false;
  NavQueryWorkspace workspace;
  GridPath path;
  const Vec2 goal = subgoals.back();
  path.status =
      asset.findPath(asset.grid().worldToCell(from), asset.grid().worldToCell(goal), workspace, path, snapRadius);
  if (path.status != PathStatus::Found || path.waypoints.size() != subgoals.size() + 1) return false;
  if (path.startSnapped) return true;  // where a snapped start leads is the world's choice
  for (std::size_t i = 0; i + 1 < subgoals.size(); ++i)
    if (subgoals[i] != asset.grid().cellCenter(path.waypoints[i + 1].x, path.waypoints[i + 1].y)) return false;
  return true;
}

struct CrowdStats {
  int arrivals = 0, replanned = 0, stuck = 0;
  std::map<BodyKind, int> blockedBy;
  int blocked() const {
    int total = 0;
    for (const auto& [kind, count] : blockedBy) total += count;
    return total;
  }
};

/// Twenty agents on crossing routes (each to the start of the agent ten further on) among
/// the obstacles, for `steps` fixed steps. After every step, by the test's own geometry:
/// no agent overlaps a blocked cell, the outside, an obstacle or another agent; each
/// BlockedMove names something the refused move would have overlapped; movedAgents and
/// the counters agree with the poses and events; a re-plan is the asset's path again.
CrowdStats runCrowd(const std::vector<PlacedObstacle>& obstacles, bool useObstacleAvoidance, int steps) {
  CrowdStats stats;
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  if (!asset) return stats;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return stats;
  NavWorld& world = *made;
  const Grid& grid = asset->grid();
  const RobotSettings robot;
  const double radius = robot.radius;
  for (const PlacedObstacle& o : obstacles) EXPECT_TRUE(world.addObstacle(o.shape, o.placement).ok());
  const std::vector<Vec2> spots = {
      {4.5, 4.5},   {16.5, 4.5},  {4.5, 18.5},  {16.5, 18.5}, {32.5, 5.5},  {44.5, 5.5},  {32.5, 17.5},
      {44.5, 17.5}, {31.5, 32.5}, {45.5, 32.5}, {31.5, 45.5}, {45.5, 45.5}, {5.5, 35.5},  {5.5, 44.5},
      {15.5, 35.5}, {15.5, 44.5}, {5.5, 25.5},  {44.5, 25.5}, {24.5, 10.5}, {24.5, 40.5},
  };
  std::vector<AgentId> ids;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    AgentDef def = agentAt(spots[i].x, spots[i].y, wrapAngle(0.3 * static_cast<double>(i)), 1000 + i);
    def.useObstacleAvoidance = useObstacleAvoidance;
    Result<AgentId> id = world.addAgent(def);
    EXPECT_TRUE(id.ok()) << id.message();
    if (!id.ok()) return stats;
    ids.push_back(*id);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Result<GoalPlan> plan = world.setGoal(ids[i], spots[(i + 10) % spots.size()]);
    EXPECT_TRUE(plan.ok() && plan->status == AgentStatus::Moving) << "agent " << i;
  }
  for (std::size_t i = 1; i < ids.size(); ++i) EXPECT_LT(ids[i - 1].index1, ids[i].index1);

  std::vector<std::size_t> blockedCount(ids.size(), 0);
  for (int k = 1; k <= steps; ++k) {
    std::vector<AgentState> before;
    for (const AgentId& id : ids) before.push_back(stateOf(world, id));
    stepOnce(world);
    std::vector<AgentState> after;
    std::vector<RobotPose> poses;
    for (const AgentId& id : ids) {
      after.push_back(stateOf(world, id));
      poses.push_back(after.back().pose);
    }
    const std::string violations = overlapViolations(grid, obstacles, poses, radius);
    EXPECT_TRUE(violations.empty()) << "after fixed step " << k << ": " << violations;

    std::vector<bool> blocked(ids.size(), false);
    for (const NavEvent& e : copyEvents(world)) {
      const auto it = std::find(ids.begin(), ids.end(), e.agent);
      EXPECT_NE(it, ids.end()) << "event for an unknown agent";
      if (it == ids.end()) continue;
      const std::size_t i = static_cast<std::size_t>(it - ids.begin());
      EXPECT_EQ(e.userData, 1000 + i);
      if (e.kind == NavEventKind::GoalReached) ++stats.arrivals;
      if (e.kind == NavEventKind::Stuck) ++stats.stuck;
      if (e.kind == NavEventKind::Replanned) {
        ++stats.replanned;
        EXPECT_EQ(after[i].replans, before[i].replans + 1);
        EXPECT_EQ(after[i].subgoals.back(), before[i].subgoals.back()) << "a re-plan keeps the goal";
        EXPECT_TRUE(isAssetPlan(*asset, at(after[i].pose), after[i].subgoals, world.def().snapRadius) ||
                    isAssetPlan(*asset, at(before[i].pose), after[i].subgoals, world.def().snapRadius))
            << "agent " << i << " re-planned at step " << k << " to a plan that is not the asset's path from "
            << str(after[i].pose);
      }
      if (e.kind != NavEventKind::BlockedMove) continue;
      blocked[i] = true;
      ++blockedCount[i];
      ++stats.blockedBy[e.blockedBy];
      EXPECT_TRUE(sameBits(after[i].pose, before[i].pose)) << "a blocked agent moved";
      // The refused move, against the scene as the agent met it: agents earlier in slot
      // order had moved already, later ones not yet.
      // It holds the refused action, unless the same step gave up or re-planned (a new
      // plan starts without an action).
      if (!after[i].action) {
        EXPECT_TRUE(after[i].status == AgentStatus::Stuck || after[i].replans != before[i].replans)
            << "agent " << i << " at step " << k << " holds no action after a refused move; status "
            << agentStatusName(after[i].status);
        continue;
      }
      const RobotPose wouldBe = stepPose(before[i].pose, *after[i].action, 0.1, robot);
      std::vector<Vec2> others;
      for (std::size_t j = 0; j < ids.size(); ++j)
        if (j != i) others.push_back(at(j < i ? after[j].pose : before[j].pose));
      const std::vector<BodyKind> hits =
          overlapsByGeometry(grid, obstacles, others, radius, at(wouldBe), radius, -kGeometrySlack);
      EXPECT_NE(std::find(hits.begin(), hits.end(), e.blockedBy), hits.end())
          << "agent " << i << " at step " << k << ": BlockedMove by " << kindName(e.blockedBy) << " but the move to "
          << str(wouldBe) << " overlaps no " << kindName(e.blockedBy) << " by the test's geometry";
    }
    const std::vector<AgentId> moved = copyMoved(world);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const bool poseChanged = !sameBits(after[i].pose, before[i].pose);
      const bool listed = std::find(moved.begin(), moved.end(), ids[i]) != moved.end();
      EXPECT_EQ(listed, poseChanged) << "agent " << i << " at step " << k;
      EXPECT_EQ(after[i].blockedMoves, blockedCount[i]) << "agent " << i;
      // Every action moves, and so does the recovery turn on the spot: a moving agent
      // moved, was refused, or has just arrived or given up (Stuck).
      if (before[i].status == AgentStatus::Moving && !poseChanged && !blocked[i]) {
        EXPECT_TRUE(after[i].status == AgentStatus::Arrived || after[i].status == AgentStatus::Stuck)
            << "agent " << i << " stood still at step " << k << ", " << agentStatusName(after[i].status);
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("crowd (%s): %d arrivals, %d re-plans, %d stuck, %d blocked moves (map %d, obstacle %d, agent %d)\n",
              useObstacleAvoidance ? "SA and OA" : "SA only", stats.arrivals, stats.replanned, stats.stuck,
              stats.blocked(), stats.blockedBy[BodyKind::Map], stats.blockedBy[BodyKind::Obstacle],
              stats.blockedBy[BodyKind::Agent]);
  EXPECT_EQ(stats.blockedBy[BodyKind::Boundary], 0) << "the office is walled: nothing reaches its boundary";
  return stats;
}

TEST(NavWorldCrowd, TwentyAgentsNeverOverlapAnythingAndBlockedMovesNameWhatTheyHit) {
  const std::vector<PlacedObstacle> obstacles = {
      {BoxShape{0.4, 0.4}, {{12.5, 25.0}, 0.0}},
      {CircleShape{0.4}, {{24.5, 15.5}, 0.0}},
      {BoxShape{0.6, 0.3}, {{38.5, 25.5}, 0.6}},
      {BoxShape{0.3, 0.3}, {{24.5, 33.5}, 0.0}},
  };
  const CrowdStats stats = runCrowd(obstacles, true, 600);
  EXPECT_GT(stats.arrivals + stats.replanned + stats.blocked(), 0);
}

TEST(NavWorldCrowd, SaOnlyAgentsBumpIntoThingsAndStillNeverOverlapThem) {
  // Without OA nothing steers around the obstacles or the other agents, so refused moves
  // of every kind happen and each is checked against the geometry.
  const std::vector<PlacedObstacle> obstacles = {
      {BoxShape{0.5, 0.5}, {{12.5, 25.5}, 0.0}},  {CircleShape{0.5}, {{24.5, 15.5}, 0.0}},
      {BoxShape{0.6, 0.3}, {{38.5, 25.5}, 0.6}},  {BoxShape{0.5, 0.5}, {{24.5, 33.5}, 0.0}},
      {CircleShape{0.6}, {{35.5, 25.0}, 0.0}},    {BoxShape{0.4, 1.0}, {{24.5, 21.0}, 0.3}},
      {BoxShape{0.5, 0.5}, {{8.5, 25.5}, 0.785}},
  };
  const CrowdStats stats = runCrowd(obstacles, false, 600);
  EXPECT_GT(stats.blockedBy.count(BodyKind::Obstacle) ? stats.blockedBy.at(BodyKind::Obstacle) : 0, 0)
      << "no SA-only agent ran into an obstacle: the check above was not exercised";
}

/// x positions of an agent driving the corridor from (5.5, 25.5) to (44.5, 25.5), with the
/// box `box` added before the first step (or at step addAt), and its OA decisions.
struct CorridorRun {
  std::vector<RobotPose> poses;
  int oaDecisions = 0;
  bool overlapped = false;
};

CorridorRun runCorridor(const std::shared_ptr<const NavAsset>& asset, const std::optional<PlacedObstacle>& box,
                        int addAt, int steps) {
  CorridorRun run;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return run;
  NavWorld& world = *made;
  const AgentId id = world.addAgent(agentAt(5.5, 25.5)).value();
  EXPECT_EQ(world.setGoal(id, {44.5, 25.5}).value().status, AgentStatus::Moving);
  std::vector<PlacedObstacle> placed;
  for (int k = 0; k < steps; ++k) {
    if (box && k == addAt) {
      EXPECT_TRUE(world.addObstacle(box->shape, box->placement).ok());
      placed.push_back(*box);
    }
    const std::size_t decisions = stateOf(world, id).decisions;
    stepOnce(world);
    const AgentState s = stateOf(world, id);
    if (s.decisions != decisions && s.mdp == MdpKind::ObstacleAvoiding) ++run.oaDecisions;
    run.poses.push_back(s.pose);
    if (!overlapViolations(asset->grid(), placed, {s.pose}, 0.3).empty()) run.overlapped = true;
  }
  EXPECT_EQ(stateOf(world, id).avoidingDecisions, static_cast<std::size_t>(run.oaDecisions))
      << "AgentState::avoidingDecisions against the OA decisions seen step by step";
  return run;
}

TEST(NavWorldObstacles, ABoxOnThePathBringsInObstacleAvoidanceAndIsNeverEntered) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  // The corridor is 5 units wide (y 23 to 28); the agent drives along its middle, 2.5
  // from either wall, so without the box nothing comes within D_sa = 1.5.
  const PlacedObstacle box{BoxShape{0.5, 0.5}, {{15.5, 25.5}, 0.0}};
  const int steps = 400;
  const CorridorRun free = runCorridor(asset, std::nullopt, 0, steps);
  const CorridorRun blocked = runCorridor(asset, box, 0, steps);
  // Added at step 20 the box is still 8.5 units ahead, beyond the sensors' 5: the run is
  // the same as with the box there from the start.
  const CorridorRun late = runCorridor(asset, box, 20, steps);
  ASSERT_EQ(free.poses.size(), static_cast<std::size_t>(steps));
  ASSERT_EQ(blocked.poses.size(), static_cast<std::size_t>(steps));
  ASSERT_EQ(late.poses.size(), static_cast<std::size_t>(steps));
  EXPECT_FALSE(free.overlapped);
  EXPECT_FALSE(blocked.overlapped) << "the agent entered the box or a wall";
  EXPECT_FALSE(late.overlapped);
  int firstDifference = -1;
  for (int k = 0; k < steps && firstDifference < 0; ++k)
    if (!sameBits(free.poses[static_cast<std::size_t>(k)], blocked.poses[static_cast<std::size_t>(k)]))
      firstDifference = k;
  EXPECT_GE(firstDifference, 0) << "the box changed nothing";
  EXPECT_GT(blocked.oaDecisions, free.oaDecisions);
  for (int k = 0; k < steps; ++k)
    ASSERT_TRUE(sameBits(late.poses[static_cast<std::size_t>(k)], blocked.poses[static_cast<std::size_t>(k)]))
        << "step " << k;
  // The avoiding agent gets past the box (its far face is at x = 16).
  double furthest = 0.0;
  for (const RobotPose& p : blocked.poses) furthest = std::max(furthest, p.x);
  EXPECT_GT(furthest, 17.0) << "stuck behind the box";
}

TEST(NavWorldObstacles, MoveAndRemoveChangeTheSceneAndStaleHandlesAreRefused) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<ObstacleId> box = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5, 16.5}, 0.0});
  ASSERT_TRUE(box.ok()) << box.message();
  const std::optional<DiskContact> there = world.scene().diskOverlap({10.5, 16.5}, 0.1);
  ASSERT_TRUE(there.has_value());
  EXPECT_EQ(there->kind, BodyKind::Obstacle);
  EXPECT_FALSE(world.addAgent(agentAt(10.5, 16.5)).ok());

  ASSERT_TRUE(world.moveObstacle(*box, {{14.5, 16.5}, 0.3}).ok());
  EXPECT_TRUE(world.isValid(*box));
  EXPECT_FALSE(world.scene().overlapsDisk({10.5, 16.5}, 0.1));
  const std::optional<DiskContact> moved = world.scene().diskOverlap({14.5, 16.5}, 0.1);
  ASSERT_TRUE(moved.has_value());
  EXPECT_EQ(moved->kind, BodyKind::Obstacle);
  // Rotated by 0.3: a point 0.6 along the rotated x axis is outside, 0.45 inside.
  EXPECT_TRUE(world.scene().overlapsDisk({14.5 + 0.45 * std::cos(0.3), 16.5 + 0.45 * std::sin(0.3)}, 0.01));
  EXPECT_FALSE(world.scene().overlapsDisk({14.5 + 0.6 * std::cos(0.3), 16.5 + 0.6 * std::sin(0.3)}, 0.05));
  Result<AgentId> agent = world.addAgent(agentAt(10.5, 16.5));
  EXPECT_TRUE(agent.ok()) << "the old spot is free: " << (agent.ok() ? "" : agent.message());
  EXPECT_FALSE(world.addAgent(agentAt(14.5, 16.5)).ok());

  ASSERT_TRUE(world.removeObstacle(*box).ok());
  EXPECT_FALSE(world.isValid(*box));
  EXPECT_EQ(world.obstacleCount(), 0u);
  EXPECT_FALSE(world.scene().overlapsDisk({14.5, 16.5}, 0.1));
  Status again = world.removeObstacle(*box);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.code(), ErrorCode::StaleHandle);
  Status move = world.moveObstacle(*box, {{20.5, 16.5}, 0.0});
  ASSERT_FALSE(move.ok());
  EXPECT_EQ(move.code(), ErrorCode::StaleHandle);
  EXPECT_TRUE(world.addAgent(agentAt(14.5, 16.5)).ok());
}

TEST(NavWorldObstacles, AnObstacleIsNeverAddedOrMovedOntoAnAgent) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  Result<AgentId> agent = world.addAgent(agentAt(10.5, 16.5));
  ASSERT_TRUE(agent.ok());
  // 0.29 from the agent's centre: overlaps its 0.3 disk.
  Result<ObstacleId> onTop = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5 + 0.5 + 0.29, 16.5}, 0.0});
  ASSERT_FALSE(onTop.ok());
  EXPECT_EQ(onTop.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(contains(onTop.message(), "agent")) << onTop.message();
  EXPECT_EQ(world.obstacleCount(), 0u);
  EXPECT_EQ(world.scene().bodyCount(), 1u);
  Result<ObstacleId> circle = world.addObstacle(CircleShape{0.3}, {{10.5, 16.5 + 0.59}, 0.0});
  EXPECT_FALSE(circle.ok());
  // Just clear (0.31) is fine; moving it onto the agent is refused and leaves it in place.
  Result<ObstacleId> box = world.addObstacle(BoxShape{0.5, 0.5}, {{10.5 + 0.5 + 0.31, 16.5}, 0.0});
  ASSERT_TRUE(box.ok()) << box.message();
  Status onto = world.moveObstacle(*box, {{10.5, 16.5 + 0.7}, 0.0});
  ASSERT_FALSE(onto.ok());
  EXPECT_EQ(onto.code(), ErrorCode::BadArgument);
  EXPECT_TRUE(world.isValid(*box));
  EXPECT_TRUE(world.scene().overlapsDisk({11.31, 16.5}, 0.05)) << "the refused move moved it";
  EXPECT_FALSE(world.scene().overlapsDisk({10.5, 17.2}, 0.05));
  EXPECT_TRUE(sameBits(stateOf(world, *agent).pose, RobotPose{10.5, 16.5, 0.0}));
}

}  // namespace
}  // namespace sgrl::test
