// sgrl_obstacle_*: run-time obstacles (boxes, circles, convex polygons) for the sensors.
#include <cmath>
#include <string>
#include <utility>

#include "errors.h"
#include "world_state.h"

using sgrl::plugin::failFrom;

namespace {

/// Adds shape at (cx, cy, angle) into *out; the shape's own limits are NavWorld's to check.
sgrl_status addObstacle(const char* call, sgrl_world* world, const sgrl::ObstacleShape& shape, double cx, double cy,
                        double angle, sgrl_obstacle_id* out) {
  SGRL_REQUIRE_POINTER(call, world);
  SGRL_REQUIRE_FINITE(call, cx);
  SGRL_REQUIRE_FINITE(call, cy);
  SGRL_REQUIRE_FINITE(call, angle);
  sgrl::Result<sgrl::ObstacleId> added = world->world.addObstacle(shape, {{cx, cy}, angle}, world->obstaclePlanning);
  if (!added) return failFrom(call, added.error());
  *out = sgrl::plugin::toC(*added);
  return SGRL_OK;
}

}  // namespace

extern "C" {

sgrl_status sgrl_world_set_obstacle_planning(sgrl_world* world, int32_t planning) {
  constexpr const char* call = "sgrl_world_set_obstacle_planning";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    if (planning != SGRL_OBSTACLE_SENSED_ONLY && planning != SGRL_OBSTACLE_REPAIR)
      return sgrl::plugin::fail(SGRL_ERROR_INVALID_ARGUMENT,
                                std::string(call) + ": planning " + std::to_string(planning) +
                                    " is not valid; pass SGRL_OBSTACLE_SENSED_ONLY (0) or SGRL_OBSTACLE_REPAIR (1)");
    world->obstaclePlanning =
        planning == SGRL_OBSTACLE_REPAIR ? sgrl::ObstaclePlanning::Repair : sgrl::ObstaclePlanning::SensedOnly;
    return SGRL_OK;
  });
}

sgrl_status sgrl_obstacle_add_box(sgrl_world* world, double cx, double cy, double half_w, double half_h, double angle,
                                  sgrl_obstacle_id* out) {
  constexpr const char* call = "sgrl_obstacle_add_box";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = sgrl_obstacle_id{0};
    return addObstacle(call, world, sgrl::BoxShape{half_w, half_h}, cx, cy, angle, out);
  });
}

sgrl_status sgrl_obstacle_add_circle(sgrl_world* world, double cx, double cy, double radius, sgrl_obstacle_id* out) {
  constexpr const char* call = "sgrl_obstacle_add_circle";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = sgrl_obstacle_id{0};
    return addObstacle(call, world, sgrl::CircleShape{radius}, cx, cy, 0.0, out);
  });
}

sgrl_status sgrl_obstacle_add_polygon(sgrl_world* world, const sgrl_point* vertices, size_t vertex_count, double cx,
                                      double cy, double angle, sgrl_obstacle_id* out) {
  constexpr const char* call = "sgrl_obstacle_add_polygon";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, out);
    *out = sgrl_obstacle_id{0};
    SGRL_REQUIRE_POINTER(call, vertices);
    constexpr size_t kMostVertices = 8;  // PolygonShape's limit, checked here before copying
    if (vertex_count < 3 || vertex_count > kMostVertices)
      return sgrl::plugin::fail(
          SGRL_ERROR_INVALID_ARGUMENT,
          std::string(call) + ": vertex_count is " + std::to_string(vertex_count) + "; a polygon has 3 to 8 vertices");
    sgrl::PolygonShape polygon;
    for (size_t i = 0; i < vertex_count; ++i) polygon.vertices.push_back({vertices[i].x, vertices[i].y});
    return addObstacle(call, world, std::move(polygon), cx, cy, angle, out);
  });
}

sgrl_status sgrl_obstacle_move(sgrl_world* world, sgrl_obstacle_id obstacle, double cx, double cy, double angle) {
  constexpr const char* call = "sgrl_obstacle_move";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_FINITE(call, cx);
    SGRL_REQUIRE_FINITE(call, cy);
    SGRL_REQUIRE_FINITE(call, angle);
    sgrl::Status moved = world->world.moveObstacle(sgrl::plugin::toCpp(obstacle), {{cx, cy}, angle});
    if (!moved) return failFrom(call, moved.error());
    return SGRL_OK;
  });
}

sgrl_status sgrl_obstacle_remove(sgrl_world* world, sgrl_obstacle_id obstacle) {
  constexpr const char* call = "sgrl_obstacle_remove";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    sgrl::Status removed = world->world.removeObstacle(sgrl::plugin::toCpp(obstacle));
    if (!removed) return failFrom(call, removed.error());
    return SGRL_OK;
  });
}

}  // extern "C"
