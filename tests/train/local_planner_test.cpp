// The Fig. 5 local planner (conventions 7.7): OA acts when S_min < 1.5, else SA; subgoals are
// passed within 1.5 (intermediate) and 0.5 (final); collisions stop it. Policies here are
// hand-made (one constant weight per action block) so the expected action is known.
#include <gtest/gtest.h>

#include <cmath>

#include "sgrl/local_planner.h"

namespace sgrl {
namespace {

// A policy that always picks `action`: only the constant feature of its block is weighted.
Policy constantPolicy(MdpKind mdp, Action action) {
  const BasisSpec spec = mdp == MdpKind::SubgoalApproaching ? saBasisSpec() : oaBasisSpec(SensorSettings{});
  const std::size_t k = Basis::create(spec)->stateFeatureCount();
  std::vector<double> weights(3 * k, 0.0);
  weights[static_cast<std::size_t>(actionIndex(action)) * k] = 1.0;
  return *Policy::create(mdp, spec, 3, weights);
}

// 20 x 20 free map with a wall column at x = 10.
Grid wallMap() {
  Grid grid(20, 20);
  grid.setBlocked(CellRect{10, 0, 11, 20});
  return grid;
}

struct Fixture {
  Grid grid = wallMap();
  PhysicsScene scene{grid};
  RangeSensors sensors;
  RobotSettings robot;
  Policy saForward = constantPolicy(MdpKind::SubgoalApproaching, Action::Forward);
  Policy oaLeft = constantPolicy(MdpKind::ObstacleAvoiding, Action::Left);
  // A planner with saForward and oa (null: SA only).
  LocalPlanner planner(const Policy* oa, std::vector<Vec2> subgoals, RobotPose start) const {
    return LocalPlanner::create(scene, sensors, robot, saForward, oa, std::move(subgoals), start).value();
  }
};

TEST(LocalPlanner, ObstacleAvoidingActsOnlyWithinTheSafeDistance) {
  Fixture f;
  // Facing the wall (x = 10) from distance 10 - x: S3/S4 read that distance.
  for (double x : {4.0, 7.0, 8.4, 8.6, 9.0, 9.4}) {
    LocalPlanner planner = f.planner(&f.oaLeft, {{2.0, 18.0}}, {x, 5.0, 0.0});
    const LocalDecision d = planner.decide();
    const bool oaExpected = 10.0 - x < 1.5;
    EXPECT_EQ(d.mdp, oaExpected ? MdpKind::ObstacleAvoiding : MdpKind::SubgoalApproaching) << x;
    EXPECT_EQ(d.action, oaExpected ? Action::Left : Action::Forward) << x;
    EXPECT_NEAR(*std::min_element(d.readings.begin(), d.readings.end()), std::min(5.0, 10.0 - x), 1e-4);
  }
  // Without an OA policy SA always acts.
  LocalPlanner saOnly = f.planner(nullptr, {{2.0, 18.0}}, {9.0, 5.0, 0.0});
  EXPECT_EQ(saOnly.decide().mdp, MdpKind::SubgoalApproaching);
}

TEST(LocalPlanner, PassesSubgoalsWithinTheirTolerances) {
  Fixture f;
  // First subgoal 1.0 away (< 1.5): passed at once. The final one, 0.8 ahead, needs < 0.5.
  LocalPlanner planner = f.planner(&f.oaLeft, {{3.0, 6.0}, {2.8, 5.0}}, {2.0, 5.0, 0.0});
  EXPECT_EQ(planner.subgoalIndex(), 1u);
  EXPECT_FALSE(planner.arrived());
  // Forward moves 0.25 per decision: 0.8 -> 0.55 -> 0.30 (< 0.5: arrived).
  LocalStep s = planner.step();
  EXPECT_FALSE(s.arrived);
  EXPECT_NEAR(s.to.x, 2.25, 1e-12);
  s = planner.step();
  EXPECT_TRUE(s.arrived);
  EXPECT_TRUE(planner.finished());
  const RobotPose final = planner.pose();
  s = planner.step();  // no-op once finished
  EXPECT_EQ(planner.pose(), final);
  EXPECT_EQ(planner.decisions(), 2u);
  // Intermediate subgoals use 1.5: at 1.4 from a non-final subgoal the planner moves on.
  LocalPlanner intermediate = f.planner(&f.oaLeft, {{3.4, 5.0}, {8.0, 15.0}}, {2.0, 5.0, 0.0});
  EXPECT_EQ(intermediate.subgoalIndex(), 1u);
  LocalPlanner final14 = f.planner(&f.oaLeft, {{3.4, 5.0}}, {2.0, 5.0, 0.0});
  EXPECT_EQ(final14.subgoalIndex(), 0u);
  EXPECT_FALSE(final14.arrived());
}

TEST(LocalPlanner, ReportsTheSubgoalStateAndStopsOnCollision) {
  Fixture f;
  const Policy saRight = constantPolicy(MdpKind::SubgoalApproaching, Action::Right);
  LocalPlanner planner = f.planner(nullptr, {{5.0, 8.0}}, {5.0, 5.0, 0.0});
  const LocalDecision d = planner.decide();
  EXPECT_NEAR(d.subgoalDistance, 3.0, 1e-12);
  EXPECT_NEAR(d.subgoalAngle, std::acos(0.0), 1e-12);  // straight left: +pi/2
  // SA only, forward into the wall at x = 10 from x = 5: the disk (0.3) touches at 9.7.
  std::size_t steps = 0;
  while (!planner.finished() && steps < 100) {
    planner.step();
    ++steps;
  }
  EXPECT_TRUE(planner.collided());
  EXPECT_GT(planner.pose().x, 9.7 - 1e-6);
  EXPECT_LT(planner.pose().x, 9.7 + 0.1 + 1e-6);  // stopped at the first colliding substep
  EXPECT_EQ(planner.decisions(), steps);
  EXPECT_EQ(planner.actionChanges(), 0u);
  (void)saRight;
}

TEST(LocalPlanner, CountsActionChangesAcrossBothPolicies) {
  Fixture f;
  // Forward (SA) until the wall is within 1.5, then OA turns left, then SA again...
  LocalPlanner planner = f.planner(&f.oaLeft, {{2.0, 18.0}}, {6.0, 5.0, 0.0});
  int previous = -1;
  std::size_t changes = 0, oa = 0;
  for (int i = 0; i < 60 && !planner.finished(); ++i) {
    const LocalStep s = planner.step();
    const int a = actionIndex(s.decision.action);
    if (previous >= 0 && a != previous) ++changes;
    oa += s.decision.mdp == MdpKind::ObstacleAvoiding ? 1 : 0;
    previous = a;
  }
  EXPECT_GT(oa, 0u);
  EXPECT_GT(changes, 0u);
  EXPECT_EQ(planner.actionChanges(), changes);
  EXPECT_EQ(planner.oaDecisions(), oa);
}

TEST(LocalPlanner, CreateRefusesPartsThatDoNotFit) {
  Fixture f;
  const std::vector<Vec2> goal{{2.0, 18.0}};
  const RobotPose start{4.0, 5.0, 0.0};
  // The OA policy in the SA slot, and the SA policy in the OA slot.
  EXPECT_FALSE(LocalPlanner::create(f.scene, f.sensors, f.robot, f.oaLeft, nullptr, goal, start).ok());
  EXPECT_FALSE(LocalPlanner::create(f.scene, f.sensors, f.robot, f.saForward, &f.saForward, goal, start).ok());
  EXPECT_FALSE(LocalPlanner::create(f.scene, f.sensors, f.robot, Policy(), nullptr, goal, start).ok());
  // An OA policy trained for D_max 5 with sensors of range 8.
  const RangeSensors wide = RangeSensors::create({8.0, 5}).value();
  const Result<LocalPlanner> mismatch =
      LocalPlanner::create(f.scene, wide, f.robot, f.saForward, &f.oaLeft, goal, start);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_EQ(mismatch.code(), ErrorCode::BadArgument);
  EXPECT_NE(mismatch.message().find("sensor range"), std::string::npos) << mismatch.message();
  // Bad robot or arbitration settings.
  RobotSettings badRobot;
  badRobot.radius = 0.0;
  EXPECT_FALSE(LocalPlanner::create(f.scene, f.sensors, badRobot, f.saForward, nullptr, goal, start).ok());
  ArbitrationSettings badArbitration;
  badArbitration.safeDistance = -1.0;
  EXPECT_FALSE(
      LocalPlanner::create(f.scene, f.sensors, f.robot, f.saForward, nullptr, goal, start, badArbitration).ok());
}

}  // namespace
}  // namespace sgrl
