#include "import/tiled_objects.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "import/import_text.h"
#include "import/tiled_object_filter.h"

namespace sgrl::tools::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Local vertices (pixels, relative to the object's x, y, before rotation).
std::vector<std::pair<double, double>> localVertices(const TiledObject& object, double pixelsPerTile) {
  const double w = object.width, h = object.height;
  switch (object.shape) {
    case TiledShape::Rectangle:
      if (!(w > 0.0 && h > 0.0)) return {};
      return {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}};
    case TiledShape::Ellipse: {
      if (!(w > 0.0 && h > 0.0)) return {};
      // Circumscribed: edge k touches the ellipse at angle 2 pi k / n, vertices sit between.
      const int n = ellipseVertexCount(std::max(w, h) / 2.0 / pixelsPerTile);
      const double grow = 1.0 / std::cos(kPi / n);
      std::vector<std::pair<double, double>> out;
      out.reserve(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const double angle = (k + 0.5) * 2.0 * kPi / n;
        out.push_back({w / 2.0 * (1.0 + grow * std::cos(angle)), h / 2.0 * (1.0 + grow * std::sin(angle))});
      }
      return out;
    }
    case TiledShape::Polygon:
      return object.points.size() >= 3 ? object.points : std::vector<std::pair<double, double>>{};
    case TiledShape::Polyline:  // open: no inside to block
    case TiledShape::Point:
    case TiledShape::Text:
    case TiledShape::Tile: return {};
  }
  return {};
}

}  // namespace

bool objectIsFinite(const TiledObject& object) {
  if (!std::isfinite(object.x) || !std::isfinite(object.y) || !std::isfinite(object.width) ||
      !std::isfinite(object.height) || !std::isfinite(object.rotation))
    return false;
  return std::all_of(object.points.begin(), object.points.end(),
                     [](const auto& p) { return std::isfinite(p.first) && std::isfinite(p.second); });
}

bool coverageBlocks(TiledCoverage coverage, double area) {
  return coverage == TiledCoverage::Half ? area >= 0.5 - kCoverageAreaEpsilon : area > kCoverageAreaEpsilon;
}

int ellipseVertexCount(double semiAxisTiles) {
  // The polygon's vertices are 1 / cos(pi / n) - 1 times the semi-axis outside the ellipse.
  if (!(semiAxisTiles > 0.0)) return kEllipseMinVertices;
  const double halfStep = std::acos(1.0 / (1.0 + kEllipseToleranceTiles / semiAxisTiles));
  const double needed = std::ceil(kPi / std::max(halfStep, 1e-12));
  const int count = static_cast<int>(std::clamp(needed, double{kEllipseMinVertices}, double{kEllipseMaxVertices}));
  // A multiple of 4: edges then touch the ellipse at its left, right, top and bottom, so the
  // polygon's bounding box is the ellipse's and an ellipse snapped to tiles stays in them.
  return (count + 3) / 4 * 4;
}

std::vector<PlanePoint> objectOutlinePixels(const TiledObject& object, double offsetX, double offsetY,
                                            double pixelsPerTile) {
  const auto local = localVertices(object, pixelsPerTile);
  // Tiled turns clockwise on screen with y down: the usual rotation matrix in that frame.
  const double radians = object.rotation * kPi / 180.0;
  const double c = std::cos(radians), s = std::sin(radians);
  const double originX = object.x + offsetX, originY = object.y + offsetY;
  std::vector<PlanePoint> out;
  out.reserve(local.size());
  for (const auto& [px, py] : local) out.push_back({originX + c * px - s * py, originY + s * px + c * py});
  return out;
}

std::vector<PlanePoint> objectOutline(const TiledObject& object, const TiledObjectLayer& layer, double tileWidth,
                                      double tileHeight) {
  std::vector<PlanePoint> out =
      objectOutlinePixels(object, layer.offsetX, layer.offsetY, std::min(tileWidth, tileHeight));
  for (PlanePoint& point : out) point = {point.x / tileWidth, point.y / tileHeight};
  return out;
}

Status rasteriseObjectLayers(const std::vector<const TiledObjectLayer*>& layers, const TiledMapData& map,
                             const ImportOptions& options, const CellWindow& window,
                             const std::function<void(std::int64_t column, std::int64_t row)>& block,
                             const std::string& source) {
  if (layers.empty()) return Status::success();
  if (map.tileWidth <= 0 || map.tileHeight <= 0)
    return importError(source, "tilewidth/tileheight",
                       "missing or not positive; object layers are in pixels, so the map needs its tile size");
  const double tileWidth = static_cast<double>(map.tileWidth), tileHeight = static_cast<double>(map.tileHeight);
  auto filters = parseTiledObjectFilters(options.tiledCollisionObjects, source);
  if (!filters) return filters.error();
  bool anyPassed = false;
  std::set<std::string> seen;  // names and classes, for the message when a filter matches nothing
  for (const TiledObjectLayer* layer : layers)
    for (const TiledObject& object : layer->objects) {
      const std::string where = "object layer '" + layer->name + "', object " + std::to_string(object.id);
      if (!objectIsFinite(object) || !std::isfinite(layer->offsetX) || !std::isfinite(layer->offsetY))
        return importError(source, where, "has a coordinate that is not a finite number");
      if (!object.name.empty()) seen.insert("'" + object.name + "'");
      if (!object.className.empty()) seen.insert("class '" + object.className + "'");
      for (const auto& property : object.properties) seen.insert("property '" + property.first + "'");
      if (!objectPassesFilters(object, *filters)) continue;
      anyPassed = true;
      if (!object.templateFile.empty())
        return importError(source, where,
                           "is an instance of the template '" + object.templateFile +
                               "', whose shape is not read; detach it in Tiled (Detach Template) or leave it out "
                               "with --collision-objects");
      const std::vector<PlanePoint> outline = objectOutline(object, *layer, tileWidth, tileHeight);
      forEachCoveredCell(outline, window, [&](std::int64_t column, std::int64_t row, double area) {
        if (coverageBlocks(options.tiledCoverage, area)) block(column, row);
      });
    }
  if (!anyPassed && !options.tiledCollisionObjects.empty()) {
    std::string filters, found;
    for (const std::string& filter : options.tiledCollisionObjects)
      filters += (filters.empty() ? "'" : ", '") + filter + "'";
    for (const std::string& entry : seen) found += (found.empty() ? "" : ", ") + entry;
    std::string layerNames;
    for (const TiledObjectLayer* layer : layers) layerNames += (layerNames.empty() ? "'" : ", '") + layer->name + "'";
    return importError(source, "collision objects",
                       "--collision-objects " + filters + " matches no object of layer(s) " + layerNames +
                           " (names, classes and properties are matched exactly); objects there: " +
                           (found.empty() ? "none with a name or class" : found));
  }
  return Status::success();
}

}  // namespace sgrl::tools::detail
