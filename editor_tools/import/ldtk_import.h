#pragma once
// LDtk projects (.ldtk, JSON): one level's IntGrid layer becomes the grid, one IntGrid
// cell = one grid cell (cell size 1, origin (0, 0)); the top row of cells becomes the top
// grid row. Read: levels at the top level or inside worlds (multi-world projects), levels
// saved in their own files (externalRelPath, a .ldtkl beside the project), IntGrid layers
// with or without auto-layer tiles (collision always comes from intGridCsv). Tiles,
// AutoLayer and Entities layers never block.
//
// Which level: options.ldtkLevel (identifier or iid), else the project's only level.
// Which layer (the first rule that applies; docs/importing-maps.md, "LDtk"):
//  1. options.tiledCollisionLayer set: the IntGrid layer with exactly that identifier.
//  2. the IntGrid layer named "collision", "collisions" or "walls" (any case).
//  3. the level's only IntGrid layer.
// Which values: options.ldtkIntGridValues (numbers or value identifiers), else the values
// named collision, wall, walls or solid (any case), else every value > 0. Nothing chosen,
// or the grid 100 % blocked or 100 % free: the import fails with one line listing the
// levels, layers and values and how to choose them.

#include <string>
#include <string_view>

#include "import/import_map.h"

namespace sgrl::tools {

/// Parses an LDtk project held in memory; `path` names it in messages and anchors
/// external level files.
Result<Grid> parseLdtk(std::string_view text, const std::string& path, const ImportOptions& options);

Result<ImportedMap> importLdtk(const std::string& path, const ImportOptions& options);

}  // namespace sgrl::tools
