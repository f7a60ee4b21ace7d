// Fuzzes the Tiled TMX map reader (parseTiledTmx) under two option sets, and the TSX
// tileset reader (parseTsxTilesetText) on the same bytes. Contract: a grid or an error
// naming the source; a finite map's grid has the <map>'s width and height (read here
// with tinyxml2 independently); an unknown collision layer is an error.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <tinyxml2.h>

#include "fuzz_tiled_contract.h"

namespace {

// A folder that does not exist: relative external tilesets never reach a real file.
const std::string kMapSource = "/nonexistent-sgrl-fuzz/fuzz-input.tmx";
const std::string kTilesetSource = "/nonexistent-sgrl-fuzz/fuzz-input.tsx";

/// The <map>'s declared width and height if it is finite; else {-1, -1}.
std::pair<std::int64_t, std::int64_t> declaredSize(std::string_view text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return {-1, -1};
  const tinyxml2::XMLElement* root = document.RootElement();
  if (!root || std::strcmp(root->Name(), "map") != 0) return {-1, -1};
  if (root->Int64Attribute("infinite", 0) != 0) return {-1, -1};
  return {root->Int64Attribute("width", -1), root->Int64Attribute("height", -1)};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sgrl::fuzz::checkTiledInput(sgrl::fuzz::asText(data, size), kMapSource, kTilesetSource, sgrl::tools::parseTiledTmx,
                              sgrl::tools::detail::parseTsxTilesetText, declaredSize);
  return 0;
}
