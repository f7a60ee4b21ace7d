#include "import/tiled_tile_shapes.h"

#include <algorithm>
#include <cmath>

#include "import/import_text.h"
#include "import/tiled_objects.h"

namespace sgrl::tools::detail {

std::vector<PlanePoint> tileShapeOutline(const TiledObject& shape, const TiledTileShapes& tile, std::uint32_t rawGid,
                                         double mapTileWidth, double mapTileHeight) {
  const double imageWidth = tile.width > 0.0 ? tile.width : mapTileWidth;
  const double imageHeight = tile.height > 0.0 ? tile.height : mapTileHeight;
  std::vector<PlanePoint> outline = objectOutlinePixels(shape, 0.0, 0.0, std::min(imageWidth, imageHeight));
  const bool diagonal = (rawGid & kTiledFlipDiagonal) != 0;
  // The drawn tile's size: a diagonal flip turns the image by a quarter, swapping its sides.
  const double drawnWidth = diagonal ? imageHeight : imageWidth, drawnHeight = diagonal ? imageWidth : imageHeight;
  const double left = tile.offsetX, top = mapTileHeight - drawnHeight + tile.offsetY;
  for (PlanePoint& point : outline) {
    if (diagonal) std::swap(point.x, point.y);
    if ((rawGid & kTiledFlipHorizontal) != 0) point.x = drawnWidth - point.x;
    if ((rawGid & kTiledFlipVertical) != 0) point.y = drawnHeight - point.y;
    point = {(left + point.x) / mapTileWidth, (top + point.y) / mapTileHeight};
  }
  return outline;
}

bool TileShapeStamper::hasShapes(std::uint32_t rawGid) const {
  return map_.tileShapes.count(rawGid & kTiledGidMask) > 0;
}

Result<TileShapeStamper::Offsets> TileShapeStamper::rasterise(std::uint32_t rawGid, const TiledTileShapes& tile) const {
  const std::string where = "tile GID " + std::to_string(rawGid & kTiledGidMask) + " (collision-editor shapes)";
  if (map_.tileWidth <= 0 || map_.tileHeight <= 0)
    return importError(
        source_, "tilewidth/tileheight",
        "missing or not positive; collision-editor shapes are in pixels, so the map needs its tile size");
  if (!std::isfinite(tile.width) || !std::isfinite(tile.height) || tile.width < 0.0 || tile.height < 0.0 ||
      !std::isfinite(tile.offsetX) || !std::isfinite(tile.offsetY))
    return importError(source_, where, "the tile's size or the tileset's tile offset is not a finite number >= 0");
  const double reach = kMaxTileShapeReachTiles;
  const auto limit = static_cast<std::int64_t>(reach);
  Offsets cells;
  for (const TiledObject& shape : tile.objects) {
    if (!objectIsFinite(shape))
      return importError(source_, where + ", object " + std::to_string(shape.id),
                         "has a coordinate that is not a finite number");
    const std::vector<PlanePoint> outline = tileShapeOutline(shape, tile, rawGid, static_cast<double>(map_.tileWidth),
                                                             static_cast<double>(map_.tileHeight));
    for (const PlanePoint& point : outline)
      if (!(std::abs(point.x) <= reach + 1.0 && std::abs(point.y) <= reach + 1.0))
        return importError(source_, where + ", object " + std::to_string(shape.id),
                           "reaches more than " + std::to_string(limit) +
                               " tiles beyond its tile; expected a shape on or near the tile");
    forEachCoveredCell(outline, {-limit - 1, -limit - 1, limit + 2, limit + 2},
                       [&](std::int64_t dx, std::int64_t dy, double area) {
                         if (coverageBlocks(coverage_, area)) cells.push_back({dx, dy});
                       });
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

Status TileShapeStamper::stamp(std::uint32_t rawGid, std::int64_t column, std::int64_t row, const CellWindow& window,
                               const std::function<void(std::int64_t column, std::int64_t row)>& block) {
  auto cached = patterns_.find(rawGid);
  if (cached == patterns_.end()) {
    const auto tile = map_.tileShapes.find(rawGid & kTiledGidMask);
    if (tile == map_.tileShapes.end()) return Status::success();
    auto cells = rasterise(rawGid, tile->second);
    if (!cells) return cells.error();
    cached = patterns_.emplace(rawGid, std::move(*cells)).first;
  }
  for (const auto& [dx, dy] : cached->second) {
    const std::int64_t x = column + dx, y = row + dy;
    if (x >= window.x0 && x < window.x1 && y >= window.y0 && y < window.y1) block(x, y);
  }
  return Status::success();
}

}  // namespace sgrl::tools::detail
