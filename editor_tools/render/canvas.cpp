#include "render/canvas.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace sgrl::tools {
namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double lengthSquared = dx * dx + dy * dy;
  double t = 0.0;
  if (lengthSquared > 0.0) t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / lengthSquared, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Coverage of a pixel whose centre lies `signedDistance` pixels inside a shape's
// edge (negative = outside): a one-pixel linear ramp centred on the edge.
double edgeCoverage(double signedDistance) { return std::clamp(signedDistance + 0.5, 0.0, 1.0); }

// Even-odd rule.
bool insidePolygon(Vec2 p, std::span<const Vec2> poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

}  // namespace

Canvas::Canvas(Vec2 worldMin, Vec2 worldMax, double pixelsPerUnit, Color background)
    : worldMin_(worldMin), worldMax_(worldMax), pixelsPerUnit_(pixelsPerUnit > 0.0 ? pixelsPerUnit : 1.0) {
  // The small tolerance keeps an exact fit (e.g. 10 cells at 8 px) from gaining a pixel.
  auto pixels = [&](double extent) { return std::max(0, static_cast<int>(std::ceil(extent * pixelsPerUnit_ - 1e-6))); };
  image_ = Image(pixels(worldMax.x - worldMin.x), pixels(worldMax.y - worldMin.y), background);
}

Canvas Canvas::forGrid(const Grid& grid, double pixelsPerCell, Color background) {
  const Vec2 lo = grid.origin();
  const Vec2 size = grid.worldSize();
  return Canvas(lo, {lo.x + size.x, lo.y + size.y}, pixelsPerCell / grid.cellSize(), background);
}

Vec2 Canvas::toPixel(Vec2 world) const {
  return {(world.x - worldMin_.x) * pixelsPerUnit_, (worldMax_.y - world.y) * pixelsPerUnit_};
}

Vec2 Canvas::toWorld(Vec2 pixel) const {
  return {worldMin_.x + pixel.x / pixelsPerUnit_, worldMax_.y - pixel.y / pixelsPerUnit_};
}

void Canvas::setStrokeWidth(double pixels) {
  if (pixels > 0.0 && std::isfinite(pixels)) strokeWidth_ = pixels;
}

void Canvas::rasterize(Vec2 lo, Vec2 hi, Color color, const std::function<double(Vec2)>& coverageAt) {
  // Clip in double first: coordinates far outside the image must not overflow int.
  const int x0 = static_cast<int>(std::floor(std::clamp(lo.x, 0.0, static_cast<double>(image_.width()))));
  const int y0 = static_cast<int>(std::floor(std::clamp(lo.y, 0.0, static_cast<double>(image_.height()))));
  const int x1 = static_cast<int>(std::ceil(std::clamp(hi.x, 0.0, static_cast<double>(image_.width()))));
  const int y1 = static_cast<int>(std::ceil(std::clamp(hi.y, 0.0, static_cast<double>(image_.height()))));
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px) image_.blendPixel(px, py, color, coverageAt({px + 0.5, py + 0.5}));
}

void Canvas::drawSegment(Vec2 a, Vec2 b, Color color) {
  if (!finite(a) || !finite(b)) return;
  const Vec2 pa = toPixel(a);
  const Vec2 pb = toPixel(b);
  const double half = strokeWidth_ / 2.0;
  // Lines thinner than a pixel fade instead of shrinking below one pixel.
  const double fade = std::min(1.0, strokeWidth_);
  const double pad = half + 1.0;
  rasterize({std::min(pa.x, pb.x) - pad, std::min(pa.y, pb.y) - pad},
            {std::max(pa.x, pb.x) + pad, std::max(pa.y, pb.y) + pad}, color,
            [&](Vec2 p) { return fade * edgeCoverage(std::max(half, 0.5) - distanceToSegment(p, pa, pb)); });
}

void Canvas::drawCircle(Vec2 centre, double radius, Color color, bool filled) {
  if (!finite(centre) || !std::isfinite(radius) || radius < 0.0) return;
  const Vec2 c = toPixel(centre);
  const double r = radius * pixelsPerUnit_;
  const double half = strokeWidth_ / 2.0;
  const double pad = r + half + 1.0;
  rasterize({c.x - pad, c.y - pad}, {c.x + pad, c.y + pad}, color, [&](Vec2 p) {
    const double d = std::hypot(p.x - c.x, p.y - c.y);
    return filled ? edgeCoverage(r - d)
                  : std::min(1.0, strokeWidth_) * edgeCoverage(std::max(half, 0.5) - std::abs(d - r));
  });
}

