#include "import/tiled_common.h"

#include <algorithm>
#include <limits>

#include "import/import_text.h"
#include "import/tiled_objects.h"
#include "import/tiled_tile_shapes.h"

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

Result<TiledTilesetCollision> loadExternalTileset(const std::string& path, const std::string& property) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  const std::string extension = lowerExtension(path);
  if (extension == ".tsx" || extension == ".xml") return parseTsxTilesetText(*text, path, property);
  if (extension == ".tsj" || extension == ".json") return parseJsonTilesetText(*text, path, property);
  return importError(path, "tileset",
                     "unknown tileset extension " + quoted(extension) + "; expected .tsj, .json or .tsx");
}

Status addTilesetCollision(TiledMapData& map, std::int64_t firstGid, const TiledTilesetCollision& tileset,
                           const std::string& source, const std::string& where) {
  if (firstGid < 1 || firstGid > kTiledGidMask)
    return importError(source, where, "firstgid " + std::to_string(firstGid) + " is not valid; expected 1 or more");
  const auto gidOf = [&](std::uint32_t id) -> Result<std::uint32_t> {
    const std::int64_t gid = firstGid + id;
    if (gid > kTiledGidMask) return importError(source, where, "tile id " + std::to_string(id) + " is out of range");
    return static_cast<std::uint32_t>(gid);
  };
  for (std::uint32_t id : tileset.ids) {
    auto gid = gidOf(id);
    if (!gid) return gid.error();
    map.collisionGids.push_back(*gid);
  }
  for (const TiledTileShapes& shapes : tileset.shapes) {
    auto gid = gidOf(shapes.id);
    if (!gid) return gid.error();
    TiledTileShapes placed = shapes;
    placed.id = *gid;
    if (!(placed.width > 0.0 && placed.height > 0.0))
      placed.width = tileset.tileWidth, placed.height = tileset.tileHeight;
    placed.offsetX = tileset.offsetX;
    placed.offsetY = tileset.offsetY;
    map.tileShapes[*gid] = std::move(placed);  // a later tileset claiming the same GID wins, as in Tiled
  }
  return Status::success();
}

bool tiledTruthy(std::string_view text) {
  const std::string lower = toLower(trim(text));
  return lower == "true" || lower == "1";
}

Result<std::optional<AgentSizing>> declaredAgentSize(const std::vector<std::pair<std::string, std::string>>& properties,
                                                     const std::string& source) {
  for (const auto& [name, value] : properties) {
    if (name != kAgentSizeProperty) continue;
    const std::optional<AgentSizing> sizing = parseAgentSizing(std::string(trim(value)));
    if (!sizing || *sizing == AgentSizing::ByMapKind)
      return importError(source, std::string("map property '") + kAgentSizeProperty + "'",
                         quoted(value) + " is not an agent size; expected 'tile' (an NPC sized for the tiles) or " +
                             "'paper' (the paper's robot, radius 0.3 + safety 0.9), or remove the property");
    return std::optional<AgentSizing>{*sizing};
  }
  return std::optional<AgentSizing>{};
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

namespace {

// The layers whose contents are walls, under the rule of tiled_import.h.
struct CollisionChoice {
  std::vector<const TiledTileLayer*> tiles;
  std::vector<const TiledObjectLayer*> objects;
  bool onlyCollisionTiles = false;  ///< rule 4: only tileset tiles with the property or with shapes block
  std::string what;                 ///< what marks collision, for messages
};

std::string quotedList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "'" : ", '") + name + "'";
  return out;
}

// "tile layers 'a', 'b'; object layers 'c'": every layer the importer read, by kind.
std::string layerInventory(const TiledMapData& map) {
  std::vector<std::string> tiles, objects;
  for (const auto& layer : map.layers) tiles.push_back(layer.name);
  for (const auto& layer : map.objectLayers) objects.push_back(layer.name);
  return (tiles.empty() ? std::string("no tile layer") : "tile layers " + quotedList(tiles)) + "; " +
         (objects.empty() ? std::string("no object layer") : "object layers " + quotedList(objects));
}

std::string howToMarkCollision(const ImportOptions& options) {
  return "mark the walls with a tile or object layer named collision or walls, the bool property '" +
         options.tiledCollisionProperty +
         "' = true on a layer or on tileset tiles, shapes drawn on tileset tiles in Tiled's collision editor, or "
         "choose the layer with --collision-layer NAME";
}

std::string describeChosen(const CollisionChoice& choice) {
  std::vector<std::string> names;
  for (const TiledTileLayer* layer : choice.tiles) names.push_back(layer->name);
  for (const TiledObjectLayer* layer : choice.objects) names.push_back(layer->name);
  return "layer(s) " + quotedList(names);
}

template <class Pick>
void pickLayers(const TiledMapData& map, CollisionChoice& choice, Pick&& pick) {
  for (const auto& layer : map.layers)
    if (pick(layer.name, layer.hasCollisionProperty)) choice.tiles.push_back(&layer);
  for (const auto& layer : map.objectLayers)
    if (pick(layer.name, layer.hasCollisionProperty)) choice.objects.push_back(&layer);
}

