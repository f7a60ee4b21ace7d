#pragma once
// Tiled collision objects: rectangles, polygons and ellipses of an object layer turned
// into polygons in tile units and rasterised with the coverage rule of ImportOptions
// (docs/importing-maps.md, "Object layers"). Format-neutral: the JSON and TMX readers
// fill TiledObjectLayer, this file does the geometry.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "import/cell_coverage.h"
#include "import/tiled_common.h"

namespace sgrl::tools::detail {

/// Ellipses become circumscribed polygons whose vertices lie at most this far outside
/// the true ellipse, in tiles (so coverage "any" never misses a cell the ellipse enters).
constexpr double kEllipseToleranceTiles = 1e-3;
/// Vertex count limits of an ellipse's polygon (the count grows with the ellipse's size).
constexpr int kEllipseMinVertices = 16;
constexpr int kEllipseMaxVertices = 4096;
/// Coverage "any": areas at or below this (cell units) are rounding, not overlap.
constexpr double kCoverageAreaEpsilon = 1e-9;

/// Vertices of a circumscribed ellipse polygon with semi-axes (in tiles) up to `semiAxisTiles`:
/// a multiple of 4, so the polygon's bounding box is the ellipse's.
int ellipseVertexCount(double semiAxisTiles);

/// The object's outline in pixels (x right, y down), rotation applied, moved by (offsetX,
/// offsetY) pixels; empty for shapes that enclose no area. `pixelsPerTile` sets the
/// ellipse's vertex count (kEllipseToleranceTiles is in tiles of that many pixels).
std::vector<PlanePoint> objectOutlinePixels(const TiledObject& object, double offsetX, double offsetY,
                                            double pixelsPerTile);

/// The object's outline in tile units (x right, y down; tile (c, r) is [c, c + 1) x [r, r + 1)),
/// rotation and layer offset applied; empty for shapes that enclose no area (points,
/// polylines, text, tile objects, zero-size rectangles and ellipses).
std::vector<PlanePoint> objectOutline(const TiledObject& object, const TiledObjectLayer& layer, double tileWidth,
                                      double tileHeight);

/// True when a shape of `area` (cell units, in (0, 1]) blocks its cell under `coverage`.
bool coverageBlocks(TiledCoverage coverage, double area);

/// Finite coordinates, sizes and rotation (points included).
bool objectIsFinite(const TiledObject& object);

/// Calls block(column, row) (Tiled tile coordinates) for every cell of `window` that a
/// counted object of `layers` (tiled_object_filter.h) covers under options.tiledCoverage.
/// Errors: the map has no tile size, an object has a coordinate that is not finite, a filter
/// is malformed or matches nothing.
Status rasteriseObjectLayers(const std::vector<const TiledObjectLayer*>& layers, const TiledMapData& map,
                             const ImportOptions& options, const CellWindow& window,
                             const std::function<void(std::int64_t column, std::int64_t row)>& block,
                             const std::string& source);

}  // namespace sgrl::tools::detail
