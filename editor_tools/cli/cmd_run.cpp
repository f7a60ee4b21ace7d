// `sgrl run level.nav`: the headless scene runner (conventions 9.1, 9.3). One NPC on one
// route (--from/--to), seeded routes one after the other (--pairs), or a crowd stepped
// together (--agents), each driven by a NavWorld, with boxes dropped on the plan after
// planning (--obstacles), the paper's Table 3-5 metrics and a Figure 6/7 picture (--png).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "bake/sha256.h"
#include "command.h"
#include "h_time.h"
#include "point_text.h"
#include "render/atomic_file.h"
#include "route_pairs.h"
#include "run_replay.h"
#include "scene_picture.h"
#include "scene_run.h"
#include "sgrl/grid_astar.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "train/terminal_progress.h"

namespace sgrl::cli {
namespace {

using tools::detail::formatNumber;

struct RunOptions {
  std::string level;
  std::string from;
  std::string to;
  AgentOptions agent;
  std::string replan = "on";
  std::string agentStyle = "paper";  ///< --agent: paper (AgentDef{}) or tight (tightSpacesAgentDef())
  std::string handOver;              ///< --hand-over, parsed into agent.handOver
  // The options --agent tight sets unless they are given.
  CLI::Option* radiusOption = nullptr;
  CLI::Option* subgoalToleranceOption = nullptr;
  CLI::Option* lookAheadMarginOption = nullptr;
  bool json = false;
  std::string trajectoryPath;
  std::string pngPath;
  std::string htmlPath;           ///< --html: the self-contained replay page
  std::string pngView;            ///< "X0,Y0,X1,Y1", or empty for the whole map
  std::optional<SceneView> view;  ///< pngView as parsed by run()
  int obstacles = 0;
  std::string obstacleSize = "2,2";
  std::uint64_t seed = 0;
  int pairs = 0;
  double minLength = 0.0;
  int agents = 1;
  int workers = 1;
  bool stagger = false;
  CLI::Option* seedOption = nullptr;
  CLI::Option* minLengthOption = nullptr;
};

/// The Table 3-5 figures of one query (conventions 9.1): the SSG path and its H-time,
/// and grid A* (sgrl/grid_astar.h) on the same cells of the planning grid.
struct QueryFigures {
  double ssgLength = 0.0;  ///< world units; 0 when no path
  HTime ssg;
  double astarLength = 0.0;  ///< world units; 0 when no path
  HTime astar;
};

QueryFigures measureQueries(const NavAsset& asset, Vec2 from, Vec2 to, int snapRadius) {
  const Grid& planning = asset.planningGrid();
  const Cell startCell = planning.worldToCell(from), goalCell = planning.worldToCell(to);
  QueryFigures figures;
  NavQueryWorkspace workspace;
  GridPath path;
  (void)asset.findPath(startCell, goalCell, workspace, path, snapRadius);  // also warms the workspace
  figures.ssgLength = path.found() ? path.length * planning.cellSize() : 0.0;
  figures.ssg = measureHTime([&] { (void)asset.findPath(startCell, goalCell, workspace, path, snapRadius); });
  GridAStarWorkspace astarWorkspace;
  GridPath astarPath;
  gridAStar(planning, startCell, goalCell, astarWorkspace, astarPath, snapRadius);
  figures.astarLength = astarPath.found() ? astarPath.length * planning.cellSize() : 0.0;
  figures.astar =
      measureHTime([&] { gridAStar(planning, startCell, goalCell, astarWorkspace, astarPath, snapRadius); });
  return figures;
}

double ratio(double numerator, double denominator) { return denominator > 0.0 ? numerator / denominator : 0.0; }

nlohmann::ordered_json pointJson(Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }

nlohmann::ordered_json routeJson(const RouteRun& run, const QueryFigures& q, Vec2 from, Vec2 to) {
  nlohmann::ordered_json row;
  row["from"] = pointJson(from);
  row["to"] = pointJson(to);
  row["status"] = agentStatusName(run.final.status);
  row["arrived"] = run.arrived();
  row["collisions"] = run.final.blockedMoves;  // blocked moves: a NavWorld agent never overlaps anything
  row["obstacles_placed"] = run.boxes.size();
  row["sim_seconds"] = run.simSeconds;
  row["time_limit_seconds"] = run.timeLimitSeconds;
  row["decisions"] = run.final.decisions;
  row["trajectory_length"] = run.trajectoryLength;
  row["ssg_path_length"] = q.ssgLength;
  row["length_ratio"] = ratio(run.trajectoryLength, q.ssgLength);
  row["action_switching_frequency"] = run.switchingFrequency();
  row["oa_share"] = run.avoidingShare();
  row["h_time_us"] = q.ssg.medianMicroseconds;
  row["replans"] = run.final.replans;
  row["trajectory_sha256"] = tools::sha256Hex(run.trajectoryBytes);
  row["astar_h_time_us"] = q.astar.medianMicroseconds;
  row["astar_path_length"] = q.astarLength;
  row["astar_over_ssg_h_time"] = ratio(q.astar.medianMicroseconds, q.ssg.medianMicroseconds);
  nlohmann::ordered_json plan = nlohmann::ordered_json::array();
  for (Vec2 p : run.planPoints) plan.push_back(pointJson(p));
  row["plan"] = plan;  // the start, then the subgoal sequence
  nlohmann::ordered_json boxes = nlohmann::ordered_json::array();
  for (const tools::DroppedBox& box : run.boxes)
    boxes.push_back({{"centre", pointJson(box.centre)},
                     {"size", {2.0 * box.halfWidth, 2.0 * box.halfHeight}},
                     {"segment", box.segment}});
  row["obstacles"] = boxes;
  return row;
}

/// CSV rows t,x,y,theta of a run, each after prefix (empty, or "3," for route/agent 3).
void appendCsv(std::string& csv, const std::string& prefix, const RouteRun& run, double fixedStep) {
  char line[160];
  for (std::size_t k = 0; k < run.poses.size(); ++k) {
    const RobotPose& p = run.poses[k];
    std::snprintf(line, sizeof line, "%.1f,%.17g,%.17g,%.17g\n", static_cast<double>(k) * fixedStep, p.x, p.y, p.theta);
    csv += prefix + line;
  }
}

/// The level's file name, without folders: the replay's title.
std::string levelTitle(const RunOptions& options) {
  const std::size_t slash = options.level.find_last_of('/');
  return slash == std::string::npos ? options.level : options.level.substr(slash + 1);
}

Status writeOutputs(const RunOptions& options, const NavAsset& asset, const std::vector<const RouteRun*>& routes,
                    const std::string& csv) {
  if (!options.trajectoryPath.empty())
    if (Status written = tools::writeFileAtomically(options.trajectoryPath, csv); !written) return written;
  if (!options.htmlPath.empty())
    if (Status written = writeRunReplay(asset, routes, options.agent.replan, options.htmlPath, levelTitle(options));
        !written)
      return written;
  if (options.pngPath.empty()) return Status::success();
  return writeScenePng(asset, routes, options.pngPath, options.view);
}

/// Means over routes: arrival, clean routes, switching, length ratio (arrived routes), H-times.
nlohmann::ordered_json summaryJson(const std::vector<RouteRun>& runs, const std::vector<QueryFigures>& figures) {
  std::size_t arrived = 0, clean = 0, blocked = 0, placed = 0, replans = 0;
  double switching = 0.0, avoiding = 0.0, lengthRatio = 0.0, ssgUs = 0.0, astarUs = 0.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RouteRun& run = runs[i];
    arrived += run.arrived() ? 1 : 0;
    clean += run.arrived() && run.final.blockedMoves == 0 ? 1 : 0;
    blocked += run.final.blockedMoves;
    placed += run.boxes.size();
    replans += run.final.replans;
    switching += run.switchingFrequency();
    avoiding += run.avoidingShare();
    if (run.arrived()) lengthRatio += ratio(run.trajectoryLength, figures[i].ssgLength);
    ssgUs += figures[i].ssg.medianMicroseconds;
    astarUs += figures[i].astar.medianMicroseconds;
  }
  const double n = static_cast<double>(runs.size());
  nlohmann::ordered_json summary;
  summary["routes"] = runs.size();
  summary["arrived"] = arrived;
  summary["arrival_rate"] = ratio(static_cast<double>(arrived), n);
  summary["arrived_without_collisions"] = clean;
  summary["collisions"] = blocked;
  summary["obstacles_placed"] = placed;
  summary["replans"] = replans;
  summary["mean_action_switching_frequency"] = ratio(switching, n);
  summary["mean_oa_share"] = ratio(avoiding, n);
  summary["mean_length_ratio"] = ratio(lengthRatio, static_cast<double>(arrived));  // arrived routes only
  summary["mean_h_time_us"] = ratio(ssgUs, n);
  summary["mean_astar_h_time_us"] = ratio(astarUs, n);
  summary["astar_over_ssg_h_time"] = ratio(astarUs, ssgUs);  // Table 5: how many times faster SSG is
  return summary;
}

tools::ObstacleDropSettings dropSettings(const RunOptions& options, Vec2 size, std::uint64_t seed) {
  tools::ObstacleDropSettings drop;
  drop.count = options.obstacles;
  drop.halfWidth = size.x / 2.0;
  drop.halfHeight = size.y / 2.0;
  drop.passageWidth = 2.0 * 2.0 * options.agent.radius;  // two robot diameters
  drop.seed = seed;
  return drop;
}

/// The paper's agent failing, in text mode: say which option is made for that.
void hintTightAgent(const RunOptions& options, bool allArrived, std::size_t blockedMoves) {
  if (options.agentStyle != "paper" || (allArrived && blockedMoves == 0)) return;
  std::fprintf(stderr,
               "hint: the paper's agent needs corridors many of its widths across; where they are a few widths "
               "across, try --agent tight (docs/real-scale.md)\n");
}

int runOneRoute(const RunOptions& options, const std::shared_ptr<const NavAsset>& asset, Vec2 size) {
  const auto from = parsePoint(options.from);
  if (!from)
    return badInput("--from '" + options.from + "' is not valid; expected world coordinates X,Y such as 3.5,3.5");
  const auto to = parsePoint(options.to);
  if (!to) return badInput("--to '" + options.to + "' is not valid; expected world coordinates X,Y such as 46.5,46.5");
  RouteSpec spec{*from, *to, options.agent, dropSettings(options, size, options.seed)};
  Result<RouteRun> run = runRoute(asset, spec);
  if (!run) return badInput(run.message());
  const QueryFigures figures = measureQueries(*asset, *from, *to, NavWorldDef{}.snapRadius);
  std::string csv = "t,x,y,theta\n";
  appendCsv(csv, "", *run, NavWorldDef{}.fixedStepSeconds);
  if (Status written = writeOutputs(options, *asset, {&*run}, csv); !written) return badInput(written.message());

  nlohmann::ordered_json report;
  report["level"] = options.level;
  const nlohmann::ordered_json row = routeJson(*run, figures, *from, *to);
  for (auto it = row.begin(); it != row.end(); ++it) report[it.key()] = it.value();
  report["seed"] = options.seed;
  report["agent"] = options.agentStyle;
  report["agent_radius"] = options.agent.radius;
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return run->arrived() ? kExitOk : kExitFailure;
  }
  const GoalPlan& plan = run->plan;
  const AgentState& state = run->final;
  std::printf("plan:       %zu subgoals, %.3f world units%s%s\n", plan.subgoalCount, plan.pathLength,
              plan.startSnapped ? " (start snapped)" : "", plan.goalSnapped ? " (goal snapped)" : "");
  if (options.obstacles > 0)
    std::printf("obstacles:  %zu of %d %gx%g boxes dropped on the plan (seed %llu)\n", run->boxes.size(),
                options.obstacles, size.x, size.y, static_cast<unsigned long long>(options.seed));
  std::printf("result:     %s after %.1f s (limit %.1f s), %zu decisions, %zu blocked moves, %zu re-plans\n",
              agentStatusName(state.status), run->simSeconds, run->timeLimitSeconds, state.decisions,
              state.blockedMoves, state.replans);
  std::printf("length:     trajectory %.3f, SSG path %.3f world units (ratio %.3f)\n", run->trajectoryLength,
              figures.ssgLength, report["length_ratio"].get<double>());
  std::printf("switching:  %.3f (%zu changes in %zu decisions; OA took %.0f %% of them)\n", run->switchingFrequency(),
              state.actionChanges, state.decisions, 100.0 * run->avoidingShare());
  std::printf("H-time:     %.2f us (median of %zu queries)\n", figures.ssg.medianMicroseconds, figures.ssg.queries);
  std::printf("grid A*:    %.2f us (median of %zu queries), %.1f x the SSG H-time\n", figures.astar.medianMicroseconds,
              figures.astar.queries, report["astar_over_ssg_h_time"].get<double>());
  std::printf("trajectory: sha256 %s\n", report["trajectory_sha256"].get<std::string>().c_str());
  return run->arrived() ? kExitOk : kExitFailure;
}

