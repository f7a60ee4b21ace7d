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

/// Whether segment a-b meets the closed square [x0, x1] x [y0, y1] (Liang-Barsky).
bool segmentMeetsSquare(Vec2 a, Vec2 b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {x0 - a.x, y0 - a.y};
  const double hi[2] = {x1 - a.x, y1 - a.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (lo[axis] > 0.0 || hi[axis] < 0.0) return false;
      continue;
    }
    double enter = lo[axis] / d[axis], leave = hi[axis] / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

/// Every cell whose closed square the segment meets is inside the grid and free.
bool clearByBruteForce(const Grid& grid, Vec2 a, Vec2 b) {
  const double s = grid.cellSize();
  const Vec2 o = grid.origin();
  const Vec2 size = grid.worldSize();
  if (std::min(a.x, b.x) < o.x || std::max(a.x, b.x) > o.x + size.x || std::min(a.y, b.y) < o.y ||
      std::max(a.y, b.y) > o.y + size.y)
    return false;
  const int xlo = static_cast<int>(std::floor((std::min(a.x, b.x) - o.x) / s)) - 1;
  const int xhi = static_cast<int>(std::floor((std::max(a.x, b.x) - o.x) / s)) + 1;
  const int ylo = static_cast<int>(std::floor((std::min(a.y, b.y) - o.y) / s)) - 1;
  const int yhi = static_cast<int>(std::floor((std::max(a.y, b.y) - o.y) / s)) + 1;
  for (int y = ylo; y <= yhi; ++y)
    for (int x = xlo; x <= xhi; ++x)
      if (grid.blocked(x, y) &&
          segmentMeetsSquare(a, b, o.x + x * s, o.y + y * s, o.x + (x + 1) * s, o.y + (y + 1) * s))
        return false;
  return true;
}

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
