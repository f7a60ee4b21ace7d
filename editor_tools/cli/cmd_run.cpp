// `sgrl run level.nav --from X,Y --to X,Y`: one NPC driven across a baked level by a
// NavWorld, headless, with the paper's Table 3-5 metrics (conventions 9.1).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bake/sha256.h"
#include "command.h"
#include "h_time.h"
#include "point_text.h"
#include "render/atomic_file.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"

namespace sgrl::cli {
namespace {

struct RunOptions {
  std::string level;
  std::string from;
  std::string to;
  double heading = 0.0;
  double maxSeconds = 0.0;
  bool saOnly = false;
  std::string replan = "on";
  bool json = false;
  std::string trajectoryPath;
};

/// The default time limit: generous for the plan's length at the slowest speed (0.25
/// units/s on arcs), plus a minute.
double defaultTimeLimit(double pathLength) { return 60.0 + 8.0 * pathLength; }

/// Appends the exact bytes of a double (little-endian on every supported target).
void appendBytes(std::string& bytes, double value) {
  char raw[sizeof value];
  std::memcpy(raw, &value, sizeof value);
  bytes.append(raw, sizeof raw);
}

int run(const RunOptions& options) {
  const auto from = parsePoint(options.from);
  if (!from)
    return badInput("--from '" + options.from + "' is not valid; expected world coordinates X,Y such as 3.5,3.5");
  const auto to = parsePoint(options.to);
  if (!to) return badInput("--to '" + options.to + "' is not valid; expected world coordinates X,Y such as 46.5,46.5");
  if (!std::isfinite(options.heading)) return badInput("--heading is not valid; expected radians CCW from +x");
  if (!(options.maxSeconds >= 0.0) || !std::isfinite(options.maxSeconds))
    return badInput("--max-seconds is not valid; expected simulated seconds > 0 (0: from the plan's length)");
  if (options.replan != "on" && options.replan != "off")
    return badInput("--replan '" + options.replan + "' is not valid; expected on or off");
  Result<NavAsset> loaded = NavAsset::loadFile(options.level);
  if (!loaded) return badInput(loaded.message());
  auto asset = std::make_shared<const NavAsset>(std::move(*loaded));
  Result<NavWorld> created = NavWorld::create(asset);
  if (!created) return badInput(options.level + ": " + created.message());
  NavWorld& world = *created;

  AgentDef def;
  def.pose = {from->x, from->y, options.heading};
  def.useObstacleAvoidance = !options.saOnly;
  def.replanWhenStuck = options.replan == "on";
  Result<AgentId> agent = world.addAgent(def);
  if (!agent) return badInput("--from " + options.from + ": " + agent.message());
  Result<GoalPlan> plan = world.setGoal(*agent, *to);
  if (!plan) return badInput("--to " + options.to + ": " + plan.message());

  // The SSG path (conventions 4.5) between the same cells, and the H-time of its query.
  const Grid& planning = asset->planningGrid();
  const Cell startCell = planning.worldToCell(*from), goalCell = planning.worldToCell(*to);
  NavQueryWorkspace workspace;
  GridPath ssg;
  const int snapRadius = world.def().snapRadius;
  (void)asset->findPath(startCell, goalCell, workspace, ssg, snapRadius);  // also warms the workspace
  GridPath timed;
  const HTime hTime = measureHTime([&] { (void)asset->findPath(startCell, goalCell, workspace, timed, snapRadius); });
  const double hTimeUs = hTime.medianMicroseconds;

  const double limit = options.maxSeconds > 0.0 ? options.maxSeconds : defaultTimeLimit(plan->pathLength);
  std::string trajectoryBytes;
  std::string trajectoryCsv = "t,x,y,theta\n";
  double trajectoryLength = 0.0;
  AgentState state = *world.agent(*agent);
  const auto record = [&](const AgentState& s) {
    appendBytes(trajectoryBytes, s.pose.x);
    appendBytes(trajectoryBytes, s.pose.y);
    appendBytes(trajectoryBytes, s.pose.theta);
    char line[128];
    std::snprintf(line, sizeof line, "%.1f,%.17g,%.17g,%.17g\n", world.simulatedSeconds(), s.pose.x, s.pose.y,
                  s.pose.theta);
    trajectoryCsv += line;
  };
  record(state);
  const bool verbose = !options.json;
  if (verbose)
    std::printf("plan:       %zu subgoals, %.3f world units%s%s\n", plan->subgoalCount, plan->pathLength,
                plan->startSnapped ? " (start snapped)" : "", plan->goalSnapped ? " (goal snapped)" : "");
  while (state.status == AgentStatus::Moving && world.simulatedSeconds() < limit) {
    if (Result<NavStepInfo> stepped = world.step(world.def().fixedStepSeconds); !stepped)
      return badInput(stepped.message());
    const AgentState next = *world.agent(*agent);
    trajectoryLength += std::hypot(next.pose.x - state.pose.x, next.pose.y - state.pose.y);
    state = next;
    record(state);
  }

  if (!options.trajectoryPath.empty()) {
    if (Status written = tools::writeFileAtomically(options.trajectoryPath, trajectoryCsv); !written)
      return badInput(written.message());
  }
  const double ssgLength = ssg.found() ? ssg.length * planning.cellSize() : 0.0;
  const double switching =
      state.decisions > 0 ? static_cast<double>(state.actionChanges) / static_cast<double>(state.decisions) : 0.0;
  nlohmann::ordered_json report;
  report["level"] = options.level;
  report["from"] = {from->x, from->y};
  report["to"] = {to->x, to->y};
  report["status"] = agentStatusName(state.status);
  report["arrived"] = state.status == AgentStatus::Arrived;
  report["collisions"] = state.blockedMoves;  // blocked moves: a NavWorld agent never overlaps anything
  report["obstacles_placed"] = 0;
  report["sim_seconds"] = world.simulatedSeconds();
  report["time_limit_seconds"] = limit;
  report["decisions"] = state.decisions;
  report["trajectory_length"] = trajectoryLength;
  report["ssg_path_length"] = ssgLength;
  report["length_ratio"] = ssgLength > 0.0 ? trajectoryLength / ssgLength : 0.0;
  report["action_switching_frequency"] = switching;
  report["h_time_us"] = hTimeUs;
  report["replans"] = state.replans;
  report["trajectory_sha256"] = tools::sha256Hex(trajectoryBytes);
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::printf("result:     %s after %.1f s (limit %.1f s), %zu decisions, %zu blocked moves, %zu re-plans\n",
                agentStatusName(state.status), world.simulatedSeconds(), limit, state.decisions, state.blockedMoves,
                state.replans);
    std::printf("length:     trajectory %.3f, SSG path %.3f world units (ratio %.3f)\n", trajectoryLength, ssgLength,
                report["length_ratio"].get<double>());
    std::printf("switching:  %.3f (%zu changes in %zu decisions)\n", switching, state.actionChanges, state.decisions);
    std::printf("H-time:     %.2f us (median of %zu queries)\n", hTimeUs, hTime.queries);
    std::printf("trajectory: sha256 %s\n", report["trajectory_sha256"].get<std::string>().c_str());
  }
  return state.status == AgentStatus::Arrived ? kExitOk : kExitFailure;
}

const CommandRegistration registration{
    "run", "Drive an NPC across a baked level with the SA/OA policies (NavWorld), headless, with the Table 3-5 metrics",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<RunOptions>();
      sub.add_option("level", options->level, "Baked level (.nav, from sgrl bake)")->required();
      sub.add_option("--from", options->from, "Start, world coordinates X,Y")->required();
      sub.add_option("--to", options->to, "Goal, world coordinates X,Y")->required();
      sub.add_option("--heading", options->heading, "Start heading, radians CCW from +x")->capture_default_str();
      sub.add_option("--max-seconds", options->maxSeconds,
                     "Simulated time limit in seconds (0: 60 + 8 s per world unit of the plan)")
          ->capture_default_str();
      sub.add_flag("--sa-only", options->saOnly, "Drive with the SA policy alone (the paper's baseline)");
      sub.add_option("--replan", options->replan,
                     "on: a stuck agent (10 s without progress) plans again once from where it is; off: it stops, "
                     "as in the paper")
          ->capture_default_str();
      sub.add_flag("--json", options->json, "Print the report as JSON");
      sub.add_option("--trajectory", options->trajectoryPath, "Write the trajectory as CSV (t,x,y,theta per 0.1 s)");
      sub.footer(
          "Exit status: 0 when the agent arrives, 1 when it does not (stuck, or out of time), 2 on bad input.\n"
          "Example: sgrl run office.nav --from 3.5,3.5 --to 46.5,46.5");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