int runPairs(const RunOptions& options, const std::shared_ptr<const NavAsset>& asset, Vec2 size) {
  const Grid& planning = asset->planningGrid();
  RoutePairDraws draws(planning, cellsThatFit(largestComponent(planning), asset->distanceMap(), options.agent.radius),
                       options.minLength, options.seed);
  if (options.minLength > draws.span())
    return badInput("--min-length " + formatNumber(options.minLength) +
                    " is longer than the level's largest connected region spans (" + formatNumber(draws.span()) +
                    " world units); lower --min-length");
  tools::TerminalProgress progress(false);
  std::vector<RouteRun> runs;
  std::vector<QueryFigures> figures;
  std::vector<RoutePair> pairs;
  std::string csv = "route,t,x,y,theta\n";
  for (int i = 0; i < options.pairs; ++i) {
    Result<RoutePair> pair = draws.next();
    if (!pair) return badInput(pair.message());
    RouteSpec spec{pair->from, pair->to, options.agent, dropSettings(options, size, routeSeed(options.seed, i))};
    Result<RouteRun> run = runRoute(asset, spec);
    if (!run) return badInput("route " + std::to_string(i) + ": " + run.message());
    figures.push_back(measureQueries(*asset, pair->from, pair->to, NavWorldDef{}.snapRadius));
    appendCsv(csv, std::to_string(i) + ",", *run, NavWorldDef{}.fixedStepSeconds);
    char line[200];
    std::snprintf(line, sizeof line, "route %d/%d: %s %s -> %s, %zu blocked moves, switching %.3f", i + 1,
                  options.pairs, agentStatusName(run->final.status), pointText(pair->from).c_str(),
                  pointText(pair->to).c_str(), run->final.blockedMoves, run->switchingFrequency());
    progress.update(line);
    pairs.push_back(*pair);
    runs.push_back(std::move(*run));
  }
  progress.finish();
  std::vector<const RouteRun*> pictured;
  pictured.reserve(runs.size());
  for (const RouteRun& run : runs) pictured.push_back(&run);
  if (Status written = writeOutputs(options, *asset, pictured, csv); !written) return badInput(written.message());

  nlohmann::ordered_json report;
  report["level"] = options.level;
  report["seed"] = options.seed;
  report["min_length"] = options.minLength;
  report["agent"] = options.agentStyle;
  report["agent_radius"] = options.agent.radius;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < runs.size(); ++i)
    rows.push_back(routeJson(runs[i], figures[i], pairs[i].from, pairs[i].to));
  report["routes"] = rows;
  report["summary"] = summaryJson(runs, figures);
  const nlohmann::ordered_json& summary = report["summary"];
  const bool allArrived = summary["arrived"].get<std::size_t>() == runs.size();
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return allArrived ? kExitOk : kExitFailure;
  }
  std::printf("%-5s %-22s %-22s %-8s %7s %9s %7s %9s %9s\n", "route", "from", "to", "status", "blocked", "switching",
              "length", "H-time us", "A* us");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::ordered_json& row = rows[i];
    std::printf("%-5zu %-22s %-22s %-8s %7zu %9.3f %7.3f %9.2f %9.2f\n", i, pointText(pairs[i].from).c_str(),
                pointText(pairs[i].to).c_str(), row["status"].get<std::string>().c_str(),
                row["collisions"].get<std::size_t>(), row["action_switching_frequency"].get<double>(),
                row["length_ratio"].get<double>(), row["h_time_us"].get<double>(),
                row["astar_h_time_us"].get<double>());
  }
  std::printf("arrived:    %zu of %zu (%.1f %%), %zu without blocked moves; %zu blocked moves, %zu re-plans\n",
              summary["arrived"].get<std::size_t>(), runs.size(), 100.0 * summary["arrival_rate"].get<double>(),
              summary["arrived_without_collisions"].get<std::size_t>(), summary["collisions"].get<std::size_t>(),
              summary["replans"].get<std::size_t>());
  std::printf("switching:  %.3f mean; length ratio %.3f mean (arrived routes)\n",
              summary["mean_action_switching_frequency"].get<double>(), summary["mean_length_ratio"].get<double>());
  std::printf("H-time:     SSG %.2f us, grid A* %.2f us mean: A* takes %.1f x as long\n",
              summary["mean_h_time_us"].get<double>(), summary["mean_astar_h_time_us"].get<double>(),
              summary["astar_over_ssg_h_time"].get<double>());
  hintTightAgent(options, allArrived, summary["collisions"].get<std::size_t>());
  return allArrived ? kExitOk : kExitFailure;
}

