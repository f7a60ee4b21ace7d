#pragma once
// The map argument every map-reading subcommand shares: the positional <map> file,
// --downsample, --robot-radius and --safety, validated the same way everywhere,
// and imported through sgrl::tools::importMap; or a baked level (.nav), loaded through
// the runtime's NavAsset loader, whose grid, distance map, alert settings and graph are
// then used as baked (nothing is rebuilt).

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "import/import_map.h"
#include "import_flags.h"
#include "sgrl/alert_areas.h"
#include "sgrl/distance_map.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// Option storage; keep it alive (e.g. in a shared_ptr) while the command runs.
struct MapSourceOptions {
  std::string path;
  int downsample = 1;
  std::string downsamplePolicy = "any";
  double robotRadius = AlertSettings{}.robotRadius;
  double safetyDistance = AlertSettings{}.safetyDistance;
  std::string clearance = "centres";  ///< --clearance (clearance_option.h)
  std::string agent = "auto";         ///< --agent-size: the default radius and safety (import/agent_defaults.h)
  ImportFlags import;                 ///< --collision-layer, --collision-objects, --coverage
  /// The options that a .nav fixes at bake time (set by addMapSourceOptions; an error
  /// names any of them given with a .nav).
  CLI::Option* downsampleOption = nullptr;
  CLI::Option* downsamplePolicyOption = nullptr;
  CLI::Option* robotRadiusOption = nullptr;
  CLI::Option* safetyOption = nullptr;
  CLI::Option* clearanceOption = nullptr;
  CLI::Option* agentOption = nullptr;
};

/// Adds <map> (a map file or a .nav), --downsample, --downsample-policy, --robot-radius, --safety, --agent-size and
/// the map-reading flags of import_flags.h to `sub`.
void addMapSourceOptions(CLI::App& sub, MapSourceOptions& options);

/// A loaded map and the alert settings the options asked for.
struct MapSource {
  tools::ImportedMap map;  ///< for a .nav: its grid, format "nav"
  AlertSettings alert;
  std::string robotRadiusFrom, safetyDistanceFrom;  ///< "given", "tile" or "paper" ("baked" for a .nav)
  std::shared_ptr<const NavAsset> asset;            ///< the baked level, or null for a map file
};

/// True when path names a baked level (extension .nav, any case).
bool isNavAssetPath(const std::string& path);

/// Checks the option values, then imports the map. Every error is one line that
/// names the option or file at fault and the fix (hand it to badInput).
Result<MapSource> loadMapSource(const MapSourceOptions& options);

/// The distance map of a map file's grid; the error (grid over DistanceMap::kMaxSide cells
/// a side) names the file and --downsample, for badInput.
Result<DistanceMap> buildDistanceMap(const MapSource& source);

}  // namespace sgrl::cli
