#pragma once
// The contract both Tiled map harnesses (JSON and TMX) check on one input: the map
// reader under default options and under an absent collision layer, and the format's
// tileset reader on the same bytes.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "fuzz_check.h"
#include "import/tiled_common.h"
#include "import/tiled_import.h"

namespace sgrl::fuzz {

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
    checkGrid(*result);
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
    checkGrid(*withLayer);
    check(text.find(kMissingLayer) != std::string_view::npos, "a collision layer absent from the text was found");
  }

  const auto tileset = parseTileset(text, tilesetSource, "collision");
  checkOkOrNamedError(tileset, tilesetSource);
  if (tileset.ok())
    for (std::uint32_t id : *tileset)
      check(id <= sgrl::tools::detail::kTiledGidMask, "tileset tile id exceeds the GID mask");
}

}  // namespace sgrl::fuzz
