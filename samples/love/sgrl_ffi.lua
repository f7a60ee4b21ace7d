-- The sgrl C API (plugin/include/sgrl/sgrl.h) declared for LuaJIT's FFI: no compiled glue.
-- Only the calls and types this game uses; docs/lua.md shows how to declare more.
local ffi = require("ffi")

ffi.cdef [[
typedef enum sgrl_status { SGRL_OK = 0 } sgrl_status;
typedef struct sgrl_point { double x; double y; } sgrl_point;
typedef struct sgrl_agent_id { uint64_t bits; } sgrl_agent_id;
typedef struct sgrl_obstacle_id { uint64_t bits; } sgrl_obstacle_id;
typedef struct sgrl_world sgrl_world;

typedef struct sgrl_step_info {
  int32_t fixed_steps;
  int32_t reserved;
  double dropped_seconds;
  double alpha;
  double simulated_seconds;
} sgrl_step_info;

typedef struct sgrl_agent_def {
  double x, y, theta, radius, wheel_radius, track_width, decision_interval, safe_distance, release_margin,
      subgoal_tolerance, final_goal_tolerance, stuck_seconds, stuck_radius, lane_offset, look_ahead_margin;
  uint64_t user_data;
  int32_t use_obstacle_avoidance, replan_when_stuck, straighten_plan, look_ahead, hand_over, hold_course;
  uint32_t stamp;
} sgrl_agent_def;

typedef struct sgrl_agent_state {
  double x, y, theta, previous_x, previous_y, previous_theta, linear_velocity, angular_velocity, remaining_distance;
  int32_t status, action, policy, turning_in_place;
  uint64_t subgoal_index, subgoal_count, decisions, action_changes, avoiding_decisions, blocked_moves, replans,
      user_data;
} sgrl_agent_state;

typedef struct sgrl_event {
  int32_t kind;
  int32_t blocked_by;
  sgrl_agent_id agent;
  uint64_t user_data;
  uint64_t subgoal_index;
} sgrl_event;

typedef struct sgrl_map_info { int32_t width, height; double cell_size, origin_x, origin_y; } sgrl_map_info;

const char* sgrl_version(void);
int sgrl_abi_version(void);
const char* sgrl_last_error(void);
int sgrl_world_create(const char* nav_path, sgrl_world** out);
int sgrl_world_destroy(sgrl_world* world);
int sgrl_world_step(sgrl_world* world, double dt);
int sgrl_world_get_step_info(const sgrl_world* world, sgrl_step_info* out);
int sgrl_world_get_events(const sgrl_world* world, sgrl_event* events, size_t capacity, size_t* count);
int sgrl_world_get_map_info(const sgrl_world* world, sgrl_map_info* out);
int sgrl_world_get_map_cells(const sgrl_world* world, int32_t layer, uint8_t* cells, size_t capacity, size_t* count);
int sgrl_agent_def_default(sgrl_agent_def* def);
int sgrl_agent_add(sgrl_world* world, const sgrl_agent_def* def, sgrl_agent_id* out);
int sgrl_agent_set_goal(sgrl_world* world, sgrl_agent_id agent, double x, double y);
int sgrl_agent_get_state(const sgrl_world* world, sgrl_agent_id agent, sgrl_agent_state* out);
int sgrl_agent_get_path(const sgrl_world* world, sgrl_agent_id agent, sgrl_point* points, size_t capacity,
                        size_t* count);
int sgrl_world_set_obstacle_planning(sgrl_world* world, int32_t planning);
int sgrl_obstacle_add_box(sgrl_world* world, double cx, double cy, double half_w, double half_h, double angle,
                          sgrl_obstacle_id* out);
]]

local M = {
  ABI_VERSION = 1,
  AGENT_MOVING = 1,
  EVENT_GOAL_REACHED = 1,
  EVENT_BLOCKED_MOVE = 3,
  EVENT_STUCK = 5,
  MAP_BLOCKED = 0,
  MAP_PLANNING = 1,
  BUFFER_TOO_SMALL = 7,
}

-- Loads the shared library: SGRL_PLUGIN_LIBRARY if set, else the system's search path.
function M.load()
  local path = os.getenv("SGRL_PLUGIN_LIBRARY") or "sgrl_plugin"
  M.C = ffi.load(path)
  if M.C.sgrl_abi_version() ~= M.ABI_VERSION then
    error(("%s has ABI version %d; this game declares version %d"):format(path, M.C.sgrl_abi_version(),
                                                                       M.ABI_VERSION))
  end
  return M.C
end

-- Raises a Lua error with the library's message unless status is SGRL_OK.
function M.check(status, what)
  if status ~= 0 then error(what .. ": " .. ffi.string(M.C.sgrl_last_error()), 2) end
end

return M
