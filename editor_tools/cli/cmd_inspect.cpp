// `sgrl inspect level.nav [--json] [--verify]`: what a baked level holds, read through
// the runtime loader (so it rejects exactly what a game would reject).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "command.h"
#include "report_text.h"
#include "sgrl/nav_asset.h"

namespace sgrl::cli {
namespace {

struct InspectOptions {
  std::string path;
  bool json = false;
  bool verify = false;
};

nlohmann::ordered_json fieldsJson(const std::vector<NavTextField>& fields) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const NavTextField& field : fields) {
    // Values are JSON text; one that does not parse is shown as a string.
    nlohmann::ordered_json value = nlohmann::ordered_json::parse(field.value, nullptr, false);
    object[field.key] = value.is_discarded() ? nlohmann::ordered_json(field.value) : value;
  }
  return object;
}

nlohmann::ordered_json policyJson(const NavPolicy& policy) {
  const BasisSpec& spec = policy.policy.basisSpec();
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const InputNormalisation& input : spec.inputs)
    inputs.push_back({{"name", input.name}, {"scale", input.scale}, {"min", input.min}, {"max", input.max}});
  nlohmann::ordered_json extras = nlohmann::ordered_json::array();
  for (ExtraFeature extra : spec.extras) extras.push_back(extraFeatureName(extra));
  return {{"mdp", mdpKindName(policy.policy.mdp())},
          {"basis", basisKindName(spec.kind)},
          {"order", spec.order},
          {"inputs", inputs},
          {"extra_features", extras},
          {"state_features", policy.policy.stateFeatureCount()},
          {"actions", policy.policy.actionCount()},
          {"training", fieldsJson(policy.training)}};
}

std::string policyLine(const NavPolicy& policy) {
  const BasisSpec& spec = policy.policy.basisSpec();
  std::string line = std::string(mdpKindName(policy.policy.mdp())) + ": polynomial order " +
                     std::to_string(spec.order) + " on " + std::to_string(spec.inputs.size()) + " inputs, " +
                     std::to_string(policy.policy.stateFeatureCount()) + " features x " +
                     std::to_string(policy.policy.actionCount()) + " actions";
  for (const NavTextField& field : policy.training)
    if (field.key == "seed" || field.key == "samples" || field.key == "iterations" || field.key == "reward" ||
        field.key == "map" || field.key == "converged")
      line += ", " + field.key + " " + field.value;
  return line;
}

// Rebuilds the level from its own baked grid and settings and compares bytes: a check
// against an independent full build, for levels whose origin is in doubt.
Status verify(const NavAsset& asset, const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  NavAssetInput input;
  input.grid = asset.grid();
  input.alert = asset.alert();
  input.graphKind = asset.graphKind();
  const std::string limit = asset.bakeValue("distance_table_byte_limit");
  if (!limit.empty()) input.hierarchy.distanceTableByteLimit = std::stoull(limit);
  input.sa = asset.saPolicy();
  input.oa = asset.oaPolicy();
  input.bakeInfo = asset.bakeInfo();
  Result<NavAsset> rebuilt = NavAsset::build(std::move(input));
  if (!rebuilt) return Error{"verify: the level does not build again from its own grid: " + rebuilt.message()};
  const std::vector<std::uint8_t> again = rebuilt->serialize();
  if (std::string(again.begin(), again.end()) == bytes) return Status::success();
  Result<NavAsset> reloaded = NavAsset::load(again.data(), again.size(), "rebuilt");
  std::string differing;
  if (reloaded)
    for (const NavSectionInfo& section : asset.sections())
      for (const NavSectionInfo& other : reloaded->sections())
        if (other.type == section.type && (other.crc32 != section.crc32 || other.size != section.size))
          differing += (differing.empty() ? "" : ", ") + section.type;
  return Error{"verify: '" + path + "' differs from a fresh build of its own grid" +
               (differing.empty() ? std::string() : " in section(s) " + differing) +
               " (baked by another sgrl version, or edited); bake it again with sgrl bake"};
}

