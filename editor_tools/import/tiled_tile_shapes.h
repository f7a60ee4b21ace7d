#pragma once
// Tiled collision-editor shapes: the rectangles, polygons and ellipses drawn on a tileset
// tile, placed where a tile layer draws the tile (flip flags applied) and rasterised with
// the coverage rule of ImportOptions, as object layers are (docs/importing-maps.md,
// "Collision-editor shapes"). Format-neutral: the JSON and TMX readers fill
// TiledMapData::tileShapes, this file does the placement.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "import/cell_coverage.h"
#include "import/tiled_common.h"

namespace sgrl::tools::detail {

/// A shape may reach at most this many map tiles beyond its own tile (a larger one is garbled).
constexpr double kMaxTileShapeReachTiles = 64.0;

/// The outline of `shape` (drawn on `tile`) in map tile units relative to the top-left
/// corner of the cell that holds the tile, with the flip flags of `rawGid`: diagonal
/// first (x and y swapped), then horizontal and vertical, as Tiled applies them. A tile
/// whose image differs from the map's tile size is drawn from the cell's bottom-left
/// corner, moved by the tileset's tile offset. Empty for shapes that enclose no area.
std::vector<PlanePoint> tileShapeOutline(const TiledObject& shape, const TiledTileShapes& tile, std::uint32_t rawGid,
                                         double mapTileWidth, double mapTileHeight);

/// Blocks the cells that tiles' collision shapes cover; each GID with its flip flags is
/// rasterised once and then stamped wherever it appears.
class TileShapeStamper {
 public:
  TileShapeStamper(const TiledMapData& map, TiledCoverage coverage, std::string source)
      : map_(map), coverage_(coverage), source_(std::move(source)) {}

  /// True when the tile (flags ignored) has collision-editor shapes.
  bool hasShapes(std::uint32_t rawGid) const;

  /// Calls block(column + dx, row + dy) for every cell inside `window` that a shape of the
  /// tile `rawGid` at Tiled cell (column, row) covers. Errors: the map has no tile size, a
  /// shape has a coordinate that is not finite or reaches beyond kMaxTileShapeReachTiles.
  Status stamp(std::uint32_t rawGid, std::int64_t column, std::int64_t row, const CellWindow& window,
               const std::function<void(std::int64_t column, std::int64_t row)>& block);

 private:
  using Offsets = std::vector<std::pair<std::int64_t, std::int64_t>>;
  Result<Offsets> rasterise(std::uint32_t rawGid, const TiledTileShapes& tile) const;

  const TiledMapData& map_;
  TiledCoverage coverage_;
  std::string source_;
  std::map<std::uint32_t, Offsets> patterns_;  ///< raw GID -> covered cells relative to the tile's cell
};

}  // namespace sgrl::tools::detail
