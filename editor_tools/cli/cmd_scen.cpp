// `sgrl scen <file.map> <file.map.scen> [--json] [--astar] [--every N] [--passes N] [--graph
// simple|two-level|hierarchy]`: runs a MovingAI scenario on the raw map (no alert areas, as the benchmarks define it),
// checks every length against the file's optimal length and reports H-times.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

#include "command.h"
#include "import/import_map.h"
#include "import/scen.h"
#include "sgrl/grid_astar.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl::cli {
namespace {

struct ScenOptions {
  std::string mapPath;
  std::string scenPath;
  bool json = false;
  bool astar = false;
  int every = 1;
  int passes = 1;
  std::string graph = "simple";
};

struct TimeSummary {
  double median = 0.0, mean = 0.0, p99 = 0.0;
};

TimeSummary summarize(std::vector<double> micros) {
  TimeSummary s;
  if (micros.empty()) return s;
  std::sort(micros.begin(), micros.end());
  s.median = micros[micros.size() / 2];
  s.mean = std::accumulate(micros.begin(), micros.end(), 0.0) / static_cast<double>(micros.size());
  s.p99 = micros[std::min(micros.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * micros.size())) - 1)];
  return s;
}

nlohmann::json toJson(const TimeSummary& s) {
  return {{"median_us", s.median}, {"mean_us", s.mean}, {"p99_us", s.p99}};
}

double microsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

template <class Graph, class Workspace>
int runScenario(const ScenOptions& options, const Grid& grid, const tools::ScenFile* scen);

int run(const ScenOptions& options) {
  if (options.every < 1) return badInput("--every " + std::to_string(options.every) + " is not valid; expected >= 1");
  if (options.passes < 1 || options.passes > 100)
    return badInput("--passes " + std::to_string(options.passes) + " is not valid; expected 1 to 100");
  if (options.graph != "simple" && options.graph != "two-level" && options.graph != "hierarchy")
    return badInput("--graph '" + options.graph + "' is not valid; expected simple, two-level or hierarchy");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.mapPath, ec))
    return badInput("map file '" + options.mapPath + "' does not exist (check the path)");
  Result<tools::ImportedMap> map = tools::importMap(options.mapPath);
  if (!map) return badInput(map.message());
  Result<tools::ScenFile> scen = tools::loadScen(options.scenPath);
  if (!scen) return badInput(scen.message());
  const Grid& grid = map->grid;
  if (Status match = tools::checkScenMatchesMap(*scen, options.mapPath, grid.width(), grid.height()); !match)
    return badInput(match.message());
  if (options.graph == "two-level")
    return runScenario<TwoLevelSubgoalGraph, TwoLevelQueryWorkspace>(options, grid, &*scen);
  if (options.graph == "hierarchy")
    return runScenario<SubgoalHierarchy, SubgoalHierarchyWorkspace>(options, grid, &*scen);
  return runScenario<SubgoalGraph, SubgoalQueryWorkspace>(options, grid, &*scen);
}

