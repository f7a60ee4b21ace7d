#include "train/obstacle_drop.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "sgrl/portable_math.h"

namespace sgrl::tools {
namespace {

using Quad = std::array<Vec2, 4>;

// Overlap must exceed this (world units) to count, so a strip flush with a wall is free.
constexpr double kTouching = 1e-9;

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

void project(const Quad& quad, Vec2 axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (Vec2 p : quad) {
    lo = std::min(lo, dot(p, axis));
    hi = std::max(hi, dot(p, axis));
  }
}

// Separating-axis test for two rectangles (each quad's edge normals are its two sides).
bool overlap(const Quad& a, const Quad& b) {
  for (const Quad* quad : {&a, &b})
    for (int i = 0; i < 2; ++i) {
      const Vec2 edge{(*quad)[i + 1].x - (*quad)[i].x, (*quad)[i + 1].y - (*quad)[i].y};
      const double length = portableHypot(edge.x, edge.y);
      if (length <= 0.0) continue;
      const Vec2 axis{-edge.y / length, edge.x / length};
      double aLo, aHi, bLo, bHi;
      project(a, axis, aLo, aHi);
      project(b, axis, bLo, bHi);
      if (aHi <= bLo + kTouching || bHi <= aLo + kTouching) return false;
    }
  return true;
}

Quad boxQuad(Vec2 centre, double halfWidth, double halfHeight) {
  return {{{centre.x - halfWidth, centre.y - halfHeight},
           {centre.x + halfWidth, centre.y - halfHeight},
           {centre.x + halfWidth, centre.y + halfHeight},
           {centre.x - halfWidth, centre.y + halfHeight}}};
}

Quad boxQuad(const DroppedBox& box) { return boxQuad(box.centre, box.halfWidth, box.halfHeight); }

// Distance from p to the box's footprint (0 inside).
double distanceToBox(Vec2 p, const DroppedBox& box) {
  const double dx = std::max(0.0, std::abs(p.x - box.centre.x) - box.halfWidth);
  const double dy = std::max(0.0, std::abs(p.y - box.centre.y) - box.halfHeight);
  return portableHypot(dx, dy);
}

// The box's half extent along unit direction u.
double halfExtentAlong(const DroppedBox& box, Vec2 u) {
  return std::abs(u.x) * box.halfWidth + std::abs(u.y) * box.halfHeight;
}

bool insideMap(const Grid& grid, Vec2 p) {
  const Vec2 lo = grid.origin(), size = grid.worldSize();
  return p.x >= lo.x - kTouching && p.y >= lo.y - kTouching && p.x <= lo.x + size.x + kTouching &&
         p.y <= lo.y + size.y + kTouching;
}

// The strip is inside the map and overlaps no blocked cell and none of others.
bool stripFree(const Grid& obstacles, const Quad& strip, const std::vector<DroppedBox>& others) {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-lo.x, -lo.y};
  for (Vec2 p : strip) {
    if (!insideMap(obstacles, p)) return false;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const Cell first = obstacles.worldToCell(lo), last = obstacles.worldToCell(hi);
  const double half = obstacles.cellSize() / 2.0;
  for (int y = std::max(0, first.y); y <= std::min(obstacles.height() - 1, last.y); ++y)
    for (int x = std::max(0, first.x); x <= std::min(obstacles.width() - 1, last.x); ++x)
      if (obstacles.blocked(x, y) && overlap(strip, boxQuad(obstacles.cellCenter(x, y), half, half))) return false;
  for (const DroppedBox& other : others)
    if (overlap(strip, boxQuad(other))) return false;
  return true;
}

}  // namespace

std::vector<std::size_t> longSegments(const std::vector<Vec2>& plan, double minSegment) {
  std::vector<std::size_t> segments;
  for (std::size_t i = 0; i + 1 < plan.size(); ++i)
    if (portableHypot(plan[i + 1].x - plan[i].x, plan[i + 1].y - plan[i].y) >= minSegment) segments.push_back(i);
  return segments;
}

bool passageBeside(const Grid& obstacles, const DroppedBox& box, Vec2 a, Vec2 b, double passageWidth,
                   const std::vector<DroppedBox>& others) {
  const double length = portableHypot(b.x - a.x, b.y - a.y);
  if (length <= 0.0) return false;
  const Vec2 along{(b.x - a.x) / length, (b.y - a.y) / length};
  const Vec2 across{-along.y, along.x};
  const double halfAlong = halfExtentAlong(box, along), halfAcross = halfExtentAlong(box, across);
  for (const double side : {1.0, -1.0}) {
    const auto at = [&](double u, double v) {
      return Vec2{box.centre.x + along.x * u + across.x * v * side, box.centre.y + along.y * u + across.y * v * side};
    };
    const Quad strip{{at(-halfAlong, halfAcross), at(halfAlong, halfAcross), at(halfAlong, halfAcross + passageWidth),
                      at(-halfAlong, halfAcross + passageWidth)}};
    if (stripFree(obstacles, strip, others)) return true;
  }
  return false;
}

std::vector<DroppedBox> dropBoxesOnPlan(const Grid& obstacles, const std::vector<Vec2>& plan,
                                        const ObstacleDropSettings& settings,
                                        const std::function<bool(const DroppedBox&)>& place) {
  std::vector<DroppedBox> placed;
  if (settings.count <= 0 || plan.size() < 2 || !(settings.candidateStep > 0.0)) return placed;
  std::vector<DroppedBox> candidates;
  for (const std::size_t i : longSegments(plan, settings.minSegment)) {
    const Vec2 a = plan[i], b = plan[i + 1];
    const double length = portableHypot(b.x - a.x, b.y - a.y);
    DroppedBox box{a, settings.halfWidth, settings.halfHeight, i};
    const double margin = halfExtentAlong(box, {(b.x - a.x) / length, (b.y - a.y) / length}) + settings.endClearance;
    for (double t = margin; t <= length - margin + 1e-9; t += settings.candidateStep) {
      box.centre = {a.x + (b.x - a.x) * t / length, a.y + (b.y - a.y) * t / length};
      candidates.push_back(box);
    }
  }
  std::mt19937_64 rng(settings.seed);
  for (std::size_t i = candidates.size(); i > 1; --i) std::swap(candidates[i - 1], candidates[rng() % i]);

  const Vec2 start = plan.front(), goal = plan.back();
  for (const DroppedBox& box : candidates) {
    if (placed.size() >= static_cast<std::size_t>(settings.count)) break;
    if (distanceToBox(start, box) < settings.endClearance || distanceToBox(goal, box) < settings.endClearance) continue;
    // Boxes keep a passage apart, so that two of them never close one between them.
    const DroppedBox grown{box.centre, box.halfWidth + settings.passageWidth, box.halfHeight + settings.passageWidth};
    const bool crowded = std::any_of(placed.begin(), placed.end(),
                                     [&](const DroppedBox& other) { return overlap(boxQuad(grown), boxQuad(other)); });
    if (crowded) continue;
    if (!passageBeside(obstacles, box, plan[box.segment], plan[box.segment + 1], settings.passageWidth, placed))
      continue;
    if (place(box)) placed.push_back(box);
  }
  return placed;
}

}  // namespace sgrl::tools
