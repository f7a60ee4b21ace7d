#include "import_flags.h"

#include "import/import_text.h"

namespace sgrl::cli {

namespace {

bool isTiled(const std::string& extension) {
  return extension == ".tmj" || extension == ".json" || extension == ".tmx";
}

// The first of `options` that was given, or nullptr.
const CLI::Option* firstGiven(const std::vector<CLI::Option*>& options) {
  for (const CLI::Option* option : options)
    if (option != nullptr && option->count() > 0) return option;
  return nullptr;
}

}  // namespace

void addImportFlags(CLI::App& sub, ImportFlags& flags) {
  flags.collisionLayerOption =
      sub.add_option("--collision-layer", flags.collisionLayer,
                     "Tiled maps: the tile or object layer that holds the walls; LDtk: the IntGrid layer; named "
                     "exactly (default: a layer named collision or walls, or marked with the collision property; "
                     "docs/importing-maps.md)");
  flags.tiledOptions = {
      sub.add_option("--collision-objects", flags.collisionObjects,
                     "Tiled object layers: which objects are walls: NAME (name or class), name:NAME, class:CLASS, "
                     "prop:KEY, prop:KEY=VALUE, or !FILTER to leave objects out; repeat the flag for several "
                     "(default: every rectangle, polygon and ellipse of the layer)")
          ->allow_extra_args(false),
      sub.add_option("--coverage", flags.coverage,
                     "Tiled object layers and collision-editor shapes: a cell is blocked when a shape overlaps it at "
                     "all (any, conservative) or covers at least half of it (half)")
          ->capture_default_str(),
  };
  flags.ldtkOptions = {
      sub.add_option("--intgrid-value", flags.intGridValues,
                     "LDtk: an IntGrid value that is a wall, by number or identifier (repeat the flag for several); "
                     "default: the values named collision, wall, walls or solid, else every value > 0")
          ->allow_extra_args(false),
      sub.add_option("--ldtk-level", flags.ldtkLevel,
                     "LDtk: the level to read, by identifier or iid (default: the project's only level)"),
  };
}

Status applyImportFlags(const ImportFlags& flags, const std::string& mapPath, tools::ImportOptions& options) {
  const std::string extension = tools::detail::lowerExtension(mapPath);
  const bool tiled = isTiled(extension), ldtk = extension == ".ldtk";
  const bool layerGiven = flags.collisionLayerOption != nullptr && flags.collisionLayerOption->count() > 0;
  if (layerGiven && !tiled && !ldtk)
    return Error{"--collision-layer applies to Tiled maps (.tmj, .json, .tmx) and LDtk projects (.ldtk) only; '" +
                 mapPath + "' is neither (leave the flag out)"};
  if (const CLI::Option* given = firstGiven(flags.tiledOptions); given != nullptr && !tiled)
    return Error{given->get_name() + " applies to Tiled maps (.tmj, .json, .tmx) only; '" + mapPath +
                 "' is not one (leave the flag out" + (ldtk ? "; LDtk collision comes from IntGrid values)" : ")")};
  if (const CLI::Option* given = firstGiven(flags.ldtkOptions); given != nullptr && !ldtk)
    return Error{given->get_name() + " applies to LDtk projects (.ldtk) only; '" + mapPath +
                 "' is not one (leave the flag out)"};
  if (layerGiven && flags.collisionLayer.empty())
    return Error{"--collision-layer '' is not valid; expected the name of a tile, object or IntGrid layer"};
  for (const std::string& filter : flags.collisionObjects)
    if (filter.empty()) return Error{"--collision-objects '' is not valid; expected an object name or class"};
  for (const std::string& value : flags.intGridValues)
    if (value.empty()) return Error{"--intgrid-value '' is not valid; expected a value's number or identifier"};
  for (const CLI::Option* option : flags.ldtkOptions)
    if (option->get_name() == "--ldtk-level" && option->count() > 0 && flags.ldtkLevel.empty())
      return Error{"--ldtk-level '' is not valid; expected a level's identifier or iid"};
  if (flags.coverage == "any") {
    options.tiledCoverage = tools::TiledCoverage::Any;
  } else if (flags.coverage == "half") {
    options.tiledCoverage = tools::TiledCoverage::Half;
  } else {
    return Error{"--coverage '" + flags.coverage + "' is not valid; expected any or half"};
  }
  options.tiledCollisionLayer = flags.collisionLayer;
  options.tiledCollisionObjects = flags.collisionObjects;
  options.ldtkIntGridValues = flags.intGridValues;
  options.ldtkLevel = flags.ldtkLevel;
  return Status::success();
}

}  // namespace sgrl::cli