template <class Graph, class Workspace>
int runScenario(const ScenOptions& options, const Grid& grid, const tools::ScenFile* scen) {
  const auto buildStart = std::chrono::steady_clock::now();
  Result<Graph> graph = Graph::build(grid);
  const double buildMs = microsBetween(buildStart, std::chrono::steady_clock::now()) / 1000.0;
  if (!graph) return badInput(graph.message());

  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < scen->queries.size(); i += static_cast<std::size_t>(options.every)) rows.push_back(i);
  const auto cellsOf = [&](std::size_t row) {
    const tools::ScenQuery& q = scen->queries[row];
    return std::pair{tools::scenToGridCell(q.start, grid.height()), tools::scenToGridCell(q.goal, grid.height())};
  };

  // Each method is timed in passes of its own, so that neither evicts the other's data
  // from the caches between queries (an engine runs many queries on one graph in a row).
  // With --passes N every query keeps its fastest of N passes (each pass runs all the
  // queries in order, so caches are no warmer than in one pass; only noise is dropped).
  Workspace workspace;
  std::vector<GridPath> paths(rows.size());
  std::vector<std::vector<Cell>> refinedPaths(rows.size());
  const double kNotTimed = std::numeric_limits<double>::infinity();
  std::vector<double> ssgTimes(rows.size(), kNotTimed), refinedTimes(rows.size(), kNotTimed), expansions(rows.size());
  if (!rows.empty()) {  // warm the workspace once
    const auto [s, g] = cellsOf(rows.front());
    GridPath warm;
    graph->findPath(s, g, workspace, warm, 0);
  }
  // One result buffer reused by every timed query (as an engine would), copied out after.
  GridPath path;
  std::vector<Cell> refined;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto [s, g] = cellsOf(rows[k]);
      refined.clear();
      const auto t0 = std::chrono::steady_clock::now();
      graph->findPath(s, g, workspace, path, 0);
      const auto t1 = std::chrono::steady_clock::now();
      if (path.found()) {
        refined.push_back(path.waypoints.front());
        for (std::size_t i = 1; i < path.waypoints.size(); ++i)
          appendDiagonalFirstSegment(path.waypoints[i - 1], path.waypoints[i], refined);
      }
      const auto t2 = std::chrono::steady_clock::now();
      ssgTimes[k] = std::min(ssgTimes[k], microsBetween(t0, t1));
      refinedTimes[k] = std::min(refinedTimes[k], microsBetween(t0, t2));
      expansions[k] = static_cast<double>(workspace.expandedCount());
      paths[k] = path;
      refinedPaths[k] = refined;
    }
  }
  std::vector<GridPath> astarPaths;
  std::vector<double> astarTimes;
  if (options.astar) {
    GridAStarWorkspace astarWorkspace;
    astarPaths.resize(rows.size());
    astarTimes.assign(rows.size(), kNotTimed);
    GridPath astarPath;
    for (int pass = 0; pass < options.passes; ++pass) {
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto [s, g] = cellsOf(rows[k]);
        const auto a0 = std::chrono::steady_clock::now();
        gridAStar(grid, s, g, astarWorkspace, astarPath, 0);
        astarTimes[k] = std::min(astarTimes[k], microsBetween(a0, std::chrono::steady_clock::now()));
        astarPaths[k].status = astarPath.status;  // only status and length are compared
        astarPaths[k].length = astarPath.length;
      }
    }
  }

  const int queries = static_cast<int>(rows.size());
  int mismatches = 0, unreachableRows = 0;
  double maxAbsError = 0.0;
  std::vector<std::string> mismatchLines;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const tools::ScenQuery& q = scen->queries[rows[k]];
    const GridPath& path = paths[k];
    bool ok;
    if (q.unreachable()) {
      ++unreachableRows;
      ok = path.status == PathStatus::Unreachable;
    } else {
      ok = path.found();
      if (ok) {
        const double error = std::abs(path.length - q.optimalLength);
        maxAbsError = std::max(maxAbsError, error);
        ok = error <= q.tolerance;
        const auto refinedLength = validCellPathLength(grid, refinedPaths[k]);
        ok = ok && refinedLength && std::abs(*refinedLength - path.length) <= 1e-9 * std::max(1.0, path.length);
      }
    }
    if (options.astar) {
      const GridPath& astarPath = astarPaths[k];
      if (astarPath.status != path.status ||
          (path.found() && std::abs(astarPath.length - path.length) > 1e-9 * std::max(1.0, path.length)))
        ok = false;
    }
    if (!ok) {
      ++mismatches;
      if (mismatchLines.size() < 10)
        mismatchLines.push_back(scen->path + ":" + std::to_string(q.line) + ": expected " +
                                std::to_string(q.optimalLength) + ", got " + std::string(toString(path.status)) + " " +
                                std::to_string(path.length));
    }
  }

  const TimeSummary ssg = summarize(ssgTimes), ssgRefined = summarize(refinedTimes), astar = summarize(astarTimes);
  nlohmann::json report;
  report["map"] = options.mapPath;
  report["scen"] = options.scenPath;
  report["graph"] = options.graph;
  report["every"] = options.every;
  report["passes"] = options.passes;
  report["queries"] = queries;
  report["unreachable_rows"] = unreachableRows;
  report["mismatches"] = mismatches;
  report["max_abs_error"] = maxAbsError;
  report["ssg"] = toJson(ssg);
  report["ssg_refined"] = toJson(ssgRefined);
  report["astar"] = options.astar ? toJson(astar) : nlohmann::json(nullptr);
  report["speedup_median"] =
      options.astar && ssg.median > 0.0 ? nlohmann::json(astar.median / ssg.median) : nlohmann::json(nullptr);
  report["expanded_median"] = summarize(expansions).median;
  report["build_ms"] = buildMs;
  // Bytes the graph holds (the clearance tables included), per cell of the map.
  report["memory_bytes"] = graph->memoryBytes();
  report["bytes_per_cell"] =
      static_cast<double>(graph->memoryBytes()) / (static_cast<double>(grid.width()) * grid.height());
  report["subgoals"] = graph->subgoalCount();
  report["edges"] = graph->edgeCount();
  if constexpr (std::is_same_v<Graph, TwoLevelSubgoalGraph>) {
    report["global_subgoals"] = graph->globalSubgoalCount();
    report["global_edges"] = graph->globalEdgeCount();
  }
  if constexpr (std::is_same_v<Graph, SubgoalHierarchy>) {
    report["global_subgoals"] = graph->twoLevel().globalSubgoalCount();
    report["global_edges"] = graph->twoLevel().globalEdgeCount();
    report["search"] = hierarchySearchName(graph->search());  // chosen at build time
    report["distance_table_bytes"] = graph->distanceTableBytes();
    report["shortcuts"] = graph->shortcutCount();
    report["landmarks"] = graph->landmarkCount();
  }

  for (const std::string& line : mismatchLines) std::fprintf(stderr, "mismatch: %s\n", line.c_str());
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("map:         %s, %d x %d cells (raw, no alert areas)\n", options.mapPath.c_str(), grid.width(),
                grid.height());
    std::printf("graph:       %s, %zu subgoals, %zu edges, built in %.2f ms, %.1f bytes per cell\n",
                options.graph.c_str(), graph->subgoalCount(), graph->edgeCount(), buildMs,
                static_cast<double>(graph->memoryBytes()) / (static_cast<double>(grid.width()) * grid.height()));
    std::printf("queries:     %d (every %d), %d unreachable rows, %d mismatches, max |error| %.3g\n", queries,
                options.every, unreachableRows, mismatches, maxAbsError);
    std::printf("ssg:         median %.2f us, mean %.2f us, p99 %.2f us\n", ssg.median, ssg.mean, ssg.p99);
    std::printf("ssg refined: median %.2f us, mean %.2f us, p99 %.2f us\n", ssgRefined.median, ssgRefined.mean,
                ssgRefined.p99);
    if (options.astar)
      std::printf("grid A*:     median %.2f us, mean %.2f us, p99 %.2f us; speed-up (median) %.1fx\n", astar.median,
                  astar.mean, astar.p99, ssg.median > 0.0 ? astar.median / ssg.median : 0.0);
  }
  return mismatches == 0 ? kExitOk : kExitFailure;
}

const CommandRegistration registration{
    "scen", "Run a MovingAI scenario (.map.scen) with the subgoal graph: check optimal lengths, report H-times",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<ScenOptions>();
      sub.add_option("map", options->mapPath, "MovingAI .map file")->required();
      sub.add_option("scen", options->scenPath, "Its .map.scen scenario file")->required();
      sub.add_flag("--json", options->json, "Print the report as JSON");
      sub.add_flag("--astar", options->astar, "Also run and time grid A* (the baseline) on every query");
      sub.add_option("--every", options->every, "Run every Nth query only (N >= 1)")->capture_default_str();
      sub.add_option("--passes", options->passes,
                     "Time every query in N passes (1-100) and keep its fastest (less noise on a shared machine)")
          ->capture_default_str();
      sub.add_option("--graph", options->graph,
                     "Graph to query: simple, two-level or hierarchy (contraction hierarchy over the two-level graph)")
          ->capture_default_str();
      sub.footer(
          "Exit status: 0 when every length matches the file (within its printing precision) and every "
          "unreachable row (length 0, start != goal) is unreachable; 1 on a mismatch (listed on stderr); "
          "2 on bad input.");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
