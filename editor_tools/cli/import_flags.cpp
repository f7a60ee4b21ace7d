#include "import_flags.h"

#include "import/import_text.h"

namespace sgrl::cli {

void addImportFlags(CLI::App& sub, ImportFlags& flags) {
  flags.options = {
      sub.add_option("--collision-layer", flags.collisionLayer,
                     "Tiled maps: the tile or object layer that holds the walls, named exactly (default: a layer "
                     "named collision or walls, or marked with the collision property; docs/importing-maps.md)"),
      sub.add_option("--collision-objects", flags.collisionObjects,
                     "Tiled object layers: only objects with this name or class are walls (repeat the flag for "
                     "several); default: every rectangle, polygon and ellipse of the layer")
          ->allow_extra_args(false),
      sub.add_option("--coverage", flags.coverage,
                     "Tiled object layers: a cell is blocked when a shape overlaps it at all (any, conservative) or "
                     "covers at least half of it (half)")
          ->capture_default_str(),
  };
}

Status applyImportFlags(const ImportFlags& flags, const std::string& mapPath, tools::ImportOptions& options) {
  bool anyGiven = false;
  std::string given;
  for (const CLI::Option* option : flags.options)
    if (option != nullptr && option->count() > 0) {
      anyGiven = true;
      given = option->get_name();
    }
  const std::string extension = tools::detail::lowerExtension(mapPath);
  if (anyGiven && extension != ".tmj" && extension != ".json" && extension != ".tmx")
    return Error{given + " applies to Tiled maps (.tmj, .json, .tmx) only; '" + mapPath +
                 "' is not one (leave the flag out)"};
  if (!flags.options.empty() && flags.options[0]->count() > 0 && flags.collisionLayer.empty())
    return Error{"--collision-layer '' is not valid; expected the name of a tile or object layer"};
  for (const std::string& filter : flags.collisionObjects)
    if (filter.empty()) return Error{"--collision-objects '' is not valid; expected an object name or class"};
  if (flags.coverage == "any") {
    options.tiledCoverage = tools::TiledCoverage::Any;
  } else if (flags.coverage == "half") {
    options.tiledCoverage = tools::TiledCoverage::Half;
  } else {
    return Error{"--coverage '" + flags.coverage + "' is not valid; expected any or half"};
  }
  options.tiledCollisionLayer = flags.collisionLayer;
  options.tiledCollisionObjects = flags.collisionObjects;
  return Status::success();
}

}  // namespace sgrl::cli
