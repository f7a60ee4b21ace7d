#pragma once
// Map importers: every supported file format becomes a Grid with row 0 at the bottom.
// Formats, options and the Tiled collision rule are described in docs/importing-maps.md.
// Every importer returns an Error (never throws, never crashes) whose message names
// the file, the line or field at fault, and what was expected.

#include <optional>
#include <string>
#include <vector>

#include "import/agent_defaults.h"
#include "sgrl/grid.h"
#include "sgrl/grid_downsample.h"
#include "sgrl/result.h"

namespace sgrl::tools {

/// Owned by the runtime (sgrl/grid_downsample.h); reused here.
using DownsamplePolicy = sgrl::DownsamplePolicy;

/// Tiled objects: when a shape blocks a cell it overlaps (docs/importing-maps.md, "Object layers").
enum class TiledCoverage {
  Any,   ///< any overlap with positive area (conservative: never opens a gap a wall closes)
  Half,  ///< the shape covers at least half of the cell's area
};

struct ImportOptions {
  double imageThreshold = 0.5;  ///< plain images: occupancy (1 - brightness) above this is blocked; in [0, 1]
  /// Tiled: the tile or object layer(s) with exactly this name hold the walls; LDtk: the IntGrid layer with
  /// this identifier; empty = the automatic rule (docs/importing-maps.md, "The collision rule", "LDtk").
  /// CLI: --collision-layer.
  std::string tiledCollisionLayer;
  std::string tiledCollisionProperty = "collision";  ///< Tiled: bool tile/layer property marking blocked tiles
  /// Tiled object layers: the filters that choose the walls (NAME, name:NAME, class:CLASS, prop:KEY,
  /// prop:KEY=VALUE, !FILTER; import/tiled_object_filter.h); empty = every rectangle, polygon and ellipse of the
  /// collision object layers. CLI: --collision-objects (repeatable).
  std::vector<std::string> tiledCollisionObjects;
  TiledCoverage tiledCoverage = TiledCoverage::Any;  ///< Tiled objects: coverage rule. CLI: --coverage any|half
  /// LDtk: the IntGrid values that are walls, each a number ("1") or a value's identifier ("walls"); empty =
  /// the values named collision, wall, walls or solid (any case), or else every value > 0. CLI: --intgrid-value.
  std::vector<std::string> ldtkIntGridValues;
  /// LDtk: the level to import, by identifier or iid; empty = the project's only level (several: an error
  /// listing them). CLI: --ldtk-level.
  std::string ldtkLevel;
  int downsampleFactor = 1;  ///< >= 1; coarse cell = factor x factor fine cells
  DownsamplePolicy downsamplePolicy = DownsamplePolicy::AnyBlocked;
};

struct ImportedMap {
  Grid grid;  ///< row 0 at the bottom (rows flipped from top-down formats)
  std::string sourcePath;
  std::string format;  ///< "movingai", "image", "ros", "tiled-json", "tiled-tmx", "ldtk"
  /// The agent size the map itself asks for (Tiled: the map property kAgentSizeProperty), which
  /// AgentSizing::ByMapKind follows before the rule by format; nullopt when the map says nothing.
  std::optional<AgentSizing> declaredAgentSize;
};

/// Picks the importer from the extension (case-insensitive): .map, .png/.pgm/.bmp,
/// .yaml/.yml, .tmj/.json, .tmx, .ldtk. Then down-samples if options.downsampleFactor > 1.
Result<ImportedMap> importMap(const std::string& path, const ImportOptions& options = {});

}  // namespace sgrl::tools