int run(const InspectOptions& options) {
  Result<NavAsset> loaded = NavAsset::loadFile(options.path);
  if (!loaded) return badInput(loaded.message());
  const NavAsset& asset = *loaded;
  if (options.verify)
    if (Status same = verify(asset, options.path); !same) return badInput(same.message());
  const Grid& grid = asset.grid();
  std::uint64_t fileSize = 0;
  for (const NavSectionInfo& section : asset.sections()) fileSize = std::max(fileSize, section.offset + section.size);
  const std::size_t alertCells = alertCellCount(asset.distanceMap(), asset.alert());
  const std::size_t plannable = asset.planningGrid().cellCount() - asset.planningGrid().blockedCount();
  // Recorded by sgrl bake only when the tile-sized default applied (import/agent_defaults.h).
  const bool tileSized = asset.bakeValue("agent_defaults") == "\"tile\"";

  nlohmann::ordered_json graph = {{"kind", navGraphKindName(asset.graphKind())},
                                  {"description", asset.graphDescription()},
                                  {"subgoals", asset.subgoalCount()},
                                  {"edges", asset.edgeCount()}};
  if (const TwoLevelSubgoalGraph* tl = asset.hierarchy() ? &asset.hierarchy()->twoLevel() : asset.twoLevelGraph()) {
    graph["global_subgoals"] = tl->globalSubgoalCount();
    graph["added_edges"] = tl->addedEdgeCount();
  }
  if (const SubgoalHierarchy* h = asset.hierarchy()) {
    graph["search"] = hierarchySearchName(h->search());
    graph["shortcuts"] = h->shortcutCount();
    graph["distance_table_bytes"] = h->distanceTableBytes();
  }

  if (options.json) {
    nlohmann::ordered_json report;
    report["file"] = options.path;
    report["version"] = asset.formatVersion();
    report["file_size"] = fileSize;
    report["width"] = grid.width();
    report["height"] = grid.height();
    report["cell_size"] = grid.cellSize();
    report["origin"] = {grid.origin().x, grid.origin().y};
    report["blocked_cells"] = grid.blockedCount();
    report["graph"] = navGraphKindName(asset.graphKind());
    report["graph_details"] = graph;
    report["subgoals"] = asset.subgoalCount();
    report["edges"] = asset.edgeCount();
    report["alert"] = nlohmann::ordered_json{{"robot_radius", asset.alert().robotRadius},
                                             {"safety_distance", asset.alert().safetyDistance},
                                             {"clearance", clearanceRuleName(asset.alert().clearance)},
                                             {"threshold", asset.alert().threshold()},
                                             {"alert_cells", alertCells},
                                             {"plannable_cells", plannable}};
    if (tileSized) report["alert"]["agent_defaults"] = "tile";
    nlohmann::ordered_json sections = nlohmann::ordered_json::array();
    for (const NavSectionInfo& section : asset.sections())
      sections.push_back({{"type", section.type},
                          {"offset", section.offset},
                          {"size", section.size},
                          {"crc32", section.crc32},
                          {"critical", section.critical},
                          {"known", section.known}});
    report["sections"] = sections;
    report["policies"] = {{"sa", policyJson(asset.saPolicy())}, {"oa", policyJson(asset.oaPolicy())}};
    report["bake"] = fieldsJson(asset.bakeInfo());
    if (options.verify) report["verified"] = true;
    std::printf("%s\n", report.dump(2).c_str());
    return kExitOk;
  }
  std::printf("file:      %s, %llu bytes, format version %u\n", options.path.c_str(),
              static_cast<unsigned long long>(fileSize), asset.formatVersion());
  std::printf("sections:\n");
  for (const NavSectionInfo& section : asset.sections())
    std::printf("  %s  %-8s offset %10llu  size %10llu  crc32 %s%s\n", section.type.c_str(),
                section.critical ? "critical" : "optional", static_cast<unsigned long long>(section.offset),
                static_cast<unsigned long long>(section.size), hex32(section.crc32).c_str(),
                section.known ? "" : "  (unknown, skipped)");
  std::printf("grid:      %d x %d cells, cell size %g, origin (%g, %g), %zu blocked\n", grid.width(), grid.height(),
              grid.cellSize(), grid.origin().x, grid.origin().y, grid.blockedCount());
  std::printf("alert:     robot radius %g + safety %g = %g%s%s; %zu alert cells, %zu plannable cells\n",
              asset.alert().robotRadius, asset.alert().safetyDistance, asset.alert().threshold(),
              asset.alert().clearance == ClearanceRule::CellFaces ? " (to cell faces)" : "",
              tileSized ? " (the default agent sized for tiles)" : "", alertCells, plannable);
  std::printf("graph:     %s, %zu subgoals, %zu edges", asset.graphDescription().c_str(), asset.subgoalCount(),
              asset.edgeCount());
  if (graph.contains("global_subgoals"))
    std::printf(", %zu global subgoals", graph["global_subgoals"].get<std::size_t>());
  if (graph.contains("shortcuts") && graph["shortcuts"].get<std::size_t>() > 0)
    std::printf(", %zu shortcuts", graph["shortcuts"].get<std::size_t>());
  if (graph.contains("distance_table_bytes") && graph["distance_table_bytes"].get<std::size_t>() > 0)
    std::printf(", table %zu bytes", graph["distance_table_bytes"].get<std::size_t>());
  std::printf("\npolicies:  %s\n           %s\n", policyLine(asset.saPolicy()).c_str(),
              policyLine(asset.oaPolicy()).c_str());
  std::printf("bake:     ");
  for (const NavTextField& field : asset.bakeInfo()) std::printf(" %s=%s", field.key.c_str(), field.value.c_str());
  std::printf("\n");
  if (options.verify) std::printf("verified:  a fresh build from the baked grid and settings gives identical bytes\n");
  return kExitOk;
}

const CommandRegistration registration{
    "inspect", "Show what a baked .nav level holds (sections, grid, graph, alert settings, policies)",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<InspectOptions>();
      sub.add_option("level", options->path, "The .nav file (sgrl bake)")->required();
      sub.add_flag("--json", options->json, "Print the report as JSON");
      sub.add_flag("--verify", options->verify,
                   "Also rebuild the level from its baked grid and settings and check the bytes are identical");
      sub.footer("The level is loaded through the runtime loader: a file it rejects exits 2 with the reason.");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
