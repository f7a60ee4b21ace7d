#pragma once
// Baking a level: import a map, down-sample it, build its distance map, alert areas and
// subgoal graph, add the policies and the provenance, and serialize it as a .nav asset
// (sgrl/nav_asset.h, docs/asset-format.md). `sgrl bake` is this plus option parsing and
// the atomic write; tests and benchmarks call it directly.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "import/agent_defaults.h"
#include "import/import_map.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"
#include "train/policy_json.h"

namespace sgrl::tools {

/// The version the tools write into every asset's provenance.
inline constexpr const char* kToolVersion = "0.1.0";

enum class BakeUnits {
  Map,    ///< the map's own world units: metres for ROS maps, cells for the others
  Cells,  ///< one cell (after down-sampling) is one world unit, origin at 0 (the paper's building maps)
};

struct BakeOptions {
  std::string mapPath;
  /// Cell size in the map's world units after down-sampling; 0 keeps the map's own.
  /// Must be a whole multiple of the map's cell size (then downsample must be 1).
  double cellSize = 0.0;
  int downsample = 1;  ///< merge N x N cells into one, >= 1
  DownsamplePolicy downsamplePolicy = DownsamplePolicy::AnyBlocked;
  BakeUnits units = BakeUnits::Map;
  /// Robot radius and safety distance in world units of the baked level (after --units); a value given here
  /// wins, an unset one comes from agentSizing (import/agent_defaults.h). CLI: --robot-radius, --safety.
  std::optional<double> robotRadius, safetyDistance;
  /// The default agent: Paper (0.3 and 0.9 world units, the library's default), Tile (1/3 and 1/10 of a tile)
  /// or ByMapKind (Tile for LDtk projects, Paper otherwise; `sgrl bake`'s default). CLI: --agent-size.
  AgentSizing agentSizing = AgentSizing::Paper;
  ClearanceRule clearance = ClearanceRule::CellCentres;  ///< what the alert threshold is measured to
  NavGraphKind graph = NavGraphKind::Hierarchy;
  SubgoalHierarchySettings hierarchy;
  /// Policy files; empty: the bundled samples/policies/sa.json and oa.json.
  std::string saPolicyPath, oaPolicyPath;
  /// An OA policy in memory instead of oaPolicyPath (sgrl bake --train-policies), and the
  /// name the provenance gives its source.
  std::optional<NavPolicy> oaPolicy;
  std::string oaPolicyName;
  /// Provenance entries (key, JSON text) appended after the bake's own.
  std::vector<NavTextField> extraBakeInfo;
  ImportOptions import;  ///< image threshold, Tiled collision layer and property
};

struct BakeStageTime {
  std::string stage;  ///< "import", "distance map", "alert areas", "graph", "write"
  double milliseconds = 0.0;
};

struct BakeOutput {
  NavAsset asset;                   ///< as loaded back from bytes (so it is what a game gets)
  std::vector<std::uint8_t> bytes;  ///< the .nav file
  std::vector<BakeStageTime> stages;
  std::string sourceFormat;  ///< importer name
  /// Where the radius and safety came from: "given", "tile" or "paper" (for each: given, or that default).
  std::string robotRadiusFrom, safetyDistanceFrom;
  /// Which rule chose the default agent (AgentDefaults::reason): "--agent-size", "map property
  /// sgrl_agent_size", "tilemap" or "map kind".
  std::string agentSizeReason;
};

/// Called as each stage begins, with its name.
using BakeProgress = std::function<void(const std::string& stage)>;

/// Bakes options.mapPath. Errors name the option or file and the fix, in the words of the
/// `sgrl bake` flags (--cell-size, --robot-radius, ...).
Result<BakeOutput> bakeLevel(const BakeOptions& options, const BakeProgress& progress = {});

/// A policy file's policy and its "training" object as text fields (JSON values).
Result<NavPolicy> loadNavPolicy(const std::string& path, MdpKind expected);
/// A policy file's contents as an asset's policy (the training object's fields as JSON text).
NavPolicy toNavPolicy(const PolicyFile& file);
/// The bundled policy for mdp.
Result<NavPolicy> bundledNavPolicy(MdpKind mdp);

}  // namespace sgrl::tools
