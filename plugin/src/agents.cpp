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
static_assert(static_cast<int>(sgrl::HandOverRule::NearestReading) == SGRL_HAND_OVER_NEAREST_READING);
static_assert(static_cast<int>(sgrl::HandOverRule::BlockedWay) == SGRL_HAND_OVER_BLOCKED_WAY);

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
  out.lookAheadMargin = in.look_ahead_margin;
  out.userData = in.user_data;
  out.useObstacleAvoidance = in.use_obstacle_avoidance != 0;
  out.replanWhenStuck = in.replan_when_stuck != 0;
  out.straightenPlan = in.straighten_plan != 0;
  out.lookAhead = in.look_ahead != 0;
  out.holdCourse = in.hold_course != 0;
  if (in.hand_over != SGRL_HAND_OVER_NEAREST_READING && in.hand_over != SGRL_HAND_OVER_BLOCKED_WAY)
    return fail(SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add: hand_over is " + std::to_string(in.hand_over) +
                                                 "; use SGRL_HAND_OVER_NEAREST_READING or SGRL_HAND_OVER_BLOCKED_WAY");
  out.arbitration.handOver = static_cast<sgrl::HandOverRule>(in.hand_over);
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

/// Writes every field of the C def from `from`, and the stamp.
sgrl_status fillDef(const char* call, const sgrl::AgentDef& from, sgrl_agent_def* def) {
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, def);
    *def = sgrl_agent_def{};
    def->x = from.pose.x;
    def->y = from.pose.y;
    def->theta = from.pose.theta;
    def->radius = from.robot.radius;
    def->wheel_radius = from.robot.wheelRadius;
    def->track_width = from.robot.trackWidth;
    def->decision_interval = from.robot.decisionInterval;
    def->safe_distance = from.arbitration.safeDistance;
    def->release_margin = from.arbitration.releaseMargin;
    def->subgoal_tolerance = from.arbitration.subgoalTolerance;
    def->final_goal_tolerance = from.arbitration.finalGoalTolerance;
    def->stuck_seconds = from.stuckSeconds;
    def->stuck_radius = from.stuckRadius;
    def->lane_offset = from.laneOffset;
    def->look_ahead_margin = from.lookAheadMargin;
    def->user_data = from.userData;
    def->use_obstacle_avoidance = from.useObstacleAvoidance ? 1 : 0;
    def->replan_when_stuck = from.replanWhenStuck ? 1 : 0;
    def->straighten_plan = from.straightenPlan ? 1 : 0;
    def->look_ahead = from.lookAhead ? 1 : 0;
    def->hold_course = from.holdCourse ? 1 : 0;
    def->hand_over = static_cast<std::int32_t>(from.arbitration.handOver);
    def->stamp = SGRL_DEF_STAMP;
    return SGRL_OK;
  });
}

}  // namespace

extern "C" {

sgrl_status sgrl_agent_def_default(sgrl_agent_def* def) {
  return fillDef("sgrl_agent_def_default", sgrl::AgentDef{}, def);
}

sgrl_status sgrl_agent_def_tight_spaces(sgrl_agent_def* def) {
  return fillDef("sgrl_agent_def_tight_spaces", sgrl::tightSpacesAgentDef(), def);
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
