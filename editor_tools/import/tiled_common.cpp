#include "import/tiled_common.h"

#include <algorithm>
#include <limits>

#include "import/import_text.h"

namespace sgrl::tools::detail {

Status checkTiledBlockSize(std::int64_t x, std::int64_t y, std::int64_t width, std::int64_t height,
                           const std::string& source, const std::string& where) {
  if (width <= 0 || height <= 0)
    return importError(source, where,
                       "size " + std::to_string(width) + " x " + std::to_string(height) +
                           " is not valid; expected positive width and height");
  // Each side is checked before the product, which could overflow for garbled sizes.
  if (width > kMaxTiledCoordinate || height > kMaxTiledCoordinate || width * height > kMaxImportCells)
    return importError(source, where,
                       "size " + std::to_string(width) + " x " + std::to_string(height) + " is too large");
  if (!magnitudeAtMost(x, kMaxTiledCoordinate) || !magnitudeAtMost(y, kMaxTiledCoordinate))
    return importError(source, where,
                       "position (" + std::to_string(x) + ", " + std::to_string(y) + ") is out of range");
  return Status::success();
}

Result<std::vector<std::uint32_t>> loadExternalTileset(const std::string& path, const std::string& property) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  const std::string extension = lowerExtension(path);
  if (extension == ".tsx" || extension == ".xml") return parseTsxTilesetText(*text, path, property);
  if (extension == ".tsj" || extension == ".json") return parseJsonTilesetText(*text, path, property);
  return importError(path, "tileset",
                     "unknown tileset extension " + quoted(extension) + "; expected .tsj, .json or .tsx");
}

Status addTilesetCollisionGids(TiledMapData& map, std::int64_t firstGid, const std::vector<std::uint32_t>& localIds,
                               const std::string& source, const std::string& where) {
  if (firstGid < 1 || firstGid > kTiledGidMask)
    return importError(source, where, "firstgid " + std::to_string(firstGid) + " is not valid; expected 1 or more");
  for (std::uint32_t id : localIds) {
    const std::int64_t gid = firstGid + id;
    if (gid > kTiledGidMask) return importError(source, where, "tile id " + std::to_string(id) + " is out of range");
    map.collisionGids.push_back(static_cast<std::uint32_t>(gid));
  }
  return Status::success();
}

bool tiledTruthy(std::string_view text) {
  const std::string lower = toLower(trim(text));
  return lower == "true" || lower == "1";
}

namespace {

struct Bounds {
  std::int64_t minX = std::numeric_limits<std::int64_t>::max(), minY = minX;
  std::int64_t maxX = std::numeric_limits<std::int64_t>::min(), maxY = maxX;  // exclusive
  bool empty() const { return minX > maxX; }
};

bool isCollisionName(const std::string& name) {
  const std::string lower = toLower(name);
  return lower == "collision" || lower == "walls";
}

Bounds boundsOf(const TiledTileLayer& layer, Bounds bounds = {}) {
  for (const auto& block : layer.blocks) {
    bounds.minX = std::min(bounds.minX, block.x);
    bounds.minY = std::min(bounds.minY, block.y);
    bounds.maxX = std::max(bounds.maxX, block.x + block.width);
    bounds.maxY = std::max(bounds.maxY, block.y + block.height);
  }
  return bounds;
}

std::int64_t cellsIn(const TiledTileLayer& layer) {
  std::int64_t cells = 0;
  for (const auto& block : layer.blocks) cells += block.width * block.height;
  return cells;
}

// An infinite map's grid spans its chunks' bounding box, so two chunks far apart in a
// file of a few hundred bytes would allocate the whole box. Reject a box that is both
// large and mostly not covered by any chunk.
bool tooSparse(const Bounds& bounds, std::int64_t cells) {
  const std::int64_t area = (bounds.maxX - bounds.minX) * (bounds.maxY - bounds.minY);
  return area > kMinSparseCheckCells && area > kMaxChunkSpanPerCell * cells;
}

Error sparseError(const std::string& source, const std::string& where, const Bounds& bounds, std::int64_t cells) {
  return importError(source, where,
                     "chunks span " + std::to_string(bounds.maxX - bounds.minX) + " x " +
                         std::to_string(bounds.maxY - bounds.minY) + " cells but hold only " + std::to_string(cells) +
                         "; crop the map in Tiled (erase the far-away tiles, or make the map finite)");
}

// Each layer on its own first, so the message names the layer with the stray chunk;
// then all layers together (each may be compact but lie far from the others).
Status checkChunkDensity(const TiledMapData& map, const Bounds& all, const std::string& source) {
  std::int64_t totalCells = 0;
  for (const auto& layer : map.layers) {
    if (layer.blocks.empty()) continue;
    const std::int64_t cells = cellsIn(layer);
    totalCells += cells;
    const Bounds own = boundsOf(layer);
    if (tooSparse(own, cells)) return sparseError(source, "layer '" + layer.name + "'", own, cells);
  }
  if (!tooSparse(all, totalCells)) return Status::success();
  std::string names;  // the layers whose chunks reach the edges of the box
  for (const auto& layer : map.layers) {
    if (layer.blocks.empty()) continue;
    const Bounds own = boundsOf(layer);
    if (own.minX == all.minX || own.minY == all.minY || own.maxX == all.maxX || own.maxY == all.maxY)
      names += (names.empty() ? "'" : ", '") + layer.name + "'";
  }
  return sparseError(source, "layers " + names + " together", all, totalCells);
}

}  // namespace

