#pragma once
// The Tiled collision flags every subcommand that reads a map shares:
// --collision-layer NAME, --collision-objects FILTER (repeatable) and --coverage any|half,
// turned into the Tiled fields of tools::ImportOptions (docs/importing-maps.md).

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
  /// The three options (set by addImportFlags), so a caller can tell which were given.
  std::vector<CLI::Option*> options;
};

/// Adds --collision-layer, --collision-objects and --coverage to `sub`.
void addImportFlags(CLI::App& sub, ImportFlags& flags);

/// Checks the values and fills options.tiledCollisionLayer, tiledCollisionObjects and
/// tiledCoverage. Errors (one line naming the flag and the fix): an empty name, an unknown
/// coverage, or any of the flags given for a map that is not a Tiled map.
Status applyImportFlags(const ImportFlags& flags, const std::string& mapPath, tools::ImportOptions& options);

}  // namespace sgrl::cli
