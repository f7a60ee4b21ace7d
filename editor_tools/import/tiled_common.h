#pragma once
// Format-neutral half of the Tiled importers: decoding layer data (CSV, base64,
// zlib/gzip/zstd), flip flags, external tilesets, and turning decoded tile layers
// into a Grid under the collision rule of tiled_import.h.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "import/import_map.h"

namespace sgrl::tools::detail {

/// Tiled stores flip/rotation flags in the top 4 bits of a GID.
constexpr std::uint32_t kTiledGidMask = 0x0FFFFFFFu;
/// The flip flags of an orthogonal map's tile (the fourth, 0x10000000, is for hexagonal maps).
constexpr std::uint32_t kTiledFlipHorizontal = 0x80000000u;
constexpr std::uint32_t kTiledFlipVertical = 0x40000000u;
constexpr std::uint32_t kTiledFlipDiagonal = 0x20000000u;
/// Chunk and layer coordinates beyond this are rejected as garbled.
constexpr std::int64_t kMaxTiledCoordinate = std::int64_t{1} << 30;
/// An infinite map whose chunks' bounding box exceeds kMinSparseCheckCells cells and
/// kMaxChunkSpanPerCell times the cells its chunks hold is rejected as too sparse.
constexpr std::int64_t kMinSparseCheckCells = std::int64_t{1} << 24;
constexpr std::int64_t kMaxChunkSpanPerCell = 64;

/// A rectangle of tiles in Tiled coordinates (x right, y DOWN), GIDs row by row with
/// their flip flags (gid & kTiledGidMask is the tile). A finite layer is one block at (0, 0).
struct TiledBlock {
  std::int64_t x = 0, y = 0, width = 0, height = 0;
  std::vector<std::uint32_t> gids;
};

struct TiledTileLayer {
  std::string name;
  bool hasCollisionProperty = false;  ///< the layer (or a parent group) has <property> = true
  std::vector<TiledBlock> blocks;
};

/// What an object is in Tiled. Only rectangles, polygons and ellipses enclose an area;
/// the others are read so that messages can name them, and never block a cell.
enum class TiledShape { Rectangle, Ellipse, Polygon, Polyline, Point, Text, Tile };

/// One object, in Tiled pixels (x right, y down) as the file stores it.
struct TiledObject {
  std::int64_t id = 0;
  std::string name;
  std::string className;  ///< "type" (Tiled < 1.9, and 1.10+) or "class" (1.9)
  TiledShape shape = TiledShape::Rectangle;
  double x = 0.0, y = 0.0;           ///< top-left of a rectangle / ellipse, first point's origin of a polygon
  double width = 0.0, height = 0.0;  ///< rectangle and ellipse
  double rotation = 0.0;             ///< degrees, clockwise on screen, about (x, y)
  std::vector<std::pair<double, double>> points;  ///< polygon / polyline, relative to (x, y)
  std::string templateFile;                       ///< an instance of a template (.tx): its shape is not read
  /// Custom properties (name, value as text: bools "true"/"false", numbers as written), for the filters.
  std::vector<std::pair<std::string, std::string>> properties;
};

struct TiledObjectLayer {
  std::string name;
  bool hasCollisionProperty = false;    ///< the layer (or a parent group) has <property> = true
  double offsetX = 0.0, offsetY = 0.0;  ///< pixels: the layer's offsetx/offsety plus its groups'
  std::vector<TiledObject> objects;
};

/// The collision-editor shapes of one tileset tile, in the pixels of the tile's image
/// (x right, y down from its top-left corner).
struct TiledTileShapes {
  std::uint32_t id = 0;                 ///< local tile id (TiledTilesetCollision) or GID (TiledMapData)
  double width = 0.0, height = 0.0;     ///< the tile's image, pixels (0: the tileset's tile size)
  double offsetX = 0.0, offsetY = 0.0;  ///< the tileset's <tileoffset>, pixels
  std::vector<TiledObject> objects;
};

struct TiledMapData {
  std::int64_t width = 0, height = 0;          ///< map size in tiles (finite maps)
  std::int64_t tileWidth = 0, tileHeight = 0;  ///< pixels per tile (0 when absent); objects need them
  bool infinite = false;
  std::vector<TiledTileLayer> layers;                   ///< tile layers in document order, groups flattened
  std::vector<TiledObjectLayer> objectLayers;           ///< object layers in document order, groups flattened
  std::vector<std::uint32_t> collisionGids;             ///< GIDs of tileset tiles with <property> = true (sorted)
  std::map<std::uint32_t, TiledTileShapes> tileShapes;  ///< GID -> the tile's collision-editor shapes
};

/// How a layer's data is stored.
struct TiledEncoding {
  std::string encoding;     ///< "csv", "base64" (or "" for TMX <tile> elements / JSON arrays)
  std::string compression;  ///< "", "zlib", "gzip", "zstd"
};

/// Decodes `count` GIDs from CSV text or base64 (+ compression), flip flags kept.
/// `where` names the layer/chunk in errors.
Result<std::vector<std::uint32_t>> decodeTiledGids(std::string_view text, const TiledEncoding& encoding,
                                                   std::int64_t count, const std::string& source,
                                                   const std::string& where);
/// decodeTiledGids with the flip flags cleared.
Result<std::vector<std::uint32_t>> decodeTiledData(std::string_view text, const TiledEncoding& encoding,
                                                   std::int64_t count, const std::string& source,
                                                   const std::string& where);

/// Checks a block's size and coordinates before its data is decoded.
Status checkTiledBlockSize(std::int64_t x, std::int64_t y, std::int64_t width, std::int64_t height,
                           const std::string& source, const std::string& where);

/// What a tileset says about collision.
struct TiledTilesetCollision {
  std::vector<std::uint32_t> ids;            ///< local tile ids whose bool property is true
  std::vector<TiledTileShapes> shapes;       ///< tiles with shapes drawn in Tiled's collision editor (an objectgroup)
  double tileWidth = 0.0, tileHeight = 0.0;  ///< the tileset's tile size, pixels (0 when absent: the map's)
  double offsetX = 0.0, offsetY = 0.0;       ///< <tileoffset>, pixels
};

/// The collision of an external tileset file (.tsj/.json or .tsx by extension).
Result<TiledTilesetCollision> loadExternalTileset(const std::string& path, const std::string& property);

/// Implemented by the JSON / TMX importers: the collision of a tileset document.
Result<TiledTilesetCollision> parseJsonTilesetText(std::string_view text, const std::string& path,
                                                   const std::string& property);
Result<TiledTilesetCollision> parseTsxTilesetText(std::string_view text, const std::string& path,
                                                  const std::string& property);

/// Adds firstgid + id for every local id to map.collisionGids and every tile's shapes to
/// map.tileShapes (checking for overflow); a tile without its own size takes the tileset's.
Status addTilesetCollision(TiledMapData& map, std::int64_t firstGid, const TiledTilesetCollision& tileset,
                           const std::string& source, const std::string& where);

/// Applies the collision rule and builds the grid (row 0 = bottom tile row).
Result<Grid> buildTiledGrid(TiledMapData map, const ImportOptions& options, const std::string& source);

/// True for property values that mean "true": bool true, or the text "true"/"1".
bool tiledTruthy(std::string_view text);

/// The agent size a map's custom properties (name, text) declare with kAgentSizeProperty ("tile" or
/// "paper"); nullopt when absent, an error naming the file and the property for any other value.
Result<std::optional<AgentSizing>> declaredAgentSize(const std::vector<std::pair<std::string, std::string>>& properties,
                                                     const std::string& source);

}  // namespace sgrl::tools::detail
