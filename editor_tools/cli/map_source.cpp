#include "map_source.h"
#include "clearance_option.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "import/agent_defaults.h"
#include "import/import_text.h"

namespace sgrl::cli {
namespace {

using tools::detail::formatNumber;

Result<tools::DownsamplePolicy> parsePolicy(const std::string& name) {
  if (name == "any") return tools::DownsamplePolicy::AnyBlocked;
  if (name == "majority") return tools::DownsamplePolicy::Majority;
  if (name == "all") return tools::DownsamplePolicy::AllBlocked;
  return Error{"--downsample-policy '" + name + "' is not valid; expected any, majority or all"};
}

}  // namespace

bool isNavAssetPath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".nav";
}

void addMapSourceOptions(CLI::App& sub, MapSourceOptions& options) {
  sub.add_option("map", options.path,
                 "Map file: MovingAI .map, image .png/.pgm/.bmp, ROS .yaml/.yml, Tiled .tmj/.json/.tmx, LDtk .ldtk, "
                 "or a baked level .nav (sgrl bake)")
      ->required();
  options.downsampleOption = sub.add_option("--downsample", options.downsample,
                                            "Merge N x N cells into one (integer >= 1; 1 keeps the map's cells)")
                                 ->capture_default_str();
  options.downsamplePolicyOption = sub.add_option("--downsample-policy", options.downsamplePolicy,
                                                  "When a merged cell is blocked: any (conservative), majority or all")
                                       ->capture_default_str();
  options.robotRadiusOption =
      sub.add_option("--robot-radius", options.robotRadius,
                     "Robot radius in world units (> 0) for alert areas; default from --agent-size")
          ->capture_default_str();
  options.safetyOption = sub.add_option("--safety", options.safetyDistance,
                                        "Safety distance in world units (>= 0); alert cells are closer than radius + "
                                        "safety; default from --agent-size")
                             ->capture_default_str();
  options.clearanceOption = sub.add_option("--clearance", options.clearance, kClearanceHelp)->capture_default_str();
  options.agentOption = sub.add_option("--agent-size", options.agent,
                                       "Default --robot-radius / --safety: auto (LDtk projects: tile; other maps: "
                                       "paper), tile (1/3 and 1/10 of a tile) or paper (0.3 and 0.9 world units)")
                            ->capture_default_str();
  addImportFlags(sub, options.import);
}

namespace {

Result<MapSource> loadNavSource(const MapSourceOptions& options) {
  std::vector<const CLI::Option*> fixedAtBake = {options.downsampleOption,  options.downsamplePolicyOption,
                                                 options.robotRadiusOption, options.safetyOption,
                                                 options.clearanceOption,   options.agentOption};
  const std::vector<const CLI::Option*> importOptions = options.import.all();
  fixedAtBake.insert(fixedAtBake.end(), importOptions.begin(), importOptions.end());
  for (const CLI::Option* fixed : fixedAtBake)
    if (fixed != nullptr && fixed->count() > 0)
      return Error{fixed->get_name() + " does not apply to the baked level '" + options.path +
                   "' (its cells and alert areas were fixed by sgrl bake); bake it again to change them"};
  Result<NavAsset> asset = NavAsset::loadFile(options.path);
  if (!asset) return asset.error();
  MapSource source;
  source.map.grid = asset->grid();
  source.map.sourcePath = options.path;
  source.map.format = "nav";
  source.alert = asset->alert();
  source.robotRadiusFrom = source.safetyDistanceFrom = "baked";
  source.asset = std::make_shared<const NavAsset>(std::move(*asset));
  return source;
}

}  // namespace

Result<MapSource> loadMapSource(const MapSourceOptions& options) {
  if (isNavAssetPath(options.path)) return loadNavSource(options);
  if (options.downsample < 1)
    return Error{"--downsample " + std::to_string(options.downsample) + " is not valid; expected an integer >= 1"};
  Result<tools::DownsamplePolicy> policy = parsePolicy(options.downsamplePolicy);
  if (!policy) return policy.error();
  if (!std::isfinite(options.robotRadius) || options.robotRadius <= 0.0)
    return Error{"--robot-radius " + formatNumber(options.robotRadius) +
                 " is not valid; expected a distance > 0 in world units"};
  if (!std::isfinite(options.safetyDistance) || options.safetyDistance < 0.0)
    return Error{"--safety " + formatNumber(options.safetyDistance) +
                 " is not valid; expected a distance >= 0 in world units"};
  const std::optional<ClearanceRule> clearance = parseClearanceRule(options.clearance);
  if (!clearance) return Error{badClearanceMessage(options.clearance)};
  const std::optional<tools::AgentSizing> agent = tools::parseAgentSizing(options.agent);
  if (!agent)
    return Error{"--agent-size '" + options.agent +
                 "' is not valid; expected auto (by kind of map), tile (sized for tiles) or paper (0.3 + 0.9)"};
  std::error_code ec;
  if (!std::filesystem::exists(options.path, ec))
    return Error{"map file '" + options.path + "' does not exist (check the path)"};
  if (std::filesystem::is_directory(options.path, ec))
    return Error{"map file '" + options.path + "' is a folder; expected a map file"};

  tools::ImportOptions importOptions;
  if (Status flags = applyImportFlags(options.import, options.path, importOptions); !flags) return flags.error();
  importOptions.downsampleFactor = options.downsample;
  importOptions.downsamplePolicy = *policy;
  Result<tools::ImportedMap> imported = tools::importMap(options.path, importOptions);
  if (!imported) return imported.error();
  if (imported->grid.width() <= 0 || imported->grid.height() <= 0)
    return Error{"map file '" + options.path + "' has no cells"};
  // The tile is a source cell: the grid's cells are `downsample` tiles wide.
  const double tileSize = imported->grid.cellSize() / options.downsample;
  const tools::AgentDefaults defaults =
      tools::agentDefaults(*agent, imported->format, imported->declaredAgentSize, tileSize);
  const bool radiusGiven = options.robotRadiusOption != nullptr && options.robotRadiusOption->count() > 0;
  const bool safetyGiven = options.safetyOption != nullptr && options.safetyOption->count() > 0;
  MapSource source{std::move(*imported),
                   AlertSettings{radiusGiven ? options.robotRadius : defaults.robotRadius,
                                 safetyGiven ? options.safetyDistance : defaults.safetyDistance, *clearance},
                   radiusGiven ? "given" : tools::agentSizingName(defaults.rule),
                   safetyGiven ? "given" : tools::agentSizingName(defaults.rule), nullptr};
  return source;
}

Result<DistanceMap> buildDistanceMap(const MapSource& source) {
  Result<DistanceMap> built = DistanceMap::build(source.map.grid);
  if (!built) return Error{"map file '" + source.map.sourcePath + "': " + built.message() + "; use --downsample"};
  return built;
}

}  // namespace sgrl::cli
