// sgrl_agent_*: agent defs, adding, goals, teleports, state and removal.
#include <cstdint>
#include <string>

#include "errors.h"
#include "world_state.h"

using sgrl::plugin::fail;
using sgrl::plugin::failFrom;
using sgrl::plugin::toC;
using sgrl::plugin::toCpp;

static_assert(static_cast<int>(sgrl::AgentStatus::Idle) == SGRL_AGENT_IDLE);
static_assert(static_cast<int>(sgrl::AgentStatus::Moving) == SGRL_AGENT_MOVING);
static_assert(static_cast<int>(sgrl::AgentStatus::Arrived) == SGRL_AGENT_ARRIVED);
static_assert(static_cast<int>(sgrl::AgentStatus::Unreachable) == SGRL_AGENT_UNREACHABLE);
static_assert(static_cast<int>(sgrl::AgentStatus::Stuck) == SGRL_AGENT_STUCK);
static_assert(static_cast<int>(sgrl::Action::Forward) == SGRL_ACTION_FORWARD);
static_assert(static_cast<int>(sgrl::Action::Left) == SGRL_ACTION_LEFT);
static_assert(static_cast<int>(sgrl::Action::Right) == SGRL_ACTION_RIGHT);
static_assert(static_cast<int>(sgrl::MdpKind::SubgoalApproaching) == SGRL_POLICY_SUBGOAL_APPROACHING);
static_assert(static_cast<int>(sgrl::MdpKind::ObstacleAvoiding) == SGRL_POLICY_OBSTACLE_AVOIDING);

namespace {

/// The C++ def of a filled C def; INVALID_ARGUMENT for an unfilled one or a NaN pose
/// (the other fields are checked by NavWorld::addAgent, which names them).
sgrl_status toAgentDef(const sgrl_agent_def& in, sgrl::AgentDef& out) {
  constexpr const char* call = "sgrl_agent_add";
  if (in.stamp != SGRL_DEF_STAMP)
    return fail(SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_agent_add: the agent def was never filled; call sgrl_agent_def_default on it, then set x, y, "
                "theta");
  SGRL_REQUIRE_FINITE(call, in.x);
  SGRL_REQUIRE_FINITE(call, in.y);
  SGRL_REQUIRE_FINITE(call, in.theta);
  out.pose = {in.x, in.y, in.theta};
  out.robot.radius = in.radius;
  out.robot.wheelRadius = in.wheel_radius;
  out.robot.trackWidth = in.track_width;
  out.robot.decisionInterval = in.decision_interval;
  out.arbitration.safeDistance = in.safe_distance;
  out.arbitration.releaseMargin = in.release_margin;
  out.arbitration.subgoalTolerance = in.subgoal_tolerance;
  out.arbitration.finalGoalTolerance = in.final_goal_tolerance;
  out.stuckSeconds = in.stuck_seconds;
  out.stuckRadius = in.stuck_radius;
  out.laneOffset = in.lane_offset;
  out.userData = in.user_data;
  out.useObstacleAvoidance = in.use_obstacle_avoidance != 0;
  out.replanWhenStuck = in.replan_when_stuck != 0;
  return SGRL_OK;
}

sgrl_agent_state toState(const sgrl::AgentState& in) {
  sgrl_agent_state out{};
  out.x = in.pose.x;
  out.y = in.pose.y;
  out.theta = in.pose.theta;
  out.previous_x = in.previousPose.x;
  out.previous_y = in.previousPose.y;
  out.previous_theta = in.previousPose.theta;
  out.linear_velocity = in.velocity.linear;
  out.angular_velocity = in.velocity.angular;
  out.remaining_distance = in.remainingDistance;
  out.status = static_cast<std::int32_t>(in.status);
  out.action = in.action ? static_cast<std::int32_t>(*in.action) : SGRL_ACTION_NONE;
  out.policy = static_cast<std::int32_t>(in.mdp);
  out.turning_in_place = in.turningInPlace ? 1 : 0;
  out.subgoal_index = in.subgoalIndex;
  out.subgoal_count = in.subgoals.size();
  out.decisions = in.decisions;
  out.action_changes = in.actionChanges;
  out.avoiding_decisions = in.avoidingDecisions;
  out.blocked_moves = in.blockedMoves;
  out.replans = in.replans;
  out.user_data = in.userData;
  return out;
}

}  // namespace