void Canvas::drawPolygon(Span<const Vec2> vertices, Color color, bool filled) {
  if (vertices.empty() || !std::all_of(vertices.begin(), vertices.end(), finite)) return;
  if (!filled || vertices.size() < 3) {
    for (std::size_t i = 0; i < vertices.size(); ++i)
      drawSegment(vertices[i], vertices[(i + 1) % vertices.size()], color);
    return;
  }
  std::vector<Vec2> poly;
  poly.reserve(vertices.size());
  Vec2 lo = toPixel(vertices[0]);
  Vec2 hi = lo;
  for (Vec2 v : vertices) {
    const Vec2 p = toPixel(v);
    poly.push_back(p);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  rasterize({lo.x - 1.0, lo.y - 1.0}, {hi.x + 1.0, hi.y + 1.0}, color, [&](Vec2 p) {
    double nearestEdge = INFINITY;
    for (std::size_t i = 0; i < poly.size(); ++i)
      nearestEdge = std::min(nearestEdge, distanceToSegment(p, poly[i], poly[(i + 1) % poly.size()]));
    return edgeCoverage(insidePolygon(p, poly) ? nearestEdge : -nearestEdge);
  });
}

namespace {

// Cells whose centres lie in world interval [lo, hi) along one axis: [first, last).
std::pair<int, int> cellsCentredIn(double lo, double hi, double origin, double cellSize, int count) {
  const int first = static_cast<int>(std::ceil((lo - origin) / cellSize - 0.5));
  const int last = static_cast<int>(std::ceil((hi - origin) / cellSize - 0.5));
  return {std::clamp(first, 0, count), std::clamp(last, 0, count)};
}

}  // namespace

void Canvas::fillCells(const Grid& grid, const std::function<Color(int x, int y)>& colorOf) {
  if (grid.width() <= 0 || grid.height() <= 0) return;
  const double pixelsPerCell = pixelsPerUnit_ * grid.cellSize();
  if (pixelsPerCell < 1.0) {
    fillCellsAveraged(grid, colorOf);
    return;
  }
  // The cell under each pixel column and row, computed once.
  std::vector<int> cellOfColumn(static_cast<std::size_t>(image_.width()));
  std::vector<int> cellOfRow(static_cast<std::size_t>(image_.height()));
  for (int px = 0; px < image_.width(); ++px)
    cellOfColumn[static_cast<std::size_t>(px)] = grid.worldToCell(toWorld({px + 0.5, 0.0})).x;
  for (int py = 0; py < image_.height(); ++py)
    cellOfRow[static_cast<std::size_t>(py)] = grid.worldToCell(toWorld({0.0, py + 0.5})).y;
  for (int py = 0; py < image_.height(); ++py) {
    const int y = cellOfRow[static_cast<std::size_t>(py)];
    if (y < 0 || y >= grid.height()) continue;
    for (int px = 0; px < image_.width(); ++px) {
      const int x = cellOfColumn[static_cast<std::size_t>(px)];
      if (x < 0 || x >= grid.width()) continue;
      const Color color = colorOf(x, y);
      if (color.a == 255)
        image_.setPixel(px, py, color);
      else
        image_.blendPixel(px, py, color);
    }
  }
}

void Canvas::fillCellsAveraged(const Grid& grid, const std::function<Color(int x, int y)>& colorOf) {
  // Below a pixel per cell, each pixel shows the mean colour of the cells centred in
  // it, so thin walls fade to grey instead of vanishing. Each cell is read once.
  const Vec2 origin = grid.origin();
  for (int py = 0; py < image_.height(); ++py) {
    const auto [y0, y1] = cellsCentredIn(toWorld({0.0, py + 1.0}).y, toWorld({0.0, static_cast<double>(py)}).y,
                                         origin.y, grid.cellSize(), grid.height());
    for (int px = 0; px < image_.width(); ++px) {
      const auto [x0, x1] = cellsCentredIn(toWorld({static_cast<double>(px), 0.0}).x, toWorld({px + 1.0, 0.0}).x,
                                           origin.x, grid.cellSize(), grid.width());
      double r = 0.0, g = 0.0, b = 0.0, a = 0.0;
      int count = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const Color c = colorOf(x, y);
          r += c.r;
          g += c.g;
          b += c.b;
          a += c.a;
          ++count;
        }
      if (count == 0) continue;
      auto mean = [count](double sum) { return static_cast<std::uint8_t>(std::lround(sum / count)); };
      const Color color{mean(r), mean(g), mean(b), mean(a)};
      if (color.a == 255)
        image_.setPixel(px, py, color);
      else
        image_.blendPixel(px, py, color);
    }
  }
}

}  // namespace sgrl::tools
