// AgentDef::holdCourse (the course rule over SA's choice) and the while-driving half of
// AgentDef::straightenPlan (a subgoal passed once a later one is in straight sight).
// Truth: the bundled SA policy's own greedy action for the state, the geometry of a
// straight course (its closest approach to the goal), and an exact segment / closed-square
// test of the planning grid (world_test_support.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

// The goal 1.0 ahead and 0.4 to the right of an agent heading +x: its straight course
// passes the goal at 0.4, inside the final tolerance 0.5 (0.9 of it is 0.45).
constexpr Vec2 kStart{10.0, 10.0};
constexpr Vec2 kGoal{11.0, 9.6};

struct CourseRun {
  std::optional<Action> firstAction;
  AgentStatus status = AgentStatus::Idle;
  std::size_t actionChanges = 0;
  RobotPose end{};
};

CourseRun driveToGoal(bool holdCourse) {
  CourseRun run;
  const std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  EXPECT_NE(asset, nullptr);
  if (!asset) return run;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok()) << made.message();
  if (!made.ok()) return run;
  NavWorld& world = *made;
  AgentDef def = agentAt(kStart.x, kStart.y, 0.0);
  def.holdCourse = holdCourse;
  const AgentId id = *world.addAgent(def);
  EXPECT_TRUE(world.setGoal(id, kGoal).ok());
  for (int step = 0; step < 200; ++step) {
    EXPECT_TRUE(world.step(0.1).ok());
    const AgentState state = *world.agent(id);
    if (!run.firstAction) run.firstAction = state.action;
    run.status = state.status;
    run.actionChanges = state.actionChanges;
    run.end = state.pose;
    if (state.status != AgentStatus::Moving) break;
  }
  return run;
}

TEST(NavWorldHoldCourse, DrivesStraightOnWhereTheCourseAlreadyPassesTheGoalWithinTolerance) {
  const std::shared_ptr<const NavAsset> asset = assetFromRows(openRoomRows(20));
  ASSERT_NE(asset, nullptr);
  // The premise: the policy itself would turn here.
  const double distance = std::hypot(kGoal.x - kStart.x, kGoal.y - kStart.y);
  const double angle = std::atan2(kGoal.y - kStart.y, kGoal.x - kStart.x);
  const double state[] = {distance, angle};
  const Result<Action> policyAction = asset->saPolicy().policy.greedyAction(state);
  ASSERT_TRUE(policyAction.ok());
  ASSERT_NE(*policyAction, Action::Forward) << "the bundled SA policy drives straight at this state; pick another";
  const double miss = distance * std::abs(std::sin(angle));
  ASSERT_LT(miss, 0.9 * ArbitrationSettings{}.finalGoalTolerance);

  const CourseRun paper = driveToGoal(false);
  EXPECT_EQ(paper.firstAction, *policyAction) << "without the rule the policy's action is taken";

  const CourseRun held = driveToGoal(true);
  EXPECT_EQ(held.firstAction, Action::Forward);
  EXPECT_EQ(held.status, AgentStatus::Arrived);
  EXPECT_EQ(held.actionChanges, 0u) << "it drives straight on to the goal";
  EXPECT_EQ(held.end.theta, 0.0) << "forward only: the heading never changed";
  EXPECT_NEAR(held.end.y, kStart.y, 1e-12);
  EXPECT_LT(std::hypot(held.end.x - kGoal.x, held.end.y - kGoal.y), ArbitrationSettings{}.finalGoalTolerance);
}

TEST(NavWorldHoldCourse, TheTightAgentHasItAndThePapersDoesNot) {
  EXPECT_TRUE(tightSpacesAgentDef().holdCourse);
  EXPECT_FALSE(AgentDef{}.holdCourse);
}

TEST(NavWorldStraightenPlan, WhileDrivingPassesASubgoalOnlyOnceALaterOneIsInStraightSight) {
  const std::shared_ptr<const NavAsset> office = officeAsset();
  ASSERT_NE(office, nullptr);
  const Grid& planning = office->planningGrid();
  const double tolerance = ArbitrationSettings{}.subgoalTolerance;
  const struct {
    Vec2 from, to;
  } routes[] = {{{3.5, 3.5}, {46.5, 46.5}}, {{5.5, 25.5}, {44.5, 5.5}}, {{44.5, 44.5}, {4.5, 18.5}}};
  std::size_t passedInSight = 0;
  for (const auto& route : routes) {
    Result<NavWorld> made = NavWorld::create(office);
    ASSERT_TRUE(made.ok()) << made.message();
    NavWorld& world = *made;
    AgentDef def = agentAt(route.from.x, route.from.y, 0.0);
    def.straightenPlan = true;
    const AgentId id = *world.addAgent(def);
    ASSERT_TRUE(world.setGoal(id, route.to).ok());
    const std::vector<Vec2> subgoals = world.agent(id)->subgoals;
    for (int step = 0; step < 3000; ++step) {
      ASSERT_TRUE(world.step(0.1).ok());
      const AgentState state = *world.agent(id);
      for (const NavEvent& event : world.events()) {
        if (event.kind != NavEventKind::SubgoalReached) continue;
        ASSERT_LT(event.subgoalIndex + 1, subgoals.size());
        const Vec2 passed = subgoals[event.subgoalIndex];
        if (std::hypot(state.pose.x - passed.x, state.pose.y - passed.y) < tolerance) continue;
        // Passed from farther than the tolerance: the next subgoal is in straight sight.
        EXPECT_TRUE(clearByBruteForce(planning, {state.pose.x, state.pose.y}, subgoals[event.subgoalIndex + 1]))
            << "subgoal " << event.subgoalIndex << " passed at " << state.pose.x << "," << state.pose.y;
        ++passedInSight;
      }
      if (state.status != AgentStatus::Moving) {
        EXPECT_EQ(state.status, AgentStatus::Arrived);
        break;
      }
    }
  }
  EXPECT_GT(passedInSight, 0u) << "on the office some subgoal comes in sight before the agent is at it";
}

}  // namespace
}  // namespace sgrl::test
