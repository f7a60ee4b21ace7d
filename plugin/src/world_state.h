#pragma once
// What an sgrl_world is behind the C ABI: the C++ NavWorld, the copies the C calls hand
// out (events stay until the next step, whatever else is called), and the scratch of
// path queries. Plus the conversions of handles between their C and C++ forms.

#include <cstdint>
#include <vector>

#include "sgrl/grid_path.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "sgrl/sgrl.h"

struct sgrl_world {
  explicit sgrl_world(sgrl::NavWorld&& navWorld) : world(std::move(navWorld)) {}
  sgrl::NavWorld world;
  std::vector<sgrl_event> events;          ///< of the last step, converted
  std::vector<sgrl_agent_id> movedAgents;  ///< of the last step, converted
  sgrl_step_info stepInfo{};               ///< of the last step
  /// How obstacles added from now on enter planning (sgrl_world_set_obstacle_planning).
  sgrl::ObstaclePlanning obstaclePlanning = sgrl::ObstaclePlanning::SensedOnly;
  // Path-query scratch: a world is used from one thread at a time (docs/c-api.md).
  mutable sgrl::NavQueryWorkspace query;
  mutable sgrl::GridPath path;
};

namespace sgrl::plugin {

/// C handle bits: index1 in the low 32 bits, generation in 32..47, world tag in 48..63
/// (all zero is null, as in C++).
template <class Id>
std::uint64_t handleBits(const Id& id) {
  return std::uint64_t{id.index1} | (std::uint64_t{id.generation} << 32) | (std::uint64_t{id.world} << 48);
}
template <class Id>
Id handleOf(std::uint64_t bits) {
  Id id;
  id.index1 = static_cast<std::uint32_t>(bits);
  id.generation = static_cast<std::uint16_t>(bits >> 32);
  id.world = static_cast<std::uint16_t>(bits >> 48);
  return id;
}
inline AgentId toCpp(sgrl_agent_id id) { return handleOf<AgentId>(id.bits); }
inline ObstacleId toCpp(sgrl_obstacle_id id) { return handleOf<ObstacleId>(id.bits); }
inline sgrl_agent_id toC(AgentId id) { return sgrl_agent_id{handleBits(id)}; }
inline sgrl_obstacle_id toC(ObstacleId id) { return sgrl_obstacle_id{handleBits(id)}; }

/// INVALID_ARGUMENT (naming `what`) unless the point (x, y), finite, lies within 2^30 cells
/// of grid's map, so that Grid::worldToCell's int cast of it is defined; planning treats
/// every cell outside the map as blocked anyway.
sgrl_status requireNearMap(const char* call, const char* what, const Grid& grid, double x, double y);

/// Copies what the step just run did (its info and events, converted) into world.
void recordStep(sgrl_world& world, const NavStepInfo& info);

}  // namespace sgrl::plugin
