// `sgrl path <map|level.nav> --from X,Y --to X,Y [--json]`: one Simple Subgoal Graph query in
// world coordinates (conventions 1), with the statistics of everything it used: distance map,
// alert areas, graph construction, H-time and the refined path.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "h_time.h"
#include "map_source.h"
#include "point_text.h"
#include "sgrl/nav_asset.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl::cli {
namespace {

struct PathOptions {
  MapSourceOptions map;
  std::string from, to;
  bool json = false;
  bool noAlert = false;
  int snapRadius = kDefaultSnapRadius;
  std::string graph = "simple";
  CLI::Option* graphOption = nullptr;
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json cellJson(Cell c) { return nlohmann::json::array({c.x, c.y}); }

const char* kindName(const SubgoalGraph&) { return "simple"; }
const char* kindName(const TwoLevelSubgoalGraph&) { return "two-level"; }
std::string kindName(const SubgoalHierarchy& graph) {
  return std::string("hierarchy (") + hierarchySearchName(graph.search()) + " search)";
}

/// The graph a query runs on: built from the map here, or loaded from a .nav.
struct QueryGraph {
  nlohmann::json stats;  ///< kind, subgoals, edges, build_ms or load_ms, memory_bytes
  std::string summary;   ///< the "graph:" line of the text report
  std::function<void(Cell, Cell, GridPath&)> findPath;
};

template <class Graph, class Workspace>
Result<QueryGraph> buildGraph(const PathOptions& options, const Grid& planning) {
  const auto buildStart = std::chrono::steady_clock::now();
  Result<Graph> built = Graph::build(planning);
  const double buildMs = millisecondsSince(buildStart);
  if (!built) return built.error();
  auto graph = std::make_shared<Graph>(std::move(*built));
  auto workspace = std::make_shared<Workspace>();
  QueryGraph query;
  query.stats = {{"kind", kindName(*graph)},
                 {"subgoals", graph->subgoalCount()},
                 {"edges", graph->edgeCount()},
                 {"build_ms", buildMs},
                 {"memory_bytes", graph->memoryBytes()}};
  char line[256];
  std::snprintf(line, sizeof line, "%s subgoal graph, %zu subgoals, %zu edges, built in %.2f ms",
                std::string(kindName(*graph)).c_str(), graph->subgoalCount(), graph->edgeCount(), buildMs);
  query.summary = line;
  const int snapRadius = options.snapRadius;
  query.findPath = [graph, workspace, snapRadius](Cell a, Cell b, GridPath& out) {
    graph->findPath(a, b, *workspace, out, snapRadius);
  };
  return query;
}

QueryGraph bakedGraph(const PathOptions& options, const MapSource& source, double loadMs) {
  const std::shared_ptr<const NavAsset> asset = source.asset;
  auto workspace = std::make_shared<NavQueryWorkspace>();
  QueryGraph query;
  query.stats = {{"kind", asset->graphDescription()},
                 {"subgoals", asset->subgoalCount()},
                 {"edges", asset->edgeCount()},
                 {"load_ms", loadMs},
                 {"baked", true}};
  char line[256];
  std::snprintf(line, sizeof line, "%s subgoal graph, %zu subgoals, %zu edges, baked (level loaded in %.2f ms)",
                asset->graphDescription().c_str(), asset->subgoalCount(), asset->edgeCount(), loadMs);
  query.summary = line;
  const int snapRadius = options.snapRadius;
  query.findPath = [asset, workspace, snapRadius](Cell a, Cell b, GridPath& out) {
    asset->findPath(a, b, *workspace, out, snapRadius);
  };
  return query;
}

int answer(const PathOptions& options, const MapSource& source, const Grid& planning, Vec2 from, Vec2 to,
           QueryGraph& graph, nlohmann::json& report) {
  const Grid& grid = source.map.grid;
  report["graph"] = graph.stats;
  const Cell startCell = grid.worldToCell(from), goalCell = grid.worldToCell(to);
  GridPath path;
  graph.findPath(startCell, goalCell, path);  // warm-up
  // H-time: median of repeated queries on the warm workspace (conventions 4.6: connect + search).
  const HTime hTime = measureHTime([&] { graph.findPath(startCell, goalCell, path); });
  const double hTimeUs = hTime.medianMicroseconds;

  const auto describe = [&](const char* which, Cell requested) {
    return which + std::string(" ") + std::to_string(requested.x) + "," + std::to_string(requested.y);
  };
  if (path.status == PathStatus::StartBlocked)
    return badInput("--from " + options.from + " lies in a blocked or alert cell (" + describe("cell", startCell) +
                    ") with no free planning cell within " + std::to_string(options.snapRadius) +
                    " cells; pick a free point or raise --snap-radius");
  if (path.status == PathStatus::GoalBlocked)
    return badInput("--to " + options.to + " lies in a blocked or alert cell (" + describe("cell", goalCell) +
                    ") with no free planning cell within " + std::to_string(options.snapRadius) +
                    " cells; pick a free point or raise --snap-radius");

  report["from"] = {from.x, from.y};
  report["to"] = {to.x, to.y};
  report["status"] = std::string(toString(path.status));
  report["start_cell"] = cellJson(path.start);
  report["goal_cell"] = cellJson(path.goal);
  report["start_snapped"] = path.startSnapped;
  report["goal_snapped"] = path.goalSnapped;
  report["h_time_us"] = hTimeUs;
  nlohmann::json sequence = nlohmann::json::array(), world = nlohmann::json::array();
  for (const Cell c : path.waypoints) {
    sequence.push_back(cellJson(c));
    const Vec2 p = grid.cellCenter(c.x, c.y);
    world.push_back({p.x, p.y});
  }
  report["subgoal_sequence"] = sequence;
  report["subgoal_sequence_world"] = world;
  report["length_cells"] = path.length;
  report["length_world"] = path.length * grid.cellSize();
  if (path.found()) {
    const auto refined = refineToCells(path.waypoints);
    const auto refinedLength = validCellPathLength(planning, refined);
    if (!refinedLength) {
      std::fprintf(stderr, "error: internal: the refined path is not valid on the planning grid\n");
      return kExitFailure;
    }
    report["refined_cells"] = refined.size();
    report["refined_length_cells"] = *refinedLength;
  } else {
    report["refined_cells"] = 0;
    report["refined_length_cells"] = nullptr;
  }

  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return kExitOk;
  }
  std::printf("map:        %s, %d x %d cells, cell size %g\n", source.map.sourcePath.c_str(), grid.width(),
              grid.height(), grid.cellSize());
  if (options.noAlert) {
    std::printf("alert:      none (--no-alert: planning on the raw map)\n");
  } else {
    if (report["distance_map"]["build_ms"].is_null())
      std::printf("distance:   baked, max distance %g\n", report["distance_map"]["max_distance"].get<double>());
    else
      std::printf("distance:   built in %.2f ms, max distance %g\n", report["distance_map"]["build_ms"].get<double>(),
                  report["distance_map"]["max_distance"].get<double>());
    std::printf("alert:      %zu cells, threshold %g = robot radius %g + safety %g\n",
                report["alert"]["alert_cells"].get<std::size_t>(), source.alert.threshold(), source.alert.robotRadius,
                source.alert.safetyDistance);
  }
  std::printf("graph:      %s\n", graph.summary.c_str());
  std::printf("query:      cell %d,%d%s -> cell %d,%d%s: %s\n", path.start.x, path.start.y,
              path.startSnapped ? " (snapped)" : "", path.goal.x, path.goal.y, path.goalSnapped ? " (snapped)" : "",
              std::string(toString(path.status)).c_str());
  if (path.found()) {
    std::printf("subgoals:   %zu waypoints:", path.waypoints.size());
    for (const Cell c : path.waypoints) std::printf(" (%d,%d)", c.x, c.y);
    std::printf("\nlength:     %.9g cells (%.9g world units)\n", path.length, path.length * grid.cellSize());
    std::printf("refined:    %zu cells, length %.9g cells\n", report["refined_cells"].get<std::size_t>(),
                report["refined_length_cells"].get<double>());
  }
  std::printf("H-time:     %.2f us (median of %zu queries)\n", hTimeUs, hTime.queries);
  return kExitOk;
}

int run(const PathOptions& options) {
  if (options.graph != "simple" && options.graph != "two-level" && options.graph != "hierarchy")
    return badInput("--graph '" + options.graph + "' is not valid; expected simple, two-level or hierarchy");
  const auto from = parsePoint(options.from);
  if (!from)
    return badInput("--from '" + options.from + "' is not valid; expected world coordinates X,Y such as 10.5,3");
  const auto to = parsePoint(options.to);
  if (!to) return badInput("--to '" + options.to + "' is not valid; expected world coordinates X,Y such as 40,12.5");
  if (options.snapRadius < 0 || options.snapRadius > 1000)
    return badInput("--snap-radius " + std::to_string(options.snapRadius) + " is not valid; expected 0..1000 cells");
  const auto loadStart = std::chrono::steady_clock::now();
  Result<MapSource> source = loadMapSource(options.map);
  const double loadMs = millisecondsSince(loadStart);
  if (!source) return badInput(source.message());
  const Grid& grid = source->map.grid;

  nlohmann::json report;
  report["map"] = source->map.sourcePath;
  report["size"] = {grid.width(), grid.height()};
  report["cell_size"] = grid.cellSize();

  if (source->asset) {
    // A baked level: its own planning grid and graph, nothing rebuilt.
    if (options.graphOption->count() > 0 || options.noAlert)
      return badInput(std::string(options.noAlert ? "--no-alert" : "--graph") + " does not apply to the baked level '" +
                      options.map.path + "' (its graph was built by sgrl bake, as " +
                      source->asset->graphDescription() + "); bake it again to change it");
    const NavAsset& asset = *source->asset;
    report["distance_map"] = {{"build_ms", nullptr}, {"max_distance", asset.distanceMap().maxDistance()}};
    report["alert"] = {{"robot_radius", asset.alert().robotRadius},
                       {"safety_distance", asset.alert().safetyDistance},
                       {"threshold", asset.alert().threshold()},
                       {"alert_cells", alertCellCount(asset.distanceMap(), asset.alert())}};
    QueryGraph graph = bakedGraph(options, *source, loadMs);
    return answer(options, *source, asset.planningGrid(), *from, *to, graph, report);
  }

  // Planning grid: obstacles plus alert cells (conventions 3), or the raw map with --no-alert.
  Grid planning = grid;
  if (!options.noAlert) {
    const auto distanceStart = std::chrono::steady_clock::now();
    Result<DistanceMap> built = buildDistanceMap(*source);
    const double distanceMs = millisecondsSince(distanceStart);
    if (!built) return badInput(built.message());
    const DistanceMap& distances = *built;
    planning = planningGrid(distances, source->alert);
    report["distance_map"] = {{"build_ms", distanceMs}, {"max_distance", distances.maxDistance()}};
    report["alert"] = {{"robot_radius", source->alert.robotRadius},
                       {"safety_distance", source->alert.safetyDistance},
                       {"threshold", source->alert.threshold()},
                       {"alert_cells", alertCellCount(distances, source->alert)}};
  } else {
    report["distance_map"] = nullptr;
    report["alert"] = nullptr;
  }

  Result<QueryGraph> graph =
      options.graph == "two-level"   ? buildGraph<TwoLevelSubgoalGraph, TwoLevelQueryWorkspace>(options, planning)
      : options.graph == "hierarchy" ? buildGraph<SubgoalHierarchy, SubgoalHierarchyWorkspace>(options, planning)
                                     : buildGraph<SubgoalGraph, SubgoalQueryWorkspace>(options, planning);
  if (!graph) return badInput(graph.message());
  return answer(options, *source, planning, *from, *to, *graph, report);
}

const CommandRegistration registration{
    "path", "Find a path with a subgoal graph (subgoal sequence, length, H-time, graph statistics)",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<PathOptions>();
      addMapSourceOptions(sub, options->map);
      sub.add_option("--from", options->from, "Start point in world coordinates X,Y")->required();
      sub.add_option("--to", options->to, "Goal point in world coordinates X,Y")->required();
      sub.add_flag("--json", options->json, "Print the result as JSON");
      sub.add_flag("--no-alert", options->noAlert,
                   "Plan on the raw map (no alert areas), as the MovingAI benchmarks do");
      options->graphOption =
          sub.add_option("--graph", options->graph,
                         "Graph: simple (the paper's SSG), two-level, or hierarchy (contraction hierarchy over the "
                         "two-level graph where it pays)")
              ->capture_default_str();
      sub.add_option("--snap-radius", options->snapRadius,
                     "A start/goal in a blocked or alert cell moves to the nearest free cell within this many cells")
          ->capture_default_str();
      sub.footer(
          "World coordinates: cell (x, y) is the square [x, x+1) x [y, y+1) times the cell size, row 0 at the "
          "bottom (MovingAI maps are flipped on import). Alert areas (robot radius + safety) are blocked for "
          "planning unless --no-alert is given.\n"
          "Example: sgrl path den520d.map --from 10.5,20.5 --to 200.5,100.5 --no-alert");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