extern "C" {

sgrl_status sgrl_agent_def_default(sgrl_agent_def* def) {
  constexpr const char* call = "sgrl_agent_def_default";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, def);
    const sgrl::AgentDef defaults;
    *def = sgrl_agent_def{};
    def->x = defaults.pose.x;
    def->y = defaults.pose.y;
    def->theta = defaults.pose.theta;
    def->radius = defaults.robot.radius;
    def->wheel_radius = defaults.robot.wheelRadius;
    def->track_width = defaults.robot.trackWidth;
    def->decision_interval = defaults.robot.decisionInterval;
    def->safe_distance = defaults.arbitration.safeDistance;
    def->release_margin = defaults.arbitration.releaseMargin;
    def->subgoal_tolerance = defaults.arbitration.subgoalTolerance;
    def->final_goal_tolerance = defaults.arbitration.finalGoalTolerance;
    def->stuck_seconds = defaults.stuckSeconds;
    def->stuck_radius = defaults.stuckRadius;
    def->lane_offset = defaults.laneOffset;
    def->user_data = defaults.userData;
    def->use_obstacle_avoidance = defaults.useObstacleAvoidance ? 1 : 0;
    def->replan_when_stuck = defaults.replanWhenStuck ? 1 : 0;
    def->stamp = SGRL_DEF_STAMP;
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_add(sgrl_world* world, const sgrl_agent_def* def, sgrl_agent_id* out) {
  constexpr const char* call = "sgrl_agent_add";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = sgrl_agent_id{0};
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, def);
    sgrl::AgentDef converted;
    if (sgrl_status s = toAgentDef(*def, converted); s != SGRL_OK) return s;
    sgrl::Result<sgrl::AgentId> added = world->world.addAgent(converted);
    if (!added) return failFrom(call, added.error());
    *out = toC(*added);
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_remove(sgrl_world* world, sgrl_agent_id agent) {
  constexpr const char* call = "sgrl_agent_remove";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    if (sgrl::Status s = world->world.removeAgent(toCpp(agent)); !s) return failFrom(call, s.error());
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_set_goal(sgrl_world* world, sgrl_agent_id agent, double x, double y) {
  constexpr const char* call = "sgrl_agent_set_goal";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_FINITE(call, x);
    SGRL_REQUIRE_FINITE(call, y);
    const sgrl::Grid& planning = world->world.asset().planningGrid();
    if (sgrl_status s = sgrl::plugin::requireNearMap(call, "the goal", planning, x, y); s != SGRL_OK) return s;
    sgrl::Result<sgrl::GoalPlan> plan = world->world.setGoal(toCpp(agent), {x, y});
    if (!plan) return failFrom(call, plan.error());
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_clear_goal(sgrl_world* world, sgrl_agent_id agent) {
  constexpr const char* call = "sgrl_agent_clear_goal";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    if (sgrl::Status s = world->world.clearGoal(toCpp(agent)); !s) return failFrom(call, s.error());
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_teleport(sgrl_world* world, sgrl_agent_id agent, double x, double y, double theta) {
  constexpr const char* call = "sgrl_agent_teleport";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_FINITE(call, x);
    SGRL_REQUIRE_FINITE(call, y);
    SGRL_REQUIRE_FINITE(call, theta);
    sgrl::Result<sgrl::AgentStatus> moved = world->world.teleport(toCpp(agent), {x, y, theta});
    if (!moved) return failFrom(call, moved.error());
    return SGRL_OK;
  });
}

sgrl_status sgrl_agent_get_state(const sgrl_world* world, sgrl_agent_id agent, sgrl_agent_state* out) {
  constexpr const char* call = "sgrl_agent_get_state";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, out);
    sgrl::Result<sgrl::AgentState> state = world->world.agent(toCpp(agent));
    if (!state) return failFrom(call, state.error());
    *out = toState(*state);
    return SGRL_OK;
  });
}

}  // extern "C"
