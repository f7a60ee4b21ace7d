#include "bake/bake.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "bake/bundled_policies.h"
#include "bake/sha256.h"
#include "import/import_text.h"
#include "train/policy_json.h"

namespace sgrl::tools {
namespace {

using detail::formatNumber;

const char* downsamplePolicyName(DownsamplePolicy policy) {
  switch (policy) {
    case DownsamplePolicy::AnyBlocked: return "any";
    case DownsamplePolicy::Majority: return "majority";
    case DownsamplePolicy::AllBlocked: return "all";
  }
  return "any";
}

Status checkPolicyKind(const NavPolicy& policy, MdpKind expected, const std::string& source) {
  if (policy.policy.mdp() != expected)
    return Error{"policy file '" + source + "' holds an " + mdpKindName(policy.policy.mdp()) + " policy where an " +
                 mdpKindName(expected) + " policy is expected; --policies takes the SA file first, then the OA file"};
  return Status::success();
}

// Picks the down-sampling factor: --cell-size must be a whole multiple of the map's cell.
Result<int> downsampleFactor(const BakeOptions& options, double mapCellSize) {
  if (options.cellSize == 0.0) return options.downsample;
  const double ratio = options.cellSize / mapCellSize;
  const double whole = std::round(ratio);
  if (whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * ratio && whole <= 1e6) return static_cast<int>(whole);
  const double below = std::max(1.0, std::floor(ratio)), above = std::max(1.0, std::ceil(ratio));
  std::string nearest = formatNumber(below * mapCellSize);
  if (above != below) nearest += " or " + formatNumber(above * mapCellSize);
  return Error{"--cell-size " + formatNumber(options.cellSize) + " is not a whole multiple of the map's cell size " +
               formatNumber(mapCellSize) + " (world units); the nearest are " + nearest};
}

std::string jsonText(const nlohmann::json& value) { return value.dump(); }

}  // namespace

NavPolicy toNavPolicy(const PolicyFile& file) {
  NavPolicy policy;
  policy.policy = file.policy;
  // The training object in the policy file's own order, each value as JSON text.
  const nlohmann::ordered_json document = policyToJson(file.policy, file.training ? &*file.training : nullptr);
  if (const auto training = document.find("training"); training != document.end())
    for (const auto& [key, value] : training->items()) policy.training.push_back({key, value.dump()});
  return policy;
}

Result<NavPolicy> loadNavPolicy(const std::string& path, MdpKind expected) {
  Result<PolicyFile> file = readPolicyJson(path);
  if (!file) return file.error();
  NavPolicy policy = toNavPolicy(*file);
  if (Status kind = checkPolicyKind(policy, expected, path); !kind) return kind.error();
  return policy;
}

Result<NavPolicy> bundledNavPolicy(MdpKind mdp) {
  Result<PolicyFile> file = parsePolicyJson(bundledPolicyJson(mdp), std::string("bundled ") + bundledPolicyName(mdp));
  if (!file) return file.error();
  return toNavPolicy(*file);
}

Result<BakeOutput> bakeLevel(const BakeOptions& options, const BakeProgress& progress) {
  using Clock = std::chrono::steady_clock;
  BakeOutput output;
  std::string stage;
  Clock::time_point stageStart;
  const auto beginStage = [&](const std::string& name) {
    const Clock::time_point now = Clock::now();
    if (!stage.empty())
      output.stages.push_back({stage, std::chrono::duration<double, std::milli>(now - stageStart).count()});
    stage = name;
    stageStart = now;
    if (progress && !name.empty()) progress(name);
  };

  if (options.downsample < 1)
    return Error{"--downsample " + std::to_string(options.downsample) + " is not valid; expected an integer >= 1"};
  if (!std::isfinite(options.cellSize) || options.cellSize < 0.0)
    return Error{"--cell-size " + formatNumber(options.cellSize) +
                 " is not valid; expected a size > 0 in the map's world units"};
  if (options.cellSize > 0.0 && options.downsample != 1)
    return Error{"--cell-size and --downsample both set the cell size; give only one"};
  if (options.robotRadius && (!std::isfinite(*options.robotRadius) || *options.robotRadius <= 0.0))
    return Error{"--robot-radius " + formatNumber(*options.robotRadius) +
                 " is not valid; expected a radius > 0 in world units"};
  if (options.safetyDistance && (!std::isfinite(*options.safetyDistance) || *options.safetyDistance < 0.0))
    return Error{"--safety " + formatNumber(*options.safetyDistance) +
                 " is not valid; expected a distance >= 0 in world units"};
  std::error_code ec;
  if (!std::filesystem::exists(options.mapPath, ec))
    return Error{"map file '" + options.mapPath + "' does not exist (check the path)"};
  if (std::filesystem::is_directory(options.mapPath, ec))
    return Error{"map file '" + options.mapPath + "' is a folder; expected a map file"};

  // Policies first: a typo in --policies should not wait for a long graph build.
  NavAssetInput input;
  const auto loadPolicy = [&](const std::string& path, MdpKind mdp) -> Result<NavPolicy> {
    return path.empty() ? bundledNavPolicy(mdp) : loadNavPolicy(path, mdp);
  };
  Result<NavPolicy> sa = loadPolicy(options.saPolicyPath, MdpKind::SubgoalApproaching);
  if (!sa) return sa.error();
  Result<NavPolicy> oa = options.oaPolicy ? Result<NavPolicy>(*options.oaPolicy)
                                          : loadPolicy(options.oaPolicyPath, MdpKind::ObstacleAvoiding);
  if (!oa) return oa.error();

  beginStage("import");
  Result<std::string> sourceHash = sha256OfFile(options.mapPath);
  if (!sourceHash) return sourceHash.error();
  ImportOptions importOptions = options.import;
  importOptions.downsampleFactor = 1;
  Result<ImportedMap> imported = importMap(options.mapPath, importOptions);
  if (!imported) return imported.error();
  Grid grid = std::move(imported->grid);
  if (grid.width() <= 0 || grid.height() <= 0) return Error{"map file '" + options.mapPath + "' has no cells"};
  const double mapCellSize = grid.cellSize();
  const Vec2 mapOrigin = grid.origin();
  Result<int> factor = downsampleFactor(options, mapCellSize);
  if (!factor) return factor.error();
  if (*factor > 1) grid = downsample(grid, *factor, options.downsamplePolicy);
  if (grid.width() > DistanceMap::kMaxSide || grid.height() > DistanceMap::kMaxSide)
    return Error{"map '" + options.mapPath + "' is " + std::to_string(grid.width()) + " x " +
                 std::to_string(grid.height()) + " cells, over the " + std::to_string(DistanceMap::kMaxSide) +
                 " cells a side a level may have; use --downsample or --cell-size"};
  if (grid.blockedCount() == grid.cellCount())
    return Error{"every cell of '" + options.mapPath + "' is blocked after import (" + imported->format +
                 "); for a Tiled map name the layer that holds the walls with --collision-layer (the automatic rule "
                 "is in docs/importing-maps.md), for an image check its threshold"};
  // One tile (a source cell) in world units of the level, for the tile-sized agent.
  const double tileSize = options.units == BakeUnits::Cells ? 1.0 / *factor : mapCellSize;
  if (options.units == BakeUnits::Cells) {
    grid.setCellSize(1.0);
    grid.setOrigin({0.0, 0.0});
  }
  output.sourceFormat = imported->format;
  const AgentDefaults agent =
      agentDefaults(options.agentSizing, imported->format, imported->declaredAgentSize, tileSize);
  const double robotRadius = options.robotRadius.value_or(agent.robotRadius);
  const double safetyDistance = options.safetyDistance.value_or(agent.safetyDistance);
  output.robotRadiusFrom = options.robotRadius ? "given" : agentSizingName(agent.rule);
  output.safetyDistanceFrom = options.safetyDistance ? "given" : agentSizingName(agent.rule);
  output.agentSizeReason = agent.reason;

  input.grid = std::move(grid);
  input.alert = {robotRadius, safetyDistance, options.clearance};
  input.graphKind = options.graph;
  input.hierarchy = options.hierarchy;
  input.sa = std::move(*sa);
  input.oa = std::move(*oa);
  const std::string sourceName = std::filesystem::path(options.mapPath).filename().string();
  const auto policySource = [&](const std::string& path, MdpKind mdp) {
    return path.empty() ? std::string("bundled ") + bundledPolicyName(mdp)
                        : std::filesystem::path(path).filename().string();
  };
  // No time stamps and no absolute paths: the same inputs give the same bytes anywhere.
  input.bakeInfo = {
      {"tool", jsonText("sgrl bake")},
      {"tool_version", jsonText(kToolVersion)},
      {"source_name", jsonText(sourceName)},
      {"source_sha256", jsonText(*sourceHash)},
      {"source_format", jsonText(imported->format)},
      {"source_cell_size", jsonText(mapCellSize)},
      {"source_origin", jsonText(nlohmann::json::array({mapOrigin.x, mapOrigin.y}))},
      {"downsample", jsonText(*factor)},
      {"downsample_policy", jsonText(downsamplePolicyName(options.downsamplePolicy))},
      {"units", jsonText(options.units == BakeUnits::Cells ? "cells" : "map")},
      {"robot_radius", jsonText(robotRadius)},
      {"safety_distance", jsonText(safetyDistance)},
      {"clearance", jsonText(clearanceRuleName(options.clearance))},
      {"graph", jsonText(navGraphKindName(options.graph))},
      {"distance_table_byte_limit", jsonText(options.hierarchy.distanceTableByteLimit)},
      {"sa_policy", jsonText(policySource(options.saPolicyPath, MdpKind::SubgoalApproaching))},
      {"oa_policy", jsonText(options.oaPolicy ? options.oaPolicyName
                                              : policySource(options.oaPolicyPath, MdpKind::ObstacleAvoiding))},
  };
  input.bakeInfo.insert(input.bakeInfo.end(), options.extraBakeInfo.begin(), options.extraBakeInfo.end());

  // Assets baked with the paper's agent keep the fields they always had (and so their bytes);
  // the tile-sized default is recorded, so that `sgrl inspect` can say it applied.
  if (agent.rule == AgentSizing::Tile && (!options.robotRadius || !options.safetyDistance))
    input.bakeInfo.push_back({"agent_defaults", jsonText("tile")});

  Result<NavAsset> built = NavAsset::build(std::move(input), [&](NavBuildStage buildStage) {
    if (buildStage != NavBuildStage::Done) beginStage(navBuildStageName(buildStage));
  });
  if (!built) {
    beginStage("");
    const std::string from = "radius " + output.robotRadiusFrom + ", safety " + output.safetyDistanceFrom;
    const std::string hint = agent.rule == AgentSizing::Paper && (!options.robotRadius || !options.safetyDistance)
                                 ? "; the paper's agent (0.3 + 0.9) closes one-tile doors, --agent-size tile sizes it "
                                   "for tiles"
                                 : "";
    return Error{"cannot bake '" + options.mapPath + "': " + built.message() + " (" + from + hint +
                 "; sgrl bake options: --robot-radius, --safety, --agent-size, --cell-size, --downsample)"};
  }
  beginStage("write");
  output.bytes = built->serialize();
  // Loaded back through the runtime loader, so the bake fails rather than a game.
  Result<NavAsset> loaded = NavAsset::load(output.bytes.data(), output.bytes.size(), sourceName + " (baked)");
  if (!loaded) return Error{"internal: the baked asset does not load back: " + loaded.message()};
  output.asset = std::move(*loaded);
  beginStage("");
  return output;
}

}  // namespace sgrl::tools
