// AgentDef::skipVisibleSubgoals: before each decision an agent passes its subgoal while
// the next one is in sight on the planning grid. Truth: an exact segment / closed-square
// test over every cell near the segment, written here (not the world's traversal), and
// the tolerance rule of the paper for every other pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

struct SkipRun {
  int skips = 0;            ///< subgoals passed by sight
  int tolerancePasses = 0;  ///< subgoals passed within their tolerance
  AgentStatus status = AgentStatus::Moving;
};

/// Drives one agent from `from` to `to` on the office and checks every step's subgoal
/// passes against the brute-force sight test (skipping on) and the tolerance rule.
SkipRun driveAndCheck(Vec2 from, Vec2 to, double heading, bool skip) {
  SkipRun run;
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  if (!asset) return run;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return run;
  NavWorld& world = *made;
  AgentDef def = agentAt(from.x, from.y, heading);
  def.skipVisibleSubgoals = skip;
  const AgentId id = world.addAgent(def).value();
  EXPECT_EQ(world.setGoal(id, to).value().status, AgentStatus::Moving);
  const Grid& planning = world.planningGrid();
  const double tolerance = def.arbitration.subgoalTolerance;
  for (int k = 0; k < 20000; ++k) {
    const AgentState before = stateOf(world, id);
    stepOnce(world);
    const AgentState after = stateOf(world, id);
    run.status = after.status;
    const bool decided = after.decisions > before.decisions;
    // Skips come first, at the pose the step started from, and only before a decision:
    // they go on exactly while the next subgoal is in sight.
    std::size_t index = before.subgoalIndex;
    if (skip && decided) {
      while (index + 1 < before.subgoals.size() &&
             clearByBruteForce(planning, at(before.pose), before.subgoals[index + 1])) {
        ++index;
        ++run.skips;
      }
    }
    // The rest are the paper's passes, within tolerance of where the step ended.
    EXPECT_GE(after.subgoalIndex, index) << "step " << k << ": a subgoal in sight was not passed";
    for (std::size_t j = index; j < after.subgoalIndex; ++j) {
      const bool isFinal = j + 1 == after.subgoals.size();
      EXPECT_LE(dist(at(after.pose), after.subgoals[j]), isFinal ? def.arbitration.finalGoalTolerance : tolerance)
          << "step " << k << ": subgoal " << j << " passed neither by sight nor within tolerance";
      ++run.tolerancePasses;
    }
    if (after.status != AgentStatus::Moving) break;
  }
  return run;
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

TEST(NavWorldSkip, SubgoalsArePassedBySightOnlyWhereThePlanningGridShowsTheNextOne) {
  int skips = 0;
  for (const Route& route : kRoutes) {
    const SkipRun run = driveAndCheck(route.from, route.to, route.heading, true);
    EXPECT_EQ(run.status, AgentStatus::Arrived) << agentStatusName(run.status);
    skips += run.skips;
  }
  EXPECT_GT(skips, 0) << "no route skipped a subgoal: the check above was not exercised";
}

TEST(NavWorldSkip, OffEverySubgoalIsPassedWithinItsTolerance) {
  EXPECT_FALSE(AgentDef{}.skipVisibleSubgoals) << "the default must be the paper's rule";
  int passes = 0;
  for (const Route& route : kRoutes) {
    const SkipRun run = driveAndCheck(route.from, route.to, route.heading, false);
    EXPECT_EQ(run.status, AgentStatus::Arrived) << agentStatusName(run.status);
    passes += run.tolerancePasses;
  }
  EXPECT_GT(passes, 3) << "the routes passed no intermediate subgoal";
}

}  // namespace
}  // namespace sgrl::test
