// Stuck agents: a wall of obstacle dropped across the whole room after planning makes the
// goal unreachable on the ground while the plan (made on the baked grid) still goes
// straight through. Truth: the geometry (nothing can pass a wall from border to border),
// and the rules of nav_world.h (one re-plan, then Stuck; none with replanWhenStuck off).
// A pocket too short to turn in jams an agent: every action drives forward; the
// re-plan's turn on the spot lets it out.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

struct StuckRun {
  AgentState state;
  std::vector<NavEvent> events;
  std::vector<double> eventTimes;
};

StuckRun runAgainstWall(bool replanWhenStuck, double stuckSeconds) {
  StuckRun run;
  std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  if (!asset) return run;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok()) << made.message();
  if (!made.ok()) return run;
  NavWorld& world = *made;
  AgentDef def = agentAt(4.5, 10.5, 0.0, 77);
  def.replanWhenStuck = replanWhenStuck;
  def.stuckSeconds = stuckSeconds;
  Result<AgentId> agent = world.addAgent(def);
  EXPECT_TRUE(agent.ok()) << agent.message();
  if (!agent.ok()) return run;
  Result<GoalPlan> plan = world.setGoal(*agent, {15.5, 10.5});
  EXPECT_TRUE(plan.ok() && plan->status == AgentStatus::Moving);
  // The room's free interior is x, y in [1, 19]; the wall spans it from border to border.
  EXPECT_TRUE(world.addObstacle(BoxShape{0.5, 10.0}, {{10.0, 10.0}, 0.0}).ok());
  for (int i = 0; i < 4000; ++i) {
    EXPECT_TRUE(world.step(0.1).ok());
    for (const NavEvent& e : world.events()) {
      run.events.push_back(e);
      run.eventTimes.push_back(world.simulatedSeconds());
    }
    run.state = *world.agent(*agent);
    if (run.state.status != AgentStatus::Moving) break;
  }
  return run;
}

std::vector<NavEventKind> kindsOtherThanBlocked(const StuckRun& run) {
  std::vector<NavEventKind> kinds;
  for (const NavEvent& e : run.events)
    if (e.kind == NavEventKind::Replanned || e.kind == NavEventKind::Stuck || e.kind == NavEventKind::GoalReached)
      kinds.push_back(e.kind);
  return kinds;
}

TEST(NavWorldStuck, AWallAcrossTheRoomGivesOneReplanThenStuck) {
  const StuckRun run = runAgainstWall(true, 10.0);
  ASSERT_EQ(run.state.status, AgentStatus::Stuck) << agentStatusName(run.state.status);
  EXPECT_EQ(run.state.replans, 1u);
  EXPECT_EQ(kindsOtherThanBlocked(run), (std::vector<NavEventKind>{NavEventKind::Replanned, NavEventKind::Stuck}));
  // Never past the wall: the agent's disk stays on its own side.
  EXPECT_LT(run.state.pose.x, 10.0 - 0.5);
  for (const NavEvent& e : run.events) EXPECT_EQ(e.userData, 77u);
  // Two periods without progress, each at least stuckSeconds long.
  ASSERT_FALSE(run.eventTimes.empty());
  EXPECT_GE(run.eventTimes.back(), 2 * 10.0);
  EXPECT_FALSE(run.state.action.has_value());
}

TEST(NavWorldStuck, WithoutReplanningTheAgentStopsAtTheFirstStuckPeriod) {
  const StuckRun run = runAgainstWall(false, 5.0);
  ASSERT_EQ(run.state.status, AgentStatus::Stuck) << agentStatusName(run.state.status);
  EXPECT_EQ(run.state.replans, 0u);
  EXPECT_EQ(kindsOtherThanBlocked(run), (std::vector<NavEventKind>{NavEventKind::Stuck}));
  ASSERT_FALSE(run.eventTimes.empty());
  EXPECT_GE(run.eventTimes.back(), 5.0);
}