int runAgents(const RunOptions& options, const std::shared_ptr<const NavAsset>& asset) {
  CrowdSpec spec;
  spec.agents = options.agents;
  spec.minLength = options.minLength;
  spec.seed = options.seed;
  spec.agent = options.agent;
  spec.keepTrajectories = !options.pngPath.empty() || !options.trajectoryPath.empty() || !options.htmlPath.empty();
  spec.world.decisionWorkers = options.workers;
  spec.world.staggerDecisions = options.stagger;
  tools::TerminalProgress progress(false);
  Result<CrowdRun> crowd = runCrowd(asset, spec, [&](const std::string& line) { progress.update(line); });
  progress.finish();
  if (!crowd) return badInput(crowd.message());
  std::string csv = "agent,t,x,y,theta\n";
  std::vector<const RouteRun*> pictured;
  for (std::size_t i = 0; i < crowd->agents.size(); ++i) {
    appendCsv(csv, std::to_string(i) + ",", crowd->agents[i], NavWorldDef{}.fixedStepSeconds);
    pictured.push_back(&crowd->agents[i]);
  }
  if (Status written = writeOutputs(options, *asset, pictured, csv); !written) return badInput(written.message());

  std::size_t arrived = 0, blocked = 0, decisions = 0, replans = 0;
  double switching = 0.0;
  for (const RouteRun& run : crowd->agents) {
    arrived += run.arrived() ? 1 : 0;
    blocked += run.final.blockedMoves;
    decisions += run.final.decisions;
    replans += run.final.replans;
    switching += run.switchingFrequency();
  }
  const std::vector<double>& steps = crowd->stepMilliseconds;
  const double stepMean = steps.empty() ? 0.0 : std::accumulate(steps.begin(), steps.end(), 0.0) / steps.size();
  const double stepMax = steps.empty() ? 0.0 : *std::max_element(steps.begin(), steps.end());
  const double n = static_cast<double>(crowd->agents.size());
  nlohmann::ordered_json report;
  report["level"] = options.level;
  report["agents"] = crowd->agents.size();
  report["seed"] = options.seed;
  report["arrived"] = arrived;
  report["arrival_rate"] = ratio(static_cast<double>(arrived), n);
  report["collisions"] = blocked;
  report["replans"] = replans;
  report["decisions"] = decisions;
  report["mean_action_switching_frequency"] = ratio(switching, n);
  report["sim_seconds"] = crowd->simSeconds;
  report["time_limit_seconds"] = crowd->timeLimitSeconds;
  report["fixed_steps"] = steps.size();
  report["step_ms_mean"] = stepMean;
  report["step_ms_max"] = stepMax;
  report["trajectory_sha256"] = tools::sha256Hex(crowd->trajectoryBytes);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const RouteRun& run : crowd->agents)
    rows.push_back({{"from", pointJson(run.planPoints.front())},
                    {"to", pointJson(run.plan.goal)},
                    {"status", agentStatusName(run.final.status)},
                    {"end", pointJson({run.final.pose.x, run.final.pose.y})},
                    {"collisions", run.final.blockedMoves},
                    {"action_switching_frequency", run.switchingFrequency()},
                    {"trajectory_length", run.trajectoryLength},
                    {"ssg_path_length", run.plan.pathLength}});
  report["per_agent"] = rows;
  const bool allArrived = arrived == crowd->agents.size();
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return allArrived ? kExitOk : kExitFailure;
  }
  std::printf("crowd:      %zu agents (seed %llu), %.1f s simulated (limit %.1f s)\n", crowd->agents.size(),
              static_cast<unsigned long long>(options.seed), crowd->simSeconds, crowd->timeLimitSeconds);
  std::printf("arrived:    %zu of %zu (%.1f %%); %zu blocked moves, %zu re-plans\n", arrived, crowd->agents.size(),
              100.0 * report["arrival_rate"].get<double>(), blocked, replans);
  std::printf("switching:  %.3f mean\n", report["mean_action_switching_frequency"].get<double>());
  std::printf("step time:  %.3f ms mean, %.3f ms max per 0.1 s step (%zu steps, wall clock)\n", stepMean, stepMax,
              steps.size());
  std::printf("trajectory: sha256 %s\n", report["trajectory_sha256"].get<std::string>().c_str());
  return allArrived ? kExitOk : kExitFailure;
}

