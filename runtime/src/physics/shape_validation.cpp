#include "physics/shape_validation.h"

#include <box2d/box2d.h>

#include <cmath>
#include <string>

#include "sgrl/portable_math.h"

namespace sgrl::physics {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

Status validatePolygon(const PolygonShape& polygon) {
  const auto& v = polygon.vertices;
  const int n = static_cast<int>(v.size());
  if (n < 3 || n > b2_maxPolygonVertices)
    return Error{"polygon obstacle: has " + std::to_string(n) + " vertices; give 3 to " +
                 std::to_string(b2_maxPolygonVertices) + " (Box2D's limit), split larger shapes"};
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y))
      return Error{"polygon obstacle: vertex " + std::to_string(i) + " is not finite"};
    for (int j = i + 1; j < n; ++j)
      if (std::hypot(v[i].x - v[j].x, v[i].y - v[j].y) < b2_linearSlop)
        return Error{"polygon obstacle: vertices " + std::to_string(i) + " and " + std::to_string(j) +
                     " are closer than " + std::to_string(b2_linearSlop) + " world units; merge or spread them"};
  }
  // Strictly convex: for every edge, every other vertex lies strictly on one common side.
  int orientation = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n];
    const double edgeLength = std::hypot(b.x - a.x, b.y - a.y);
    for (int k = 0; k < n; ++k) {
      if (k == i || k == (i + 1) % n) continue;
      const double side = cross(a, b, v[k]) / edgeLength;  // signed distance of v[k] to the edge line
      const int sign = side > 0.5 * b2_linearSlop ? 1 : side < -0.5 * b2_linearSlop ? -1 : 0;
      if (sign == 0 || (orientation != 0 && sign != orientation))
        return Error{"polygon obstacle: not strictly convex at vertex " + std::to_string(k) + " against edge " +
                     std::to_string(i) + "-" + std::to_string((i + 1) % n) +
                     "; list the vertices of a convex polygon in order, without collinear points"};
      orientation = sign;
    }
  }
  return {};
}

}  // namespace

Status validateShape(const ObstacleShape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    if (!(box->halfWidth > 0.0 && box->halfHeight > 0.0) || !std::isfinite(box->halfWidth) ||
        !std::isfinite(box->halfHeight))
      return Error{"box obstacle: halfWidth and halfHeight must be finite and > 0 (got " +
                   std::to_string(box->halfWidth) + ", " + std::to_string(box->halfHeight) + ")"};
    return {};
  }
  if (const auto* circle = std::get_if<CircleShape>(&shape)) {
    if (!(circle->radius > 0.0) || !std::isfinite(circle->radius))
      return Error{"circle body: radius must be finite and > 0 (got " + std::to_string(circle->radius) + ")"};
    return {};
  }
  return validatePolygon(std::get<PolygonShape>(shape));
}

std::vector<Vec2> localVertices(const ObstacleShape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape))
    return {{-box->halfWidth, -box->halfHeight},
            {box->halfWidth, -box->halfHeight},
            {box->halfWidth, box->halfHeight},
            {-box->halfWidth, box->halfHeight}};
  if (const auto* polygon = std::get_if<PolygonShape>(&shape)) return polygon->vertices;
  return {};
}

void attachShape(b2Body* body, const ObstacleShape& shape, double angle) {
  b2FixtureDef def;
  def.density = 0.0f;
  b2PolygonShape polygon;
  b2CircleShape circle;
  const auto setPolygon = [&](const std::vector<Vec2>& vertices) {
    const double c = portableCos(angle), s = portableSin(angle);
    b2Vec2 points[b2_maxPolygonVertices];
    for (std::size_t i = 0; i < vertices.size(); ++i)
      points[i].Set(static_cast<float>(c * vertices[i].x - s * vertices[i].y),
                    static_cast<float>(s * vertices[i].x + c * vertices[i].y));
    polygon.Set(points, static_cast<int32>(vertices.size()));  // Box2D orders the hull CCW
  };
  if (const auto* disk = std::get_if<CircleShape>(&shape)) {
    circle.m_radius = static_cast<float>(disk->radius);
    def.shape = &circle;
  } else {
    const auto* box = std::get_if<BoxShape>(&shape);
    if (box != nullptr && angle == 0.0)  // Box2D's own box: the exact fixture of an unturned box
      polygon.SetAsBox(static_cast<float>(box->halfWidth), static_cast<float>(box->halfHeight));
    else
      setPolygon(localVertices(shape));
    def.shape = &polygon;
  }
  body->CreateFixture(&def);
}

}  // namespace sgrl::physics
