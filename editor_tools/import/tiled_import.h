#pragma once
// Tiled maps: JSON (.tmj/.json) and XML (.tmx), orthogonal tile layers.
// Supported: CSV / base64 layer data (uncompressed, zlib, gzip, zstd), TMX <tile>
// elements, infinite maps made of chunks, group layers, embedded tilesets and
// external tilesets (.tsj/.json or .tsx) referenced by `source`. The flip flags (top
// bits of each GID) flip a tile's collision-editor shapes and are otherwise ignored.
// One tile = one cell (cell size 1, origin (0, 0)); the top tile row becomes the top grid row.
//
// Object layers: rectangles, polygons and ellipses (rotation, layer and group offsets)
// are rasterised with ImportOptions::tiledCoverage; points, polylines, text and tile
// objects never block (tiled_objects.h). So are the shapes drawn on tileset tiles in
// Tiled's collision editor, where a tile layer draws those tiles (tiled_tile_shapes.h).
//
// Which cells are blocked (the first rule that applies; see docs/importing-maps.md):
//  1. options.tiledCollisionLayer set: the tile and object layer(s) with exactly that name.
//  2. tile or object layer(s) named "collision" or "walls" (any case).
//  3. tile or object layer(s) with bool property <tiledCollisionProperty> = true.
//  4. tileset tiles with bool property <tiledCollisionProperty> = true or with collision-
//     editor shapes: the cells such tiles cover in any tile layer.
// Tile layers block with their non-empty tiles, except that a layer holding a tile with
// collision-editor shapes blocks only with the shapes' cells and its tiles that have the
// property; object layers block with the objects that pass options.tiledCollisionObjects. No rule applies, or the grid
// is 100 % blocked or 100 % free: the import fails with one line listing the layers and how to mark collision.

#include <string>
#include <string_view>

#include "import/import_map.h"

namespace sgrl::tools {

/// Parses a Tiled JSON map held in memory. `path` names it in messages and anchors
/// external tilesets.
Result<Grid> parseTiledJson(std::string_view text, const std::string& path, const ImportOptions& options);
/// Parses a Tiled TMX map held in memory (same conventions as parseTiledJson).
Result<Grid> parseTiledTmx(std::string_view text, const std::string& path, const ImportOptions& options);
/// parseTiledJson / parseTiledTmx with the map's format and its declared agent size (the map property
/// kAgentSizeProperty, "tile" or "paper"; any other value is an error).
Result<ImportedMap> parseTiledJsonMap(std::string_view text, const std::string& path, const ImportOptions& options);
Result<ImportedMap> parseTiledTmxMap(std::string_view text, const std::string& path, const ImportOptions& options);

Result<ImportedMap> importTiledJson(const std::string& path, const ImportOptions& options);
Result<ImportedMap> importTiledTmx(const std::string& path, const ImportOptions& options);

}  // namespace sgrl::tools
