// The C plugin against two independent answers: the C++ NavWorld driven with the same
// calls (every agent's state and every event, bit for bit, every step), and grid A* on
// the planning grid for sgrl_world_find_path's lengths.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "../world/world_test_support.h"
#include "sgrl/grid_astar.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "sgrl/sgrl.h"

namespace sgrl::test {
namespace {

/// A plugin world made from bytes, destroyed with the test.
struct CWorld {
  sgrl_world* world = nullptr;
  ~CWorld() { (void)sgrl_world_destroy(world); }
};

#define EXPECT_C_OK(call) EXPECT_EQ((call), SGRL_OK) << #call << ": " << sgrl_last_error()

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The C state equals the C++ one, field by field, bits for doubles.
void expectSameState(const sgrl_agent_state& c, const AgentState& cpp, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_TRUE(sameBits(c.x, cpp.pose.x) && sameBits(c.y, cpp.pose.y) && sameBits(c.theta, cpp.pose.theta))
      << c.x << "," << c.y << "," << c.theta << " vs " << str(cpp.pose);
  EXPECT_TRUE(sameBits(c.previous_x, cpp.previousPose.x) && sameBits(c.previous_y, cpp.previousPose.y) &&
              sameBits(c.previous_theta, cpp.previousPose.theta));
  EXPECT_TRUE(sameBits(c.linear_velocity, cpp.velocity.linear) && sameBits(c.angular_velocity, cpp.velocity.angular));
  EXPECT_TRUE(sameBits(c.remaining_distance, cpp.remainingDistance));
  EXPECT_EQ(c.status, static_cast<int>(cpp.status));
  EXPECT_EQ(c.action, cpp.action ? static_cast<int>(*cpp.action) : SGRL_ACTION_NONE);
  EXPECT_EQ(c.policy, static_cast<int>(cpp.mdp));
  EXPECT_EQ(c.turning_in_place != 0, cpp.turningInPlace);
  EXPECT_EQ(c.subgoal_index, cpp.subgoalIndex);
  EXPECT_EQ(c.subgoal_count, cpp.subgoals.size());
  EXPECT_EQ(c.decisions, cpp.decisions);
  EXPECT_EQ(c.action_changes, cpp.actionChanges);
  EXPECT_EQ(c.avoiding_decisions, cpp.avoidingDecisions);
  EXPECT_EQ(c.blocked_moves, cpp.blockedMoves);
  EXPECT_EQ(c.replans, cpp.replans);
  EXPECT_EQ(c.user_data, cpp.userData);
}

TEST(PluginVsNavWorld, TheSameCallsGiveTheSameBitsEveryStep) {
  const std::shared_ptr<const NavAsset> office = officeAsset();
  ASSERT_NE(office, nullptr);
  const std::vector<std::uint8_t> bytes = office->serialize();
  Result<NavAsset> loaded = NavAsset::load(bytes.data(), bytes.size());
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  SGRL_MAKE_WORLD(cpp, std::make_shared<const NavAsset>(std::move(*loaded)));
  CWorld c;
  ASSERT_EQ(sgrl_world_create_from_memory(bytes.data(), bytes.size(), &c.world), SGRL_OK) << sgrl_last_error();

  struct Route {
    double x, y, goalX, goalY;
    bool tight;  // tightSpacesAgentDef / sgrl_agent_def_tight_spaces instead of the paper's agent
  };
  const Route routes[] = {{3.5, 3.5, 46.3, 46.6, false},  {16.5, 18.5, 5.5, 44.5, false},
                          {44.5, 5.5, 15.5, 35.5, false}, {24.5, 44.5, 32.5, 17.5, false},
                          {5.5, 25.5, 44.5, 25.5, false}, {44.5, 44.5, 3.5, 10.5, true}};
  std::vector<AgentId> cppAgents;
  std::vector<sgrl_agent_id> cAgents;
  for (std::size_t i = 0; i < std::size(routes); ++i) {
    const Route& r = routes[i];
    AgentDef cppDef = r.tight ? tightSpacesAgentDef() : AgentDef{};
    cppDef.pose = {r.x, r.y, 0.25 * static_cast<double>(i)};
    cppDef.userData = 7 + i;
    Result<AgentId> id = cpp.addAgent(cppDef);
    ASSERT_TRUE(id.ok()) << id.message();
    sgrl_agent_def def;
    ASSERT_EQ(r.tight ? sgrl_agent_def_tight_spaces(&def) : sgrl_agent_def_default(&def), SGRL_OK);
    def.x = r.x;
    def.y = r.y;
    def.theta = 0.25 * static_cast<double>(i);
    def.user_data = 7 + i;
    sgrl_agent_id cId{};
    ASSERT_EQ(sgrl_agent_add(c.world, &def, &cId), SGRL_OK) << sgrl_last_error();
    // Handles carry the same slot and generation as C++'s (the world tags differ).
    EXPECT_EQ(cId.bits & 0xFFFFFFFFFFFFu, std::uint64_t{id->index1} | (std::uint64_t{id->generation} << 32));
    ASSERT_TRUE(cpp.setGoal(*id, {r.goalX, r.goalY}).ok());
    EXPECT_C_OK(sgrl_agent_set_goal(c.world, cId, r.goalX, r.goalY));
    cppAgents.push_back(*id);
    cAgents.push_back(cId);
  }

  ObstacleId cppCrate;
  sgrl_obstacle_id cCrate{};
  std::size_t eventsSeen = 0;
  for (int step = 0; step < 2000; ++step) {
    // Changes on both sides at the same steps: an obstacle added, moved, removed; a
    // teleport; a goal cleared and set again.
    if (step == 40) {
      Result<ObstacleId> added = cpp.addObstacle(BoxShape{0.6, 0.3}, {{30.5, 30.5}, 0.4});
      const sgrl_status cAdded = sgrl_obstacle_add_box(c.world, 30.5, 30.5, 0.6, 0.3, 0.4, &cCrate);
      ASSERT_TRUE(added.ok()) << added.message();
      ASSERT_EQ(cAdded, SGRL_OK) << sgrl_last_error();
      cppCrate = *added;
    }
    if (step == 120) {
      EXPECT_TRUE(cpp.moveObstacle(cppCrate, {{20.5, 25.5}, -0.3}).ok());
      EXPECT_C_OK(sgrl_obstacle_move(c.world, cCrate, 20.5, 25.5, -0.3));
    }
    if (step == 300) {
      EXPECT_TRUE(cpp.removeObstacle(cppCrate).ok());
      EXPECT_C_OK(sgrl_obstacle_remove(c.world, cCrate));
    }
    if (step == 200) {
      const bool teleported = cpp.teleport(cppAgents[4], {10.5, 25.5, 1.0}).ok();
      EXPECT_EQ(teleported, sgrl_agent_teleport(c.world, cAgents[4], 10.5, 25.5, 1.0) == SGRL_OK);
    }
    if (step == 250) {
      EXPECT_TRUE(cpp.clearGoal(cppAgents[1]).ok());
      EXPECT_C_OK(sgrl_agent_clear_goal(c.world, cAgents[1]));
    }
    if (step == 260) {
      EXPECT_TRUE(cpp.setGoal(cppAgents[1], {44.5, 44.5}).ok());
      EXPECT_C_OK(sgrl_agent_set_goal(c.world, cAgents[1], 44.5, 44.5));
    }
    // Jittery frames, the same on both sides, and one hitch (beyond maxFixedStepsPerCall).
    double frame = (step % 3 == 0) ? 1.0 / 60.0 : (step % 3 == 1 ? 0.1 : 0.3);
    if (step == 500) frame = 2.0;
    Result<NavStepInfo> info = cpp.step(frame);
    ASSERT_TRUE(info.ok());
    ASSERT_EQ(sgrl_world_step(c.world, frame), SGRL_OK) << sgrl_last_error();
    sgrl_step_info cInfo{};
    EXPECT_C_OK(sgrl_world_get_step_info(c.world, &cInfo));
    EXPECT_EQ(cInfo.fixed_steps, info->fixedSteps);
    EXPECT_TRUE(sameBits(cInfo.alpha, info->alpha));
    EXPECT_TRUE(sameBits(cInfo.dropped_seconds, info->droppedSeconds));
    EXPECT_TRUE(sameBits(cInfo.simulated_seconds, cpp.simulatedSeconds()));

    const std::vector<NavEvent> cppEvents = copyEvents(cpp);
    std::size_t count = 0;
    EXPECT_C_OK(sgrl_world_get_events(c.world, nullptr, 0, &count));
    ASSERT_EQ(count, cppEvents.size()) << "step " << step;
    std::vector<sgrl_event> cEvents(count);
    EXPECT_C_OK(sgrl_world_get_events(c.world, cEvents.data(), cEvents.size(), &count));
    for (std::size_t e = 0; e < count; ++e) {
      EXPECT_EQ(cEvents[e].kind, static_cast<int>(cppEvents[e].kind));
      EXPECT_EQ(cEvents[e].blocked_by, static_cast<int>(cppEvents[e].blockedBy));
      EXPECT_EQ(cEvents[e].user_data, cppEvents[e].userData);
      EXPECT_EQ(cEvents[e].subgoal_index, cppEvents[e].subgoalIndex);
      bool sameAgent = false;
      for (std::size_t i = 0; i < cAgents.size(); ++i)
        if (cppEvents[e].agent == cppAgents[i]) sameAgent = cEvents[e].agent.bits == cAgents[i].bits;
      EXPECT_TRUE(sameAgent);
    }
    eventsSeen += count;

    const std::vector<AgentId> cppMoved = copyMoved(cpp);
    EXPECT_C_OK(sgrl_world_get_moved_agents(c.world, nullptr, 0, &count));
    EXPECT_EQ(count, cppMoved.size());

    for (std::size_t i = 0; i < cAgents.size(); ++i) {
      sgrl_agent_state state{};
      EXPECT_C_OK(sgrl_agent_get_state(c.world, cAgents[i], &state));
      expectSameState(state, stateOf(cpp, cppAgents[i]),
                      "step " + std::to_string(step) + " agent " + std::to_string(i));
      std::vector<sgrl_point> path(state.subgoal_count);
      EXPECT_C_OK(sgrl_agent_get_path(c.world, cAgents[i], path.data(), path.size(), &count));
      const std::vector<Vec2> subgoals = stateOf(cpp, cppAgents[i]).subgoals;
      ASSERT_EQ(count, subgoals.size());
      for (std::size_t k = 0; k < count; ++k)
        EXPECT_TRUE(sameBits(path[k].x, subgoals[k].x) && sameBits(path[k].y, subgoals[k].y));
    }
    if (::testing::Test::HasFailure()) break;  // one step's differences are enough to read
  }
  EXPECT_GT(eventsSeen, std::size(routes)) << "the agents passed subgoals and arrived";
  int arrived = 0;
  for (AgentId id : cppAgents) arrived += stateOf(cpp, id).status == AgentStatus::Arrived ? 1 : 0;
  EXPECT_GE(arrived, 3) << "most of the office routes end within the 2000 frames (about 240 s)";
  std::printf("plugin vs NavWorld: %zu events, %d of %zu arrived, the same bits throughout\n", eventsSeen, arrived,
              std::size(routes));
}

/// The C def's fields, read back into C++ names, equal `from`'s.
void expectFilledFrom(const sgrl_agent_def& c, const AgentDef& from) {
  EXPECT_EQ(c.stamp, SGRL_DEF_STAMP);
  EXPECT_EQ(c.x, from.pose.x);
  EXPECT_EQ(c.theta, from.pose.theta);
  EXPECT_EQ(c.radius, from.robot.radius);
  EXPECT_EQ(c.wheel_radius, from.robot.wheelRadius);
  EXPECT_EQ(c.track_width, from.robot.trackWidth);
  EXPECT_EQ(c.decision_interval, from.robot.decisionInterval);
  EXPECT_EQ(c.safe_distance, from.arbitration.safeDistance);
  EXPECT_EQ(c.release_margin, from.arbitration.releaseMargin);
  EXPECT_EQ(c.subgoal_tolerance, from.arbitration.subgoalTolerance);
  EXPECT_EQ(c.final_goal_tolerance, from.arbitration.finalGoalTolerance);
  EXPECT_EQ(c.hand_over, static_cast<int>(from.arbitration.handOver));
  EXPECT_EQ(c.stuck_seconds, from.stuckSeconds);
  EXPECT_EQ(c.stuck_radius, from.stuckRadius);
  EXPECT_EQ(c.lane_offset, from.laneOffset);
  EXPECT_EQ(c.look_ahead_margin, from.lookAheadMargin);
  EXPECT_EQ(c.look_ahead != 0, from.lookAhead);
  EXPECT_EQ(c.straighten_plan != 0, from.straightenPlan);
  EXPECT_EQ(c.hold_course != 0, from.holdCourse);
  EXPECT_EQ(c.use_obstacle_avoidance != 0, from.useObstacleAvoidance);
  EXPECT_EQ(c.replan_when_stuck != 0, from.replanWhenStuck);
  EXPECT_EQ(c.user_data, from.userData);
}

TEST(PluginVsNavWorld, DefFillsAreTheCppDefaults) {
  sgrl_agent_def def;
  ASSERT_EQ(sgrl_agent_def_default(&def), SGRL_OK);
  expectFilledFrom(def, AgentDef{});
  ASSERT_EQ(sgrl_agent_def_tight_spaces(&def), SGRL_OK);
  expectFilledFrom(def, tightSpacesAgentDef());
  EXPECT_NE(tightSpacesAgentDef().lookAhead, AgentDef{}.lookAhead) << "the two fills differ";
  sgrl_world_def world;
  ASSERT_EQ(sgrl_world_def_default(&world), SGRL_OK);
  const NavWorldDef cpp;
  EXPECT_EQ(world.fixed_step_seconds, cpp.fixedStepSeconds);
  EXPECT_EQ(world.max_fixed_steps, cpp.maxFixedStepsPerCall);
  EXPECT_EQ(world.snap_radius, cpp.snapRadius);
  EXPECT_EQ(world.decision_workers, cpp.decisionWorkers);
  EXPECT_EQ(world.stagger_decisions != 0, cpp.staggerDecisions);
  EXPECT_EQ(world.stamp, SGRL_DEF_STAMP);
}

TEST(PluginVsNavWorld, FindPathLengthsAreGridAStarLengths) {
  const std::shared_ptr<const NavAsset> office = officeAsset();
  ASSERT_NE(office, nullptr);
  const std::vector<std::uint8_t> bytes = office->serialize();
  CWorld c;
  ASSERT_EQ(sgrl_world_create_from_memory(bytes.data(), bytes.size(), &c.world), SGRL_OK) << sgrl_last_error();
  const Grid& planning = office->planningGrid();
  std::mt19937_64 random(11);
  std::uniform_int_distribution<int> column(0, planning.width() - 1), row(0, planning.height() - 1);
  GridAStarWorkspace workspace;
  int found = 0, checked = 0;
  while (checked < 300) {
    const Cell from{column(random), row(random)}, to{column(random), row(random)};
    const GridPath truth = gridAStar(planning, from, to, workspace);
    const Vec2 a = planning.cellCenter(from.x, from.y), b = planning.cellCenter(to.x, to.y);
    std::size_t count = 0;
    sgrl_path_info info{};
    EXPECT_C_OK(sgrl_world_find_path(c.world, a.x, a.y, b.x, b.y, nullptr, 0, &count, &info));
    ++checked;
    EXPECT_EQ(info.result, static_cast<int>(truth.status)) << from.x << "," << from.y << " -> " << to.x << "," << to.y;
    if (!truth.found()) {
      EXPECT_EQ(count, 0u);
      continue;
    }
    ++found;
    EXPECT_NEAR(info.length, truth.length * planning.cellSize(), 1e-9);
    std::vector<sgrl_point> points(count);
    EXPECT_C_OK(sgrl_world_find_path(c.world, a.x, a.y, b.x, b.y, points.data(), points.size(), &count, &info));
    // The ends are the cells A* used (after snapping).
    EXPECT_EQ(planning.worldToCell({points.front().x, points.front().y}), truth.start);
    EXPECT_EQ(planning.worldToCell({points.back().x, points.back().y}), truth.goal);
  }
  EXPECT_GT(found, 100) << "most random pairs of the office are connected (after snapping)";
}

TEST(PluginVsNavWorld, MapCellsAreTheLevelsGridAndTheWorldsPlanningGrid) {
  const std::shared_ptr<const NavAsset> office = officeAsset();
  ASSERT_NE(office, nullptr);
  const std::vector<std::uint8_t> bytes = office->serialize();
  CWorld c;
  ASSERT_EQ(sgrl_world_create_from_memory(bytes.data(), bytes.size(), &c.world), SGRL_OK) << sgrl_last_error();
  sgrl_map_info info{};
  EXPECT_C_OK(sgrl_world_get_map_info(c.world, &info));
  const Grid& grid = office->grid();
  EXPECT_EQ(info.width, grid.width());
  EXPECT_EQ(info.height, grid.height());
  EXPECT_EQ(info.cell_size, grid.cellSize());
  EXPECT_EQ(info.origin_x, grid.origin().x);
  EXPECT_EQ(info.origin_y, grid.origin().y);
  const std::pair<sgrl_map_layer, const Grid*> layers[] = {{SGRL_MAP_BLOCKED, &grid},
                                                           {SGRL_MAP_PLANNING, &office->planningGrid()}};
  for (const auto& [layer, truth] : layers) {
    std::size_t count = 0;
    EXPECT_C_OK(sgrl_world_get_map_cells(c.world, layer, nullptr, 0, &count));
    ASSERT_EQ(count, grid.cellCount());
    std::vector<std::uint8_t> cells(count - 1);
    EXPECT_EQ(sgrl_world_get_map_cells(c.world, layer, cells.data(), cells.size(), &count),
              SGRL_ERROR_BUFFER_TOO_SMALL);
    cells.resize(count, 7);
    EXPECT_C_OK(sgrl_world_get_map_cells(c.world, layer, cells.data(), cells.size(), &count));
    std::size_t differences = 0;
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x)
        differences += cells[static_cast<std::size_t>(y * grid.width() + x)] != (truth->blocked(x, y) ? 1 : 0);
    EXPECT_EQ(differences, 0u) << "layer " << layer;
  }
  // With repair set, an added box enters planning as it does in the C++ world.
  EXPECT_EQ(sgrl_world_set_obstacle_planning(c.world, 2), SGRL_ERROR_INVALID_ARGUMENT);
  EXPECT_C_OK(sgrl_world_set_obstacle_planning(c.world, SGRL_OBSTACLE_REPAIR));
  sgrl_obstacle_id box{};
  EXPECT_C_OK(sgrl_obstacle_add_box(c.world, 25.5, 30.0, 1.0, 1.0, 0.0, &box));
  Result<NavWorld> cpp = NavWorld::create(office);
  ASSERT_TRUE(cpp.ok());
  ASSERT_TRUE(cpp->addObstacle(BoxShape{1.0, 1.0}, {{25.5, 30.0}, 0.0}, ObstaclePlanning::Repair).ok());
  std::size_t cellCount = 0;
  std::vector<std::uint8_t> repaired(grid.cellCount());
  EXPECT_C_OK(sgrl_world_get_map_cells(c.world, SGRL_MAP_PLANNING, repaired.data(), repaired.size(), &cellCount));
  std::size_t differences = 0, changed = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const std::uint8_t cell = repaired[static_cast<std::size_t>(y * grid.width() + x)];
      differences += cell != (cpp->planningGrid().blocked(x, y) ? 1 : 0);
      changed += cell != (office->planningGrid().blocked(x, y) ? 1 : 0);
    }
  EXPECT_EQ(differences, 0u);
  EXPECT_GT(changed, 0u) << "the repaired box shows in the planning layer";
  EXPECT_EQ(sgrl_world_get_map_cells(c.world, 5, nullptr, 0, nullptr), SGRL_ERROR_INVALID_ARGUMENT);
  std::size_t count = 0;
  EXPECT_EQ(sgrl_world_get_map_cells(c.world, 5, nullptr, 0, &count), SGRL_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(sgrl_last_error()).find("layer 5"), std::string::npos) << sgrl_last_error();
}

}  // namespace
}  // namespace sgrl::test