int run(RunOptions options) {
  if (!std::isfinite(options.agent.heading)) return badInput("--heading is not valid; expected radians CCW from +x");
  if (!(options.agent.maxSeconds >= 0.0) || !std::isfinite(options.agent.maxSeconds))
    return badInput("--max-seconds is not valid; expected simulated seconds > 0 (0: from the plan's length)");
  if (options.replan != "on" && options.replan != "off")
    return badInput("--replan '" + options.replan + "' is not valid; expected on or off");
  if (!(options.agent.stuckSeconds > 0.0) || !std::isfinite(options.agent.stuckSeconds))
    return badInput("--stuck-seconds is not valid; expected simulated seconds > 0 (default 10)");
  if (!std::isfinite(options.agent.laneOffset))
    return badInput("--lane-offset is not valid; expected finite world units (0: the paper's path)");
  if (!(options.agent.radius > 0.0) || !std::isfinite(options.agent.radius))
    return badInput(
        "--radius is not valid; expected the agent's radius in world units > 0 (default: the level's "
        "baked robot radius)");
  if (!(options.agent.stuckRadius > 0.0) || !std::isfinite(options.agent.stuckRadius))
    return badInput("--stuck-radius is not valid; expected world units > 0 (default 1.25)");
  if (!(options.agent.safeDistance > 0.0) || !std::isfinite(options.agent.safeDistance))
    return badInput("--safe-distance is not valid; expected world units > 0 (D_sa, default 1.5)");
  if (options.agentStyle != "paper" && options.agentStyle != "tight")
    return badInput(
        "--agent '" + options.agentStyle +
        "' is not valid; expected paper (the paper's agent) or tight (corridors a few agent widths across)");
  if (options.agentStyle == "tight") {
    // Options given explicitly win (--hand-over is parsed into agent.handOver below).
    const AgentOptions given = options.agent;
    options.agent = withTightSpaces(given);
    if (options.subgoalToleranceOption->count() > 0) options.agent.subgoalTolerance = given.subgoalTolerance;
    if (options.lookAheadMarginOption->count() > 0) options.agent.lookAheadMargin = given.lookAheadMargin;
  }
  if (options.handOver == "nearest-reading") {
    options.agent.handOver = HandOverRule::NearestReading;
  } else if (options.handOver == "blocked-way") {
    options.agent.handOver = HandOverRule::BlockedWay;
  } else if (!options.handOver.empty()) {
    return badInput("--hand-over '" + options.handOver +
                    "' is not valid; expected nearest-reading (the paper's Figure 5) or blocked-way");
  }
  if (!(options.agent.subgoalTolerance >= 0.0) || !std::isfinite(options.agent.subgoalTolerance))
    return badInput("--subgoal-tolerance is not valid; expected world units >= 0 (default 1.5)");
  if (!(options.agent.lookAheadMargin >= 0.0) || !std::isfinite(options.agent.lookAheadMargin))
    return badInput("--look-ahead-margin is not valid; expected world units >= 0 (default 0.05)");
  if (!(options.agent.releaseMargin >= 0.0) || !std::isfinite(options.agent.releaseMargin))
    return badInput("--release-margin is not valid; expected world units >= 0 (0: the paper's Figure 5 rule)");
  if (!options.pngView.empty() && !(options.view = parseSceneView(options.pngView)))
    return badInput("--png-view '" + options.pngView +
                    "' is not valid; expected the world rectangle X0,Y0,X1,Y1 with X0 < X1 and Y0 < Y1, such as "
                    "420,600,540,670");
  options.agent.replan = options.replan == "on";
  if (options.obstacles < 0)
    return badInput("--obstacles " + std::to_string(options.obstacles) + " is not valid; expected a count >= 0");
  const auto size = parsePoint(options.obstacleSize);
  if (!size || !(size->x > 0.0) || !(size->y > 0.0))
    return badInput("--obstacle-size '" + options.obstacleSize +
                    "' is not valid; expected the box's width and height W,H in world units, both > 0, such as 2,2");
  if (options.pairs < 0)
    return badInput("--pairs " + std::to_string(options.pairs) + " is not valid; expected a count >= 1");
  if (options.agents < 1)
    return badInput("--agents " + std::to_string(options.agents) + " is not valid; expected at least 1");
  if (!(options.minLength >= 0.0) || !std::isfinite(options.minLength))
    return badInput("--min-length is not valid; expected a straight-line distance >= 0 in world units");
  const bool givenRoute = !options.from.empty() || !options.to.empty();
  const bool crowd = options.agents > 1;
  if (crowd && options.pairs > 0) return badInput("--agents and --pairs do not go together; give one of them");
  if ((crowd || options.pairs > 0) && givenRoute)
    return badInput(std::string(crowd ? "--agents" : "--pairs") +
                    " draws its own starts and goals; leave out --from and --to");
  if (options.workers < 1 || options.workers > NavWorldDef::kMaxDecisionWorkers)
    return badInput("--workers " + std::to_string(options.workers) + " is not valid; expected 1 to " +
                    std::to_string(NavWorldDef::kMaxDecisionWorkers));
  if (!crowd && (options.workers != 1 || options.stagger))
    return badInput("--workers and --stagger apply to --agents crowds; add --agents N");
  if (crowd && options.seedOption->count() == 0)
    return badInput("--agents " + std::to_string(options.agents) + " needs --seed S for its random starts and goals");
  if (crowd && options.obstacles > 0)
    return badInput("--obstacles drops boxes on single routes (--from/--to or --pairs), not on --agents crowds");
  if (!crowd && options.pairs == 0) {
    if (options.from.empty() || options.to.empty())
      return badInput(std::string(options.from.empty() ? "--from" : "--to") +
                      " is required for a single route (or draw routes with --pairs M, or a crowd with --agents N)");
    if (options.minLengthOption->count() > 0)
      return badInput("--min-length applies to --pairs and --agents routes, not to --from/--to");
  }
  Result<NavAsset> loaded = NavAsset::loadFile(options.level);
  if (!loaded) return badInput(loaded.message());
  auto asset = std::make_shared<const NavAsset>(std::move(*loaded));
  // The agents are the size the level was baked for, unless told otherwise.
  if (options.radiusOption->count() == 0) options.agent.radius = asset->alert().robotRadius;
  if (crowd) return runAgents(options, asset);
  if (options.pairs > 0) return runPairs(options, asset, *size);
  return runOneRoute(options, asset, *size);
}

