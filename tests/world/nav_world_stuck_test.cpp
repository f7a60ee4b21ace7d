// Stuck agents: a wall of obstacle dropped across the whole room after planning makes the
// goal unreachable on the ground while the plan (made on the baked grid) still goes
// straight through. Truth: the geometry (nothing can pass a wall from border to border),
// and the rules of nav_world.h (one re-plan, then Stuck; none with replanWhenStuck off).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sgrl::test