/// The state after every fixed step of an agent that starts facing the closed end of a
/// pocket, 0.45 from it: too little room for any arc (turning radius 0.5), so it jams.
/// Its goal is behind it, outside the pocket.
std::vector<AgentState> runInPocket(bool replanWhenStuck, double stuckRadius = AgentDef{}.stuckRadius) {
  std::vector<AgentState> states;
  std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  if (!asset) return states;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok()) << made.message();
  if (!made.ok()) return states;
  NavWorld& world = *made;
  EXPECT_TRUE(world.addObstacle(BoxShape{0.25, 2.0}, {{12.0, 10.5}, 0.0}).ok());  // the closed end, x >= 11.75
  EXPECT_TRUE(world.addObstacle(BoxShape{1.5, 0.25}, {{10.25, 8.5}, 0.0}).ok());  // the sides, 3.5 apart
  EXPECT_TRUE(world.addObstacle(BoxShape{1.5, 0.25}, {{10.25, 12.5}, 0.0}).ok());
  AgentDef def = agentAt(11.0, 10.5, 0.0);
  def.replanWhenStuck = replanWhenStuck;
  def.stuckRadius = stuckRadius;
  const AgentId id = world.addAgent(def).value();
  EXPECT_EQ(world.setGoal(id, {4.5, 10.5}).value().status, AgentStatus::Moving);
  for (int i = 0; i < 3000; ++i) {
    EXPECT_TRUE(world.step(0.1).ok());
    states.push_back(*world.agent(id));
    if (states.back().status != AgentStatus::Moving) break;
  }
  return states;
}

TEST(NavWorldStuck, AJammedAgentTurnsOnTheSpotAfterItsReplanAndGetsOut) {
  const std::vector<AgentState> states = runInPocket(true);
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().status, AgentStatus::Arrived) << agentStatusName(states.back().status);
  EXPECT_EQ(states.back().replans, 1u);
  EXPECT_GT(states.back().blockedMoves, 0u) << "the pocket did not jam the agent: the test does not test the turn";
  // The turn: the disk stays put, the heading moves towards the subgoal by the spin rate
  // (tracks at 0.5 in opposite directions, wheel radius 1, track width 1: 1 rad/s) every
  // 0.1 s step, and the last step lands on the subgoal's bearing.
  int turningSteps = 0;
  for (std::size_t k = 1; k < states.size(); ++k) {
    const AgentState& before = states[k - 1];
    const AgentState& after = states[k];
    if (!before.turningInPlace) continue;
    ++turningSteps;
    EXPECT_EQ(after.pose.x, before.pose.x);
    EXPECT_EQ(after.pose.y, before.pose.y);
    const Vec2 subgoal = before.subgoals[before.subgoalIndex];
    const double bearing = std::atan2(subgoal.y - before.pose.y, subgoal.x - before.pose.x);
    const double angleBefore = std::abs(wrapAngle(bearing - before.pose.theta));
    const double angleAfter = std::abs(wrapAngle(bearing - after.pose.theta));
    if (after.turningInPlace) {
      EXPECT_NEAR(angleBefore - angleAfter, 0.1, 1e-9) << "step " << k;
    } else {
      EXPECT_LT(angleAfter, 1e-9) << "the turn ended without facing the subgoal";
    }
  }
  // The subgoal (the goal) is behind the jammed agent: about half a turn at 1 rad/s.
  EXPECT_GE(turningSteps, 15);
  EXPECT_LE(turningSteps, 32);
}

TEST(NavWorldStuck, AJammedAgentWithoutReplanningIsStuckWhereItJammed) {
  const std::vector<AgentState> states = runInPocket(false);
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().status, AgentStatus::Stuck);
  EXPECT_GT(states.back().pose.x, 9.0) << "still in the pocket";
  for (const AgentState& s : states) EXPECT_FALSE(s.turningInPlace);
}

TEST(NavWorldStuck, MovingAwayCountsAsProgressOnlyBeyondTheStuckRadius) {
  // The jammed agent moves a little before it jams; a stuck radius below that makes the
  // moves count as progress, so its stuck time starts later than with the default.
  const std::vector<AgentState> tight = runInPocket(false, 1e-6);
  const std::vector<AgentState> normal = runInPocket(false);
  ASSERT_FALSE(tight.empty());
  ASSERT_FALSE(normal.empty());
  EXPECT_EQ(tight.back().status, AgentStatus::Stuck);
  EXPECT_EQ(normal.back().status, AgentStatus::Stuck);
  EXPECT_GT(tight.size(), normal.size());
}

TEST(NavWorldStuck, StuckSecondsMustBePositive) {
  std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  AgentDef def = agentAt(4.5, 10.5);
  def.stuckSeconds = 0.0;
  Result<AgentId> refused = world.addAgent(def);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("stuckSeconds"), std::string::npos) << refused.message();
  EXPECT_EQ(world.agentCount(), 0u);
}

TEST(NavWorldStuck, StuckRadiusMustBePositive) {
  std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  for (const double radius : {0.0, -1.0, std::nan("")}) {
    AgentDef def = agentAt(4.5, 10.5);
    def.stuckRadius = radius;
    Result<AgentId> refused = world.addAgent(def);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.message().find("stuckRadius"), std::string::npos) << refused.message();
  }
  EXPECT_EQ(world.agentCount(), 0u);
}

}  // namespace
}  // namespace sgrl::test
