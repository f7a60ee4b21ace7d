// AgentDef::laneOffset: each intermediate subgoal moved to the right of the direction of
// travel where the planning grid stays free. Truth: the plan of a world without lanes,
// the offset computed here, and an exact segment / closed-square test over every cell
// near each leg, written here (not the world's traversal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

struct Route {
  Vec2 from, to;
  double heading;
};
const Route kRoutes[] = {
    {{3.5, 3.5}, {46.5, 46.5}, 0.0},
    {{5.5, 25.5}, {44.5, 5.5}, 1.0},
    {{44.5, 44.5}, {4.5, 18.5}, 3.0},
};

/// The agent's subgoals right after setGoal, and the world (kept for driving on).
struct Planned {
  std::vector<Vec2> subgoals;
  AgentStatus status = AgentStatus::Idle;
};

Planned planAndDrive(const Route& route, double laneOffset, bool drive) {
  Planned planned;
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  if (!asset) return planned;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return planned;
  NavWorld& world = *made;
  AgentDef def = agentAt(route.from.x, route.from.y, route.heading);
  def.laneOffset = laneOffset;
  const AgentId id = world.addAgent(def).value();
  EXPECT_EQ(world.setGoal(id, route.to).value().status, AgentStatus::Moving);
  planned.subgoals = stateOf(world, id).subgoals;
  for (int k = 0; drive && k < 20000 && stateOf(world, id).status == AgentStatus::Moving; ++k) stepOnce(world);
  planned.status = stateOf(world, id).status;
  return planned;
}

TEST(NavWorldLanes, EachSubgoalMovesRightWhereThePlanningGridStaysFreeAndOnlyThere) {
  const Grid& planning = officeAsset()->planningGrid();
  int moved = 0, kept = 0;
  for (const double offset : {1.0, -1.0, 3.0}) {
    for (const Route& route : kRoutes) {
      const Planned plain = planAndDrive(route, 0.0, false);
      const Planned lanes = planAndDrive(route, offset, false);
      ASSERT_EQ(plain.subgoals.size(), lanes.subgoals.size());
      ASSERT_FALSE(plain.subgoals.empty());
      EXPECT_EQ(lanes.subgoals.back(), plain.subgoals.back()) << "the goal is never moved";
      Vec2 previous = route.from;
      for (std::size_t i = 0; i + 1 < plain.subgoals.size(); ++i) {
        const Vec2 here = plain.subgoals[i], next = plain.subgoals[i + 1];
        const double inX = here.x - previous.x, inY = here.y - previous.y;
        const double outX = next.x - here.x, outY = next.y - here.y;
        const double dx = inX / std::hypot(inX, inY) + outX / std::hypot(outX, outY);
        const double dy = inY / std::hypot(inX, inY) + outY / std::hypot(outX, outY);
        const double length = std::hypot(dx, dy);
        const Vec2 candidate{here.x + offset * dy / length, here.y - offset * dx / length};
        const bool free =
            clearByBruteForce(planning, previous, candidate) && clearByBruteForce(planning, candidate, next);
        const Vec2 got = lanes.subgoals[i];
        if (free) {
          EXPECT_NEAR(got.x, candidate.x, 1e-9) << "subgoal " << i << " offset " << offset;
          EXPECT_NEAR(got.y, candidate.y, 1e-9) << "subgoal " << i << " offset " << offset;
          ++moved;
        } else {
          EXPECT_EQ(got, here) << "subgoal " << i << " moved although a leg would cross a blocked cell";
          ++kept;
        }
        previous = got;
      }
    }
  }
  EXPECT_GT(moved, 0) << "no subgoal moved: the check above was not exercised";
  EXPECT_GT(kept, 0) << "every subgoal moved: the refusal was not exercised";
}

TEST(NavWorldLanes, AgentsOnLanesStillArrive) {
  for (const Route& route : kRoutes) {
    const Planned lanes = planAndDrive(route, 2.0, true);
    EXPECT_EQ(lanes.status, AgentStatus::Arrived) << agentStatusName(lanes.status);
  }
}

TEST(NavWorldLanes, TheOffsetMustBeFinite) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  AgentDef def = agentAt(3.5, 3.5);
  def.laneOffset = std::numeric_limits<double>::infinity();
  Result<AgentId> refused = world.addAgent(def);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("laneOffset"), std::string::npos) << refused.message();
}

}  // namespace
}  // namespace sgrl::test