Result<CollisionChoice> chooseCollision(const TiledMapData& map, const ImportOptions& options,
                                        const std::string& source) {
  CollisionChoice choice;
  const auto found = [&] { return !choice.tiles.empty() || !choice.objects.empty(); };
  if (!options.tiledCollisionLayer.empty()) {
    pickLayers(map, choice, [&](const std::string& name, bool) { return name == options.tiledCollisionLayer; });
    if (!found())
      return importError(source, "layers",
                         "no tile or object layer named '" + options.tiledCollisionLayer +
                             "' (--collision-layer, option tiledCollisionLayer; names are matched exactly); " +
                             layerInventory(map));
    choice.what = describeChosen(choice) + " (--collision-layer)";
  }
  if (!found()) {
    pickLayers(map, choice, [](const std::string& name, bool) { return isCollisionName(name); });
    if (found()) choice.what = describeChosen(choice) + " (named collision or walls)";
  }
  if (!found()) {
    pickLayers(map, choice, [](const std::string&, bool property) { return property; });
    if (found()) choice.what = describeChosen(choice) + " (property '" + options.tiledCollisionProperty + "')";
  }
  if (!found() && (!map.collisionGids.empty() || !map.tileShapes.empty())) {
    for (const auto& layer : map.layers) choice.tiles.push_back(&layer);
    choice.onlyCollisionTiles = true;
    choice.what = "tileset tiles with property '" + options.tiledCollisionProperty + "' or collision-editor shapes";
  }
  if (!found() && !choice.onlyCollisionTiles)
    return importError(
        source, "collision",
        "nothing marks which cells are blocked (" + layerInventory(map) + "); " + howToMarkCollision(options));
  if (!options.tiledCollisionObjects.empty() && choice.objects.empty())
    return importError(source, "collision objects",
                       "--collision-objects " + quotedList(options.tiledCollisionObjects) +
                           " filters objects, but collision comes from " + choice.what +
                           ", no object layer; choose the object layer with --collision-layer NAME (" +
                           layerInventory(map) + ")");
  return choice;
}

bool layerHasShapes(const TiledTileLayer& layer, const TileShapeStamper& shapes) {
  for (const auto& block : layer.blocks)
    for (std::uint32_t gid : block.gids)
      if (shapes.hasShapes(gid)) return true;
  return false;
}

}  // namespace

Result<Grid> buildTiledGrid(TiledMapData map, const ImportOptions& options, const std::string& source) {
  if (map.layers.empty() && map.objectLayers.empty())
    return importError(source, "layers", "the map has no tile layer and no object layer; expected at least one");
  std::sort(map.collisionGids.begin(), map.collisionGids.end());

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
  Result<CollisionChoice> choice = chooseCollision(map, options, source);
  if (!choice) return choice.error();

  for (const TiledTileLayer* layer : choice->tiles)
    for (const auto& block : layer->blocks)
      if (block.x < bounds.minX || block.y < bounds.minY || block.x + block.width > bounds.maxX ||
          block.y + block.height > bounds.maxY ||
          block.gids.size() != static_cast<std::size_t>(block.width * block.height))
        return importError(source, "layer '" + layer->name + "'", "tile data does not fit the map size");

  Grid grid(static_cast<int>(width), static_cast<int>(height));
  const auto blockTile = [&](std::int64_t column, std::int64_t row) {  // Tiled tile coordinates, rows go down
    grid.setBlocked(static_cast<int>(column - bounds.minX), static_cast<int>(bounds.maxY - 1 - row));
  };
  const CellWindow window{bounds.minX, bounds.minY, bounds.maxX, bounds.maxY};
  TileShapeStamper shapes(map, options.tiledCoverage, source);
  for (const TiledTileLayer* layer : choice->tiles) {
    // A layer holding tiles with collision-editor shapes takes its walls from the shapes
    // (and from tiles with the collision property), not from every tile it holds.
    const bool byTileCollision = choice->onlyCollisionTiles || layerHasShapes(*layer, shapes);
    for (const auto& block : layer->blocks)
      for (std::int64_t row = 0; row < block.height; ++row)
        for (std::int64_t column = 0; column < block.width; ++column) {
          const std::uint32_t rawGid = block.gids[static_cast<std::size_t>(row * block.width + column)];
          const std::uint32_t gid = rawGid & kTiledGidMask;
          if (gid == 0) continue;
          const std::int64_t x = block.x + column, y = block.y + row;
          if (!byTileCollision || std::binary_search(map.collisionGids.begin(), map.collisionGids.end(), gid)) {
            blockTile(x, y);
          } else if (Status stamped = shapes.stamp(rawGid, x, y, window, blockTile); !stamped) {
            return stamped.error();
          }
        }
  }
  if (Status objects = rasteriseObjectLayers(choice->objects, map, options, window, blockTile, source); !objects)
    return objects.error();

  // A level where nothing or everything is a wall is never what the map's author meant.
  const std::size_t blocked = grid.blockedCount(), cells = grid.cellCount();
  if (blocked == cells || blocked == 0)
    return importError(source, "collision",
                       choice->what + (blocked == 0 ? " leave every cell free" : " block every cell") + " (" +
                           std::to_string(blocked) + " of " + std::to_string(cells) + " cells blocked; " +
                           layerInventory(map) + "); " + howToMarkCollision(options));
  return grid;
}

}  // namespace sgrl::tools::detail
