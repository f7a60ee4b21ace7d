#pragma once
// The contract both Tiled map harnesses (JSON and TMX) check on one input: the map
// reader under default options, under an absent collision layer, and under an object
// filter with coverage "half"; and the format's tileset reader on the same bytes. A grid
// the reader returns is never all blocked or all free (that is an error instead).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "fuzz_check.h"
#include "import/tiled_common.h"
#include "import/tiled_import.h"

namespace sgrl::fuzz {

/// checkGrid, and neither every cell blocked nor every cell free.
inline void checkTiledGrid(const Grid& grid) {
  checkGrid(grid);
  check(grid.blockedCount() > 0 && grid.blockedCount() < grid.cellCount(),
        "a Tiled grid with every cell blocked or every cell free was returned instead of an error");
}

/// parseMap(text, source, options), parseTileset(text, source, collisionProperty) and
/// declaredSize(text) -> {width, height} ({-1, -1} when the size is not declared or the
/// map is infinite), read independently of the importer.
template <class ParseMap, class ParseTileset, class DeclaredSize>
void checkTiledInput(std::string_view text, const std::string& mapSource, const std::string& tilesetSource,
                     ParseMap parseMap, ParseTileset parseTileset, DeclaredSize declaredSize) {
  static const std::string kMissingLayer = "fuzz-no-such-layer";
  const auto result = parseMap(text, mapSource, sgrl::tools::ImportOptions{});
  checkOkOrNamedError(result, mapSource);
  if (result.ok()) {
    checkTiledGrid(*result);
    const auto [width, height] = declaredSize(text);
    if (width >= 0)
      check(result->width() == width && result->height() == height, "grid size differs from the map's width/height");
  }

  sgrl::tools::ImportOptions named;
  named.tiledCollisionLayer = kMissingLayer;
  named.tiledCollisionProperty = "solid";
  const auto withLayer = parseMap(text, mapSource, named);
  checkOkOrNamedError(withLayer, mapSource);
  if (withLayer.ok()) {
    checkTiledGrid(*withLayer);
    check(text.find(kMissingLayer) != std::string_view::npos, "a collision layer absent from the text was found");
  }

  sgrl::tools::ImportOptions objects;
  objects.tiledCollisionObjects = {"wall", "rock"};
  objects.tiledCoverage = sgrl::tools::TiledCoverage::Half;
  const auto filtered = parseMap(text, mapSource, objects);
  checkOkOrNamedError(filtered, mapSource);
  if (filtered.ok()) checkTiledGrid(*filtered);

  const auto tileset = parseTileset(text, tilesetSource, "collision");
  checkOkOrNamedError(tileset, tilesetSource);
  if (tileset.ok())
    for (std::uint32_t id : tileset->ids)
      check(id <= sgrl::tools::detail::kTiledGidMask, "tileset tile id exceeds the GID mask");
}

}  // namespace sgrl::fuzz
