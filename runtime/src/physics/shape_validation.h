#pragma once
// Checks obstacle shapes against Box2D's limits and turns them into fixtures.
// Private to the runtime (the physics module, and the world module's cell coverage).

#include <vector>

#include "sgrl/physics_scene.h"

class b2Body;

namespace sgrl::physics {

/// Ok, or an error saying which dimension or vertex is wrong and what is allowed.
Status validateShape(const ObstacleShape& shape);

/// A box's four corners (counter-clockwise from the bottom left) or a polygon's vertices,
/// in the shape's own frame; empty for a circle.
std::vector<Vec2> localVertices(const ObstacleShape& shape);

/// Adds shape (already validated), turned by angle radians CCW about the body's origin,
/// to body as one fixture. The turn is applied to the vertices with portableSin/Cos, not
/// by Box2D (whose sinf/cosf differ between CPUs: docs/determinism.md), so bodies stay at
/// angle 0.
void attachShape(b2Body* body, const ObstacleShape& shape, double angle);

}  // namespace sgrl::physics
