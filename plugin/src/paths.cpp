// Paths for C: an agent's plan (its subgoals) and a plain path query on the level.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "buffers.h"
#include "errors.h"
#include "world_state.h"

static_assert(static_cast<int>(sgrl::PathStatus::Found) == SGRL_PATH_FOUND);
static_assert(static_cast<int>(sgrl::PathStatus::StartBlocked) == SGRL_PATH_START_BLOCKED);
static_assert(static_cast<int>(sgrl::PathStatus::GoalBlocked) == SGRL_PATH_GOAL_BLOCKED);
static_assert(static_cast<int>(sgrl::PathStatus::Unreachable) == SGRL_PATH_UNREACHABLE);

namespace sgrl::plugin {

sgrl_status requireNearMap(const char* call, const char* what, const Grid& grid, double x, double y) {
  constexpr double kMostCells = 1073741824.0;  // 2^30: any cell index within fits an int
  const double cellX = (x - grid.origin().x) / grid.cellSize();
  const double cellY = (y - grid.origin().y) / grid.cellSize();
  if (std::fabs(cellX) <= kMostCells && std::fabs(cellY) <= kMostCells) return SGRL_OK;
  return fail(SGRL_ERROR_INVALID_ARGUMENT, std::string(call) + ": " + what + " (" + std::to_string(x) + ", " +
                                               std::to_string(y) +
                                               ") is far outside the map; pass a point of the level, world units");
}

}  // namespace sgrl::plugin

extern "C" {

sgrl_status sgrl_agent_get_path(const sgrl_world* world, sgrl_agent_id agent, sgrl_point* points, size_t capacity,
                                size_t* count) {
  constexpr const char* call = "sgrl_agent_get_path";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, count);
    sgrl::Result<sgrl::AgentState> state = world->world.agent(sgrl::plugin::toCpp(agent));
    if (!state) return sgrl::plugin::failFrom(call, state.error());
    const std::vector<sgrl::Vec2>& subgoals = state->subgoals;
    return sgrl::plugin::handBack(call, points, capacity, count, subgoals.size(), [&](sgrl_point* out) {
      for (const sgrl::Vec2& subgoal : subgoals) *out++ = sgrl_point{subgoal.x, subgoal.y};
    });
  });
}

sgrl_status sgrl_world_find_path(const sgrl_world* world, double start_x, double start_y, double goal_x, double goal_y,
                                 sgrl_point* points, size_t capacity, size_t* count, sgrl_path_info* info) {
  constexpr const char* call = "sgrl_world_find_path";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, count);
    SGRL_REQUIRE_FINITE(call, start_x);
    SGRL_REQUIRE_FINITE(call, start_y);
    SGRL_REQUIRE_FINITE(call, goal_x);
    SGRL_REQUIRE_FINITE(call, goal_y);
    const sgrl::NavAsset& asset = world->world.asset();
    const sgrl::Grid& planning = asset.planningGrid();
    if (sgrl_status s = sgrl::plugin::requireNearMap(call, "the start", planning, start_x, start_y); s != SGRL_OK)
      return s;
    if (sgrl_status s = sgrl::plugin::requireNearMap(call, "the goal", planning, goal_x, goal_y); s != SGRL_OK)
      return s;
    sgrl::GridPath& path = world->path;
    (void)asset.findPath(planning.worldToCell({start_x, start_y}), planning.worldToCell({goal_x, goal_y}), world->query,
                         path, world->world.def().snapRadius);
    if (info != nullptr) {
      *info = sgrl_path_info{};
      info->result = static_cast<std::int32_t>(path.status);
      info->start_snapped = path.startSnapped ? 1 : 0;
      info->goal_snapped = path.goalSnapped ? 1 : 0;
      info->length = path.found() ? path.length * planning.cellSize() : 0.0;
    }
    const std::size_t needed = path.found() ? path.waypoints.size() : 0;
    return sgrl::plugin::handBack(call, points, capacity, count, needed, [&](sgrl_point* out) {
      for (const sgrl::Cell& cell : path.waypoints) {
        const sgrl::Vec2 centre = planning.cellCenter(cell.x, cell.y);
        *out++ = sgrl_point{centre.x, centre.y};
      }
    });
  });
}

}  // extern "C"
