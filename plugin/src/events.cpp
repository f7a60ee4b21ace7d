// The step's results for C: events and moved agents, copied at each step and handed back
// with the count protocol.
#include <algorithm>
#include <cstdint>

#include "buffers.h"
#include "errors.h"
#include "world_state.h"

// The C constants are the C++ enumerators' values; these keep them so.
static_assert(static_cast<int>(sgrl::NavEventKind::SubgoalReached) == SGRL_EVENT_SUBGOAL_REACHED);
static_assert(static_cast<int>(sgrl::NavEventKind::GoalReached) == SGRL_EVENT_GOAL_REACHED);
static_assert(static_cast<int>(sgrl::NavEventKind::PathNotFound) == SGRL_EVENT_PATH_NOT_FOUND);
static_assert(static_cast<int>(sgrl::NavEventKind::BlockedMove) == SGRL_EVENT_BLOCKED_MOVE);
static_assert(static_cast<int>(sgrl::NavEventKind::Replanned) == SGRL_EVENT_REPLANNED);
static_assert(static_cast<int>(sgrl::NavEventKind::Stuck) == SGRL_EVENT_STUCK);
static_assert(static_cast<int>(sgrl::BodyKind::Map) == SGRL_BODY_MAP);
static_assert(static_cast<int>(sgrl::BodyKind::Boundary) == SGRL_BODY_BOUNDARY);
static_assert(static_cast<int>(sgrl::BodyKind::Obstacle) == SGRL_BODY_OBSTACLE);
static_assert(static_cast<int>(sgrl::BodyKind::Agent) == SGRL_BODY_AGENT);

namespace sgrl::plugin {

void recordStep(sgrl_world& world, const NavStepInfo& info) {
  world.stepInfo.fixed_steps = info.fixedSteps;
  world.stepInfo.dropped_seconds = info.droppedSeconds;
  world.stepInfo.alpha = info.alpha;
  world.stepInfo.simulated_seconds = world.world.simulatedSeconds();
  world.events.clear();
  for (const NavEvent& event : world.world.events()) {
    sgrl_event converted{};
    converted.kind = static_cast<std::int32_t>(event.kind);
    converted.blocked_by = static_cast<std::int32_t>(event.blockedBy);
    converted.agent = toC(event.agent);
    converted.user_data = event.userData;
    converted.subgoal_index = event.subgoalIndex;
    world.events.push_back(converted);
  }
  world.movedAgents.clear();
  for (AgentId moved : world.world.movedAgents()) world.movedAgents.push_back(toC(moved));
}

}  // namespace sgrl::plugin

extern "C" {

sgrl_status sgrl_world_get_events(const sgrl_world* world, sgrl_event* events, size_t capacity, size_t* count) {
  constexpr const char* call = "sgrl_world_get_events";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    return sgrl::plugin::handBack(call, events, capacity, count, world->events.size(),
                                  [&](sgrl_event* out) { std::copy(world->events.begin(), world->events.end(), out); });
  });
}

sgrl_status sgrl_world_get_moved_agents(const sgrl_world* world, sgrl_agent_id* agents, size_t capacity,
                                        size_t* count) {
  constexpr const char* call = "sgrl_world_get_moved_agents";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    return sgrl::plugin::handBack(call, agents, capacity, count, world->movedAgents.size(), [&](sgrl_agent_id* out) {
      std::copy(world->movedAgents.begin(), world->movedAgents.end(), out);
    });
  });
}

}  // extern "C"