Result<Grid> buildTiledGrid(TiledMapData map, const ImportOptions& options, const std::string& source) {
  if (map.layers.empty()) return importError(source, "layers", "the map has no tile layer; expected at least one");

  // Which layers count, and whether any non-empty tile or only collision tiles block.
  std::vector<const TiledTileLayer*> chosen;
  bool onlyCollisionTiles = false;
  if (!options.tiledCollisionLayer.empty()) {
    for (const auto& layer : map.layers)
      if (layer.name == options.tiledCollisionLayer) chosen.push_back(&layer);
    if (chosen.empty()) {
      std::string names;
      for (const auto& layer : map.layers) names += (names.empty() ? "'" : ", '") + layer.name + "'";
      return importError(source, "layers",
                         "no tile layer named '" + options.tiledCollisionLayer +
                             "' (option tiledCollisionLayer); tile layers are " + names);
    }
  }
  if (chosen.empty())
    for (const auto& layer : map.layers)
      if (isCollisionName(layer.name)) chosen.push_back(&layer);
  if (chosen.empty())
    for (const auto& layer : map.layers)
      if (layer.hasCollisionProperty) chosen.push_back(&layer);
  if (chosen.empty() && !map.collisionGids.empty()) {
    for (const auto& layer : map.layers) chosen.push_back(&layer);
    onlyCollisionTiles = true;
  }
  if (chosen.empty()) chosen.push_back(&map.layers.front());

  // The grid spans the map (finite) or every tile layer's chunks (infinite).
  Bounds bounds;
  if (!map.infinite) {
    bounds = {0, 0, map.width, map.height};
  } else {
    for (const auto& layer : map.layers) bounds = boundsOf(layer, bounds);
    if (bounds.empty()) return importError(source, "chunks", "the infinite map has no chunks; expected tile data");
    if (Status dense = checkChunkDensity(map, bounds, source); !dense) return dense.error();
  }
  const std::int64_t width = bounds.maxX - bounds.minX, height = bounds.maxY - bounds.minY;
  if (width <= 0 || height <= 0 || width * height > kMaxImportCells)
    return importError(
        source, map.infinite ? "chunks" : "width/height",
        "map of " + std::to_string(width) + " x " + std::to_string(height) + " tiles is empty or too large");

  for (const TiledTileLayer* layer : chosen)
    for (const auto& block : layer->blocks)
      if (block.x < bounds.minX || block.y < bounds.minY || block.x + block.width > bounds.maxX ||
          block.y + block.height > bounds.maxY ||
          block.gids.size() != static_cast<std::size_t>(block.width * block.height))
        return importError(source, "layer '" + layer->name + "'", "tile data does not fit the map size");

  std::sort(map.collisionGids.begin(), map.collisionGids.end());
  Grid grid(static_cast<int>(width), static_cast<int>(height));
  for (const TiledTileLayer* layer : chosen)
    for (const auto& block : layer->blocks)
      for (std::int64_t row = 0; row < block.height; ++row)
        for (std::int64_t column = 0; column < block.width; ++column) {
          const std::uint32_t gid = block.gids[static_cast<std::size_t>(row * block.width + column)];
          if (gid == 0) continue;
          if (onlyCollisionTiles && !std::binary_search(map.collisionGids.begin(), map.collisionGids.end(), gid))
            continue;
          const std::int64_t x = block.x + column - bounds.minX;
          const std::int64_t y = bounds.maxY - 1 - (block.y + row);  // Tiled rows go down
          grid.setBlocked(static_cast<int>(x), static_cast<int>(y));
        }
  return grid;
}

}  // namespace sgrl::tools::detail
