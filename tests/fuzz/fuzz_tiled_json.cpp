// Fuzzes the Tiled JSON map reader (parseTiledJson) under two option sets, and the
// JSON tileset reader (parseJsonTilesetText) on the same bytes. Contract: a grid or an
// error naming the source; a finite map's grid has the map's width and height (read
// here with nlohmann::json independently); an unknown collision layer is an error.

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_tiled_contract.h"

namespace {

// A folder that does not exist: relative external tilesets never reach a real file.
const std::string kMapSource = "/nonexistent-sgrl-fuzz/fuzz-input.tmj";
const std::string kTilesetSource = "/nonexistent-sgrl-fuzz/fuzz-input.tsj";

/// The map's declared width and height if it is a finite JSON object map; else {-1, -1}.
std::pair<std::int64_t, std::int64_t> declaredSize(std::string_view text) {
  const auto root = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (!root.is_object()) return {-1, -1};
  const auto infinite = root.find("infinite");
  if (infinite != root.end() && infinite->is_boolean() && infinite->get<bool>()) return {-1, -1};
  const auto width = root.find("width"), height = root.find("height");
  if (width == root.end() || height == root.end() || !width->is_number_integer() || !height->is_number_integer())
    return {-1, -1};
  return {width->get<std::int64_t>(), height->get<std::int64_t>()};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sgrl::fuzz::checkTiledInput(sgrl::fuzz::asText(data, size), kMapSource, kTilesetSource, sgrl::tools::parseTiledJson,
                              sgrl::tools::detail::parseJsonTilesetText, declaredSize);
  return 0;
}
