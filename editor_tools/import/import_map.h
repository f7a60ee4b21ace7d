#pragma once
// Map importers: every supported file format becomes a Grid with row 0 at the bottom.
// Formats, options and the Tiled collision rule are described in docs/importing-maps.md.
// Every importer returns an Error (never throws, never crashes) whose message names
// the file, the line or field at fault, and what was expected.

#include <string>

#include "sgrl/grid.h"
#include "sgrl/grid_downsample.h"
#include "sgrl/result.h"

namespace sgrl::tools {

/// Owned by the runtime (sgrl/grid_downsample.h); reused here.
using DownsamplePolicy = sgrl::DownsamplePolicy;

struct ImportOptions {
  double imageThreshold = 0.5;      ///< plain images: occupancy (1 - brightness) above this is blocked; in [0, 1]
  std::string tiledCollisionLayer;  ///< Tiled: layer name to use; empty = auto (see docs/importing-maps.md)
  std::string tiledCollisionProperty = "collision";  ///< Tiled: bool tile/layer property marking blocked tiles
  int downsampleFactor = 1;                          ///< >= 1; coarse cell = factor x factor fine cells
  DownsamplePolicy downsamplePolicy = DownsamplePolicy::AnyBlocked;
};

struct ImportedMap {
  Grid grid;  ///< row 0 at the bottom (rows flipped from top-down formats)
  std::string sourcePath;
  std::string format;  ///< "movingai", "image", "ros", "tiled-json", "tiled-tmx"
};

/// Picks the importer from the extension (case-insensitive): .map, .png/.pgm/.bmp,
/// .yaml/.yml, .tmj/.json, .tmx. Then down-samples if options.downsampleFactor > 1.
Result<ImportedMap> importMap(const std::string& path, const ImportOptions& options = {});

}  // namespace sgrl::tools
