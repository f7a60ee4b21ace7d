// sgrl_world_*: making, destroying and stepping worlds.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "errors.h"
#include "world_state.h"

using sgrl::plugin::fail;

namespace {

sgrl_status toNavWorldDef(const char* call, const sgrl_world_def* def, sgrl::NavWorldDef& out) {
  if (def == nullptr) return SGRL_OK;  // the defaults
  if (def->stamp != SGRL_DEF_STAMP)
    return fail(SGRL_ERROR_INVALID_ARGUMENT,
                std::string(call) + ": the world def was never filled; call sgrl_world_def_default on it first");
  out.fixedStepSeconds = def->fixed_step_seconds;
  out.maxFixedStepsPerCall = def->max_fixed_steps;
  out.snapRadius = def->snap_radius;
  out.decisionWorkers = def->decision_workers;
  out.staggerDecisions = def->stagger_decisions != 0;
  if (sgrl::Status valid = out.validate(); !valid) return sgrl::plugin::failFrom(call, valid.error());
  return SGRL_OK;
}

/// Makes the world on a loaded asset into *out.
sgrl_status createWorld(const char* call, sgrl::Result<sgrl::NavAsset> loaded, const sgrl::NavWorldDef& def,
                        sgrl_world** out) {
  if (!loaded) return sgrl::plugin::failFrom(call, loaded.error());
  auto asset = std::make_shared<const sgrl::NavAsset>(std::move(*loaded));
  sgrl::Result<sgrl::NavWorld> world = sgrl::NavWorld::create(std::move(asset), def);
  if (!world) return sgrl::plugin::failFrom(call, world.error());
  *out = new sgrl_world(std::move(*world));
  return SGRL_OK;
}

sgrl_status createFromFile(const char* call, const char* navPath, const sgrl_world_def* def, sgrl_world** out) {
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = nullptr;
    SGRL_REQUIRE_POINTER(call, navPath);
    sgrl::NavWorldDef settings;
    if (sgrl_status s = toNavWorldDef(call, def, settings); s != SGRL_OK) return s;
    return createWorld(call, sgrl::NavAsset::loadFile(navPath), settings, out);
  });
}

sgrl_status createFromMemory(const char* call, const void* bytes, std::size_t size, const sgrl_world_def* def,
                             sgrl_world** out) {
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = nullptr;
    SGRL_REQUIRE_POINTER(call, bytes);
    sgrl::NavWorldDef settings;
    if (sgrl_status s = toNavWorldDef(call, def, settings); s != SGRL_OK) return s;
    return createWorld(call, sgrl::NavAsset::load(static_cast<const std::uint8_t*>(bytes), size), settings, out);
  });
}

}  // namespace

extern "C" {

sgrl_status sgrl_world_def_default(sgrl_world_def* def) {
  return sgrl::plugin::guarded("sgrl_world_def_default", [&] {
    SGRL_REQUIRE_POINTER("sgrl_world_def_default", def);
    const sgrl::NavWorldDef defaults;
    *def = sgrl_world_def{};
    def->fixed_step_seconds = defaults.fixedStepSeconds;
    def->max_fixed_steps = defaults.maxFixedStepsPerCall;
    def->snap_radius = defaults.snapRadius;
    def->decision_workers = defaults.decisionWorkers;
    def->stagger_decisions = defaults.staggerDecisions ? 1 : 0;
    def->stamp = SGRL_DEF_STAMP;
    return SGRL_OK;
  });
}

sgrl_status sgrl_world_create(const char* nav_path, sgrl_world** out) {
  return createFromFile("sgrl_world_create", nav_path, nullptr, out);
}

sgrl_status sgrl_world_create_with_def(const char* nav_path, const sgrl_world_def* def, sgrl_world** out) {
  return createFromFile("sgrl_world_create_with_def", nav_path, def, out);
}

sgrl_status sgrl_world_create_from_memory(const void* bytes, size_t size, sgrl_world** out) {
  return createFromMemory("sgrl_world_create_from_memory", bytes, size, nullptr, out);
}

sgrl_status sgrl_world_create_from_memory_with_def(const void* bytes, size_t size, const sgrl_world_def* def,
                                                   sgrl_world** out) {
  return createFromMemory("sgrl_world_create_from_memory_with_def", bytes, size, def, out);
}

sgrl_status sgrl_world_destroy(sgrl_world* world) {
  return sgrl::plugin::guarded("sgrl_world_destroy", [&] {
    delete world;
    return SGRL_OK;
  });
}

sgrl_status sgrl_world_step(sgrl_world* world, double dt) {
  constexpr const char* call = "sgrl_world_step";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_FINITE(call, dt);
    if (dt < 0.0)
      return fail(SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_step: dt is negative; pass the frame time in seconds, >= 0");
    sgrl::Result<sgrl::NavStepInfo> info = world->world.step(dt);
    if (!info) return sgrl::plugin::failFrom(call, info.error());
    sgrl::plugin::recordStep(*world, *info);
    return SGRL_OK;
  });
}

sgrl_status sgrl_world_get_step_info(const sgrl_world* world, sgrl_step_info* out) {
  constexpr const char* call = "sgrl_world_get_step_info";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, out);
    *out = world->stepInfo;
    return SGRL_OK;
  });
}

sgrl_status sgrl_world_get_counts(const sgrl_world* world, size_t* agents, size_t* obstacles) {
  constexpr const char* call = "sgrl_world_get_counts";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    if (agents != nullptr) *agents = world->world.agentCount();
    if (obstacles != nullptr) *obstacles = world->world.obstacleCount();
    return SGRL_OK;
  });
}

}  // extern "C"
