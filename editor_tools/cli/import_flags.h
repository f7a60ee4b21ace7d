#pragma once
// The map-reading flags every subcommand that reads a map shares: --collision-layer NAME
// (Tiled and LDtk), --collision-objects FILTER (repeatable) and --coverage any|half (Tiled),
// --intgrid-value V (repeatable) and --ldtk-level ID (LDtk), turned into the fields of
// tools::ImportOptions (docs/importing-maps.md).

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "import/import_map.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// Flag storage; keep it alive while the command runs.
struct ImportFlags {
  std::string collisionLayer;
  std::vector<std::string> collisionObjects;
  std::string coverage = "any";
  std::vector<std::string> intGridValues;
  std::string ldtkLevel;
  /// The options (set by addImportFlags), so a caller can tell which were given.
  CLI::Option* collisionLayerOption = nullptr;
  std::vector<CLI::Option*> tiledOptions;  ///< --collision-objects, --coverage
  std::vector<CLI::Option*> ldtkOptions;   ///< --intgrid-value, --ldtk-level
  /// Every map-reading option (nullptrs before addImportFlags).
  std::vector<const CLI::Option*> all() const {
    std::vector<const CLI::Option*> out = {collisionLayerOption};
    out.insert(out.end(), tiledOptions.begin(), tiledOptions.end());
    out.insert(out.end(), ldtkOptions.begin(), ldtkOptions.end());
    return out;
  }
};

/// Adds --collision-layer, --collision-objects, --coverage, --intgrid-value and --ldtk-level to `sub`.
void addImportFlags(CLI::App& sub, ImportFlags& flags);

/// Checks the values and fills the Tiled and LDtk fields of `options`. Errors (one line naming
/// the flag and the fix): an empty name or value, an unknown coverage, or a flag given for a
/// map of another format.
Status applyImportFlags(const ImportFlags& flags, const std::string& mapPath, tools::ImportOptions& options);

}  // namespace sgrl::cli
