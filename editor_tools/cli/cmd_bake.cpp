// `sgrl bake <map> -o level.nav [...]`: the offline part of SG-RL (paper 3.2, Fig. 2):
// import a map, build its distance map, alert areas and subgoal graph, add the policies,
// and write everything as one .nav asset that the runtime loads in milliseconds.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bake/bake.h"
#include "clearance_option.h"
#include "command.h"
#include "import_flags.h"
#include "level_policies.h"
#include "render/atomic_file.h"
#include "report_text.h"
#include "train/terminal_progress.h"

namespace sgrl::cli {
namespace {

struct BakeCommandOptions {
  tools::BakeOptions bake;
  std::string output;
  std::string downsamplePolicy = "any";
  std::string units = "map";
  std::string clearance = "centres";
  std::string graph = "hierarchy";
  std::string policies;
  double tableLimitMiB = static_cast<double>(SubgoalHierarchySettings{}.distanceTableByteLimit) / (1 << 20);
  ImportFlags import;  ///< --collision-layer, --collision-objects, --coverage, --intgrid-value, --ldtk-level
  double robotRadius = tools::kPaperRobotRadius, safetyDistance = tools::kPaperSafetyDistance;
  CLI::Option* robotRadiusOption = nullptr;
  CLI::Option* safetyOption = nullptr;
  std::string agent = "auto";
  bool json = false;
  bool quiet = false;
  bool trainPolicies = false;
  std::string trainAgent = "tight";
  LevelTrainingSettings training;  ///< --seeds, --train-samples, --train-routes, --train-obstacles
};

Result<DownsamplePolicy> parseDownsamplePolicy(const std::string& name) {
  if (name == "any") return DownsamplePolicy::AnyBlocked;
  if (name == "majority") return DownsamplePolicy::Majority;
  if (name == "all") return DownsamplePolicy::AllBlocked;
  return Error{"--downsample-policy '" + name + "' is not valid; expected any, majority or all"};
}

Result<NavGraphKind> parseGraph(const std::string& name) {
  for (NavGraphKind kind : {NavGraphKind::Simple, NavGraphKind::TwoLevel, NavGraphKind::Hierarchy})
    if (name == navGraphKindName(kind)) return kind;
  return Error{"--graph '" + name + "' is not valid; expected simple, two-level or hierarchy"};
}

Status parsePolicies(const std::string& text, tools::BakeOptions& bake) {
  if (text.empty()) return Status::success();
  const auto comma = text.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == text.size() ||
      text.find(',', comma + 1) != std::string::npos)
    return Error{"--policies '" + text + "' is not valid; expected two policy files SA,OA such as sa.json,oa.json"};
  bake.saPolicyPath = text.substr(0, comma);
  bake.oaPolicyPath = text.substr(comma + 1);
  return Status::success();
}

int run(BakeCommandOptions& options) {
  tools::BakeOptions& bake = options.bake;
  Result<DownsamplePolicy> policy = parseDownsamplePolicy(options.downsamplePolicy);
  if (!policy) return badInput(policy.message());
  bake.downsamplePolicy = *policy;
  if (options.units != "map" && options.units != "cells")
    return badInput("--units '" + options.units + "' is not valid; expected map (the map's own units) or cells");
  bake.units = options.units == "cells" ? tools::BakeUnits::Cells : tools::BakeUnits::Map;
  const std::optional<ClearanceRule> clearance = parseClearanceRule(options.clearance);
  if (!clearance) return badInput(badClearanceMessage(options.clearance));
  bake.clearance = *clearance;
  Result<NavGraphKind> graph = parseGraph(options.graph);
  if (!graph) return badInput(graph.message());
  bake.graph = *graph;
  if (!(options.tableLimitMiB >= 0.0 && options.tableLimitMiB <= 1 << 20))
    return badInput("--table-limit is not valid; expected 0..1048576 MiB");
  bake.hierarchy.distanceTableByteLimit = static_cast<std::size_t>(options.tableLimitMiB * (1 << 20));
  if (Status parsed = parsePolicies(options.policies, bake); !parsed) return badInput(parsed.message());
  const std::optional<tools::AgentSizing> agent = tools::parseAgentSizing(options.agent);
  if (!agent)
    return badInput("--agent-size '" + options.agent +
                    "' is not valid; expected auto (by kind of map), tile (sized for tiles) or paper (0.3 + 0.9)");
  bake.agentSizing = *agent;
  if (options.robotRadiusOption->count() > 0) bake.robotRadius = options.robotRadius;
  if (options.safetyOption->count() > 0) bake.safetyDistance = options.safetyDistance;
  if (Status flags = applyImportFlags(options.import, bake.mapPath, bake.import); !flags)
    return badInput(flags.message());
  if (options.output.empty()) return badInput("no output file given; pass -o level.nav");
  if (options.trainAgent != "tight" && options.trainAgent != "paper")
    return badInput("--train-agent '" + options.trainAgent + "' is not valid; expected tight or paper");
  options.training.tightAgent = options.trainAgent == "tight";
  if (Status s = options.training.validate(); !s) return badInput(s.message());
  std::error_code ec;
  if (std::filesystem::exists(options.output, ec) && std::filesystem::equivalent(options.output, bake.mapPath, ec))
    return badInput("-o '" + options.output + "' is the map file itself; write the level to another file");

  tools::TerminalProgress progress(options.quiet);
  int stageNumber = 0;
  Result<tools::BakeOutput> baked = tools::bakeLevel(bake, [&](const std::string& stage) {
    progress.update("bake: [" + std::to_string(++stageNumber) + "/5] " + stage + " ...");
  });
  if (!baked) {
    progress.finish();
    return badInput(baked.message());
  }
  std::optional<LevelPolicyChoice> trained;
  if (options.trainPolicies) {
    Result<LevelPolicyChoice> choice = chooseLevelPolicy(bake, baked->asset, options.training, progress);
    if (!choice) {
      progress.finish();
      return badInput(choice.message());
    }
    // Candidate 0 is the policy the bake already holds: then only the record is added.
    if (choice->chosen > 0) {
      bake.oaPolicy = choice->oa;
      bake.oaPolicyName = "trained on the level (" + choice->candidates[choice->chosen].source + ")";
    }
    bake.extraBakeInfo.push_back({"policy_training", choice->record});
    trained = std::move(*choice);
    progress.update("bake: writing the level with the chosen OA policy ...");
    baked = tools::bakeLevel(bake);
    if (!baked) {
      progress.finish();
      return badInput(baked.message());
    }
  }
  const std::string bytes(reinterpret_cast<const char*>(baked->bytes.data()), baked->bytes.size());
  if (Status written = tools::writeFileAtomically(options.output, bytes); !written) {
    progress.finish();
    return badInput(written.message());
  }
  progress.update("bake: done");
  progress.finish();

  const NavAsset& asset = baked->asset;
  const Grid& grid = asset.grid();
  if (options.json) {
    nlohmann::ordered_json report;
    report["output"] = options.output;
    report["source"] = bake.mapPath;
    report["source_format"] = baked->sourceFormat;
    report["bytes"] = baked->bytes.size();
    report["width"] = grid.width();
    report["height"] = grid.height();
    report["cell_size"] = grid.cellSize();
    report["origin"] = {grid.origin().x, grid.origin().y};
    report["graph"] = asset.graphDescription();
    report["subgoals"] = asset.subgoalCount();
    report["edges"] = asset.edgeCount();
    report["alert"] = {{"robot_radius", asset.alert().robotRadius},
                       {"safety_distance", asset.alert().safetyDistance},
                       {"agent_size", options.agent},
                       {"agent_size_reason", baked->agentSizeReason},
                       {"robot_radius_from", baked->robotRadiusFrom},
                       {"safety_distance_from", baked->safetyDistanceFrom},
                       {"clearance", clearanceRuleName(asset.alert().clearance)},
                       {"alert_cells", alertCellCount(asset.distanceMap(), asset.alert())}};
    nlohmann::ordered_json stages = nlohmann::ordered_json::object();
    for (const auto& stage : baked->stages) stages[stage.stage] = stage.milliseconds;
    report["stages_ms"] = stages;
    nlohmann::ordered_json sections = nlohmann::ordered_json::array();
    for (const NavSectionInfo& section : asset.sections())
      sections.push_back({{"type", section.type}, {"size", section.size}, {"crc32", section.crc32}});
    report["sections"] = sections;
    if (trained) report["policy_training"] = nlohmann::ordered_json::parse(trained->record);
    std::printf("%s\n", report.dump(2).c_str());
    return kExitOk;
  }
  std::printf("baked:     %s (%zu bytes) from %s (%s)\n", options.output.c_str(), baked->bytes.size(),
              bake.mapPath.c_str(), baked->sourceFormat.c_str());
  std::printf("grid:      %d x %d cells, cell size %g, origin (%g, %g)\n", grid.width(), grid.height(), grid.cellSize(),
              grid.origin().x, grid.origin().y);
  std::printf("alert:     radius %g (%s) + safety %g (%s)%s, %zu alert cells; default agent by %s\n",
              asset.alert().robotRadius, baked->robotRadiusFrom.c_str(), asset.alert().safetyDistance,
              baked->safetyDistanceFrom.c_str(),
              asset.alert().clearance == ClearanceRule::CellFaces ? " (to cell faces)" : "",
              alertCellCount(asset.distanceMap(), asset.alert()), baked->agentSizeReason.c_str());
  std::printf("graph:     %s, %zu subgoals, %zu edges\n", asset.graphDescription().c_str(), asset.subgoalCount(),
              asset.edgeCount());
  std::printf("sections: ");
  for (const NavSectionInfo& section : asset.sections())
    std::printf(" %s %llu B (%s)", section.type.c_str(), static_cast<unsigned long long>(section.size),
                hex32(section.crc32).c_str());
  std::printf("\nstages:   ");
  for (const auto& stage : baked->stages) std::printf(" %s %.1f ms", stage.stage.c_str(), stage.milliseconds);
  std::printf("\n");
  if (trained) {
    std::printf("policies:  OA candidates (arrived of %d routes, blocked moves, mean switching):",
                options.training.routes);
    for (std::size_t i = 0; i < trained->candidates.size(); ++i) {
      const PolicyCandidate& c = trained->candidates[i];
      std::printf("%s %s %zu, %zu, %.3f", i == 0 ? "" : ";", c.source.c_str(), c.arrived, c.blockedMoves,
                  c.meanSwitching);
    }
    std::printf("\n           chosen: %s\n", trained->candidates[trained->chosen].source.c_str());
  }
  return kExitOk;
}

const CommandRegistration registration{
    "bake", "Bake a map into a .nav level asset (grid, distance map, alert areas, subgoal graph, policies)",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<BakeCommandOptions>();
      tools::BakeOptions& bake = options->bake;
      sub.add_option("map", bake.mapPath,
                     "Map file: MovingAI .map, image .png/.pgm/.bmp, ROS .yaml/.yml, Tiled .tmj/.json/.tmx, LDtk .ldtk")
          ->required();
      sub.add_option("-o,--output", options->output, "The .nav file to write (replaced atomically)")->required();
      sub.add_option("--cell-size", bake.cellSize,
                     "Cell size after down-sampling, in the map's world units; a whole multiple of the map's cell "
                     "size (0 keeps it)")
          ->capture_default_str();
      sub.add_option("--downsample", bake.downsample, "Merge N x N cells into one (integer >= 1)")
          ->capture_default_str();
      sub.add_option("--downsample-policy", options->downsamplePolicy,
                     "When a merged cell is blocked: any (conservative), majority or all")
          ->capture_default_str();
      sub.add_option("--units", options->units,
                     "World units of the level: map (the map's own: metres for ROS maps, cells otherwise) or cells "
                     "(one cell is one unit, origin 0, as the paper's building maps)")
          ->capture_default_str();
      options->robotRadiusOption =
          sub.add_option("--robot-radius", options->robotRadius,
                         "Robot radius in world units of the level (> 0); default from --agent-size");
      options->safetyOption =
          sub.add_option("--safety", options->safetyDistance,
                         "Safety distance in world units (>= 0); cells closer than radius + safety are alert cells; "
                         "default from --agent-size");
      sub.add_option("--agent-size", options->agent,
                     "Default agent size when --robot-radius / --safety are not given: auto (LDtk projects: tile; "
                     "other maps: paper), tile (radius 1/3 and safety 1/10 of a tile, so one-tile doors stay open) "
                     "or paper (radius 0.3, safety 0.9 world units, the paper's robot)")
          ->capture_default_str();
      sub.add_option("--clearance", options->clearance, kClearanceHelp)->capture_default_str();
      sub.add_option("--graph", options->graph,
                     "Graph: simple (the paper's SSG), two-level, or hierarchy (fastest queries; a distance table "
                     "or contraction where it pays)")
          ->capture_default_str();
      sub.add_option("--table-limit", options->tableLimitMiB,
                     "Hierarchy: largest distance table in MiB (10 bytes per pair of global subgoals)")
          ->capture_default_str();
      addImportFlags(sub, options->import);
      sub.add_option("--policies", options->policies,
                     "SA and OA policy files SA,OA (sgrl train); default: the bundled samples/policies");
      sub.add_flag("--train-policies", options->trainPolicies,
                   "Train OA policies on this level at --robot-radius (seeds 1..--seeds), drive each on seeded "
                   "routes of the level with boxes dropped on the plans, and keep the best (the bake's own OA "
                   "policy competes too); the asset records how it was chosen");
      sub.add_option("--seeds", options->training.seeds, "--train-policies: trainings, 1 to 64")->capture_default_str();
      sub.add_option("--train-samples", options->training.samples, "--train-policies: samples per training")
          ->capture_default_str();
      sub.add_option("--train-routes", options->training.routes, "--train-policies: evaluation routes per policy")
          ->capture_default_str();
      sub.add_option("--train-obstacles", options->training.obstacles,
                     "--train-policies: boxes (one agent diameter square) dropped on each evaluation route")
          ->capture_default_str();
      sub.add_option("--train-agent", options->trainAgent,
                     "--train-policies: the agent that drives the evaluation routes: tight (tightSpacesAgentDef()) "
                     "or paper")
          ->capture_default_str();
      sub.add_flag("--json", options->json, "Print a JSON report: stage times, sizes, sections");
      sub.add_flag("--quiet", options->quiet, "No progress lines on the terminal");
      sub.footer(
          "The same inputs give the same bytes: the asset holds no time stamp and no absolute path. "
          "Check a level with `sgrl inspect level.nav` and look at it with `sgrl render level.nav`.\n"
          "Example: sgrl bake samples/office/office.tmj -o office.nav --robot-radius 0.3 --safety 0.2");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
