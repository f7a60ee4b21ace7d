// Fuzzes the LDtk project reader (parseLdtk) under three option sets: defaults, a level
// absent from the text, and a chosen layer with chosen values. Contract: a grid or an
// error naming the source; a grid is never all blocked or all free, and its size is the
// __cWid x __cHei of an IntGrid layer instance of the text (re-read here with
// nlohmann::json); an unknown level is an error.

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_tiled_contract.h"
#include "import/ldtk_import.h"

namespace {

// A folder that does not exist: external level files never reach a real file.
const std::string kSource = "/nonexistent-sgrl-fuzz/fuzz-input.ldtk";

// Whether some IntGrid layer instance anywhere in the document is width x height cells.
bool hasIntGridOfSize(const nlohmann::json& node, int width, int height, int depth = 0) {
  if (depth > 64) return false;
  if (node.is_object()) {
    const auto type = node.find("__type"), w = node.find("__cWid"), h = node.find("__cHei");
    if (type != node.end() && *type == "IntGrid" && w != node.end() && h != node.end() && w->is_number_integer() &&
        h->is_number_integer() && w->get<std::int64_t>() == width && h->get<std::int64_t>() == height)
      return true;
  }
  if (node.is_structured())
    for (const auto& child : node)
      if (hasIntGridOfSize(child, width, height, depth + 1)) return true;
  return false;
}

void checkSize(std::string_view text, const sgrl::Grid& grid) {
  const auto root = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  sgrl::fuzz::check(hasIntGridOfSize(root, grid.width(), grid.height()),
                    "grid size is no IntGrid layer's __cWid x __cHei");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = sgrl::fuzz::asText(data, size);
  const auto plain = sgrl::tools::parseLdtk(text, kSource, {});
  sgrl::fuzz::checkOkOrNamedError(plain, kSource);
  if (plain.ok()) {
    sgrl::fuzz::checkTiledGrid(*plain);
    checkSize(text, *plain);
  }

  static const std::string kMissingLevel = "fuzz-no-such-level";
  sgrl::tools::ImportOptions level;
  level.ldtkLevel = kMissingLevel;
  const auto missing = sgrl::tools::parseLdtk(text, kSource, level);
  sgrl::fuzz::checkOkOrNamedError(missing, kSource);
  if (missing.ok())
    sgrl::fuzz::check(text.find(kMissingLevel) != std::string_view::npos, "a level absent from the text was found");

  sgrl::tools::ImportOptions chosen;
  chosen.tiledCollisionLayer = "Collisions";
  chosen.ldtkIntGridValues = {"1", "walls"};
  const auto values = sgrl::tools::parseLdtk(text, kSource, chosen);
  sgrl::fuzz::checkOkOrNamedError(values, kSource);
  if (values.ok()) {
    sgrl::fuzz::checkTiledGrid(*values);
    checkSize(text, *values);
  }
  return 0;
}