const CommandRegistration registration{
    "run", "Drive NPCs across a baked level with the SA/OA policies (NavWorld), headless, with the Table 3-5 metrics",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<RunOptions>();
      sub.add_option("level", options->level, "Baked level (.nav, from sgrl bake)")->required();
      sub.add_option("--from", options->from, "Start, world coordinates X,Y (one route)");
      sub.add_option("--to", options->to, "Goal, world coordinates X,Y (one route)");
      sub.add_option("--heading", options->agent.heading, "Start heading, radians CCW from +x")->capture_default_str();
      options->radiusOption = sub.add_option(
          "--radius", options->agent.radius,
          "The agents' disk radius, world units (default: the robot radius the level was baked for, sgrl bake "
          "--robot-radius)");
      sub.add_option("--max-seconds", options->agent.maxSeconds,
                     "Simulated time limit in seconds (0: 60 + 8 s per world unit of the (longest) plan)")
          ->capture_default_str();
      sub.add_flag("--sa-only", options->agent.saOnly, "Drive with the SA policy alone (the paper's baseline)");
      sub.add_option("--replan", options->replan,
                     "on: a stuck agent (10 s without progress) plans again once from where it is; off: it stops, "
                     "as in the paper")
          ->capture_default_str();
      sub.add_option("--stuck-seconds", options->agent.stuckSeconds,
                     "Seconds without progress (getting 0.1 closer to the current subgoal, or leaving the "
                     "--stuck-radius of the place of the last progress) after which an agent is stuck (re-plans "
                     "once with --replan on, else stops)")
          ->capture_default_str();
      sub.add_option("--stuck-radius", options->agent.stuckRadius,
                     "World units an agent must get away from the place of its last progress for that to count "
                     "as progress (AgentDef::stuckRadius)")
          ->capture_default_str();
      sub.add_option("--lane-offset", options->agent.laneOffset,
                     "World units each intermediate subgoal is moved to the right of the direction of travel, "
                     "where the planning grid stays free (AgentDef::laneOffset; negative: left): crossing crowds "
                     "keep to lanes; 0 is the paper's path")
          ->capture_default_str();
      sub.add_option("--safe-distance", options->agent.safeDistance,
                     "D_sa, world units: the OA policy acts while the nearest sensor reading is below it (the "
                     "bundled OA policy was trained for 1.5, conventions 7.7)")
          ->capture_default_str();
      sub.add_option("--release-margin", options->agent.releaseMargin,
                     "OA, once acting, keeps acting until the nearest reading is D_sa + this (world units); 0 is "
                     "the paper's Figure 5 rule")
          ->capture_default_str();
      sub.add_option("--agent", options->agentStyle,
                     "paper: the paper's agent (AgentDef{}); tight: the options for corridors and doors a few "
                     "agent widths across (tightSpacesAgentDef(): --look-ahead with margin 0, --straighten, "
                     "--hold-course, --hand-over blocked-way, --subgoal-tolerance 0.5; options given explicitly win)")
          ->capture_default_str();
      sub.add_option(
          "--hand-over", options->handOver,
          "When OA may act: nearest-reading (the paper's Figure 5: while the nearest reading is below D_sa; the "
          "default) or blocked-way (only while, besides, the way straight to the subgoal is not clear for the "
          "robot's disk; ArbitrationSettings::handOver)");
      options->subgoalToleranceOption =
          sub.add_option("--subgoal-tolerance", options->agent.subgoalTolerance,
                         "World units: an intermediate subgoal is passed within this distance "
                         "(ArbitrationSettings::subgoalTolerance)")
              ->capture_default_str();
      sub.add_flag("--look-ahead", options->agent.lookAhead,
                   "Check each decision's whole move before taking it; take the policy's best clear action, or "
                   "turn on the spot when none is clear (AgentDef::lookAhead; off: the paper's agent)");
      sub.add_flag("--straighten", options->agent.straightenPlan,
                   "Drop the subgoals the agent can skip by going straight over free cells of the planning grid "
                   "(AgentDef::straightenPlan; off: every corner of the SSG path, as in the paper)");
      sub.add_flag("--hold-course", options->agent.holdCourse,
                   "Drive straight on instead of the SA policy's turn when the straight course already passes the "
                   "current subgoal within its tolerance over free cells of the planning grid (AgentDef::holdCourse; "
                   "off: the policy chooses every action, as in the paper)");
      options->lookAheadMarginOption =
          sub.add_option("--look-ahead-margin", options->agent.lookAheadMargin,
                         "World units of clearance --look-ahead keeps (AgentDef::lookAheadMargin)")
              ->capture_default_str();
      sub.add_option("--obstacles", options->obstacles,
                     "Drop up to K boxes on the planned subgoal sequence after planning (Figure 7): each on a segment "
                     "long enough to keep it 1.5 units clear of the segment's ends (the subgoals), the start and the "
                     "goal, where the map leaves a passage two robot diameters wide beside it")
          ->capture_default_str();
      sub.add_option("--obstacle-size", options->obstacleSize, "Width and height W,H of the boxes, world units")
          ->capture_default_str();
      options->seedOption =
          sub.add_option("--seed", options->seed, "Seed of the boxes' places, the --pairs routes and the --agents")
              ->capture_default_str();
      sub.add_option("--pairs", options->pairs,
                     "Instead of --from/--to: M seeded start-goal pairs on the largest connected region, run one "
                     "after the other, each in a fresh world; per-route rows and a summary");
      options->minLengthOption = sub.add_option(
          "--min-length", options->minLength,
          "Least straight-line distance between a drawn start and goal, world units (--pairs: default 0; --agents: "
          "default half the extent of the largest connected region)");
      sub.add_option("--agents", options->agents,
                     "N agents at once in one world (N > 1 needs --seed): seeded starts, goals far from them, "
                     "stepped together; arrival, blocked moves, switching and the wall time per 0.1 s step")
          ->capture_default_str();
      sub.add_option("--workers", options->workers,
                     "--agents: threads for the decision phase (NavWorldDef::decisionWorkers; same results for any "
                     "count)")
          ->capture_default_str();
      sub.add_flag("--stagger", options->stagger,
                   "--agents: spread the agents' decisions over the fixed steps (NavWorldDef::staggerDecisions)");
      sub.add_flag("--json", options->json, "Print the report as JSON (progress, if any, goes to stderr)");
      sub.add_option("--trajectory", options->trajectoryPath,
                     "Write the trajectory as CSV (t,x,y,theta per 0.1 s; with a route or agent column first for "
                     "--pairs and --agents)");
      sub.add_option("--png", options->pngPath,
                     "Write the Figure 6/7 picture: map, alert areas, boxes, SSG paths (blue), trajectories (black), "
                     "goals (red rings); every route of --pairs or --agents in one picture");
      sub.add_option("--html", options->htmlPath,
                     "Write a self-contained HTML replay of the run (the sgrl serve page with the frames embedded; "
                     "opens from disk, no server): every route of --pairs or --agents plays at once");
      sub.add_option("--png-view", options->pngView,
                     "The world rectangle X0,Y0,X1,Y1 the --png picture shows (default the whole map), drawn "
                     "about 1400 pixels across: a close-up of a detour round a box");
      sub.footer(
          "Exit status: 0 when every agent arrives, 1 when one does not (stuck, or out of time), 2 on bad input.\n"
          "Examples: sgrl run office.nav --from 3.5,3.5 --to 46.5,46.5 --obstacles 3 --seed 1 --png run.png\n"
          "          sgrl run office.nav --pairs 20 --min-length 20 --seed 1 --json\n"
          "          sgrl run office.nav --agents 50 --seed 1");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
