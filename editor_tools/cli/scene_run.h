#pragma once
// The scenes `sgrl run` drives (conventions 9.1, 9.3): one NPC on one route in a fresh
// NavWorld, with boxes dropped on its plan after planning; or a crowd of NPCs stepped
// together in one world. Headless and deterministic: the same asset and spec give the same
// trajectory bytes.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "sgrl/result.h"
#include "train/obstacle_drop.h"

namespace sgrl::cli {

/// The time limit when none is given: generous for a plan of pathLength world units at
/// the slowest speed (0.25 units/s on arcs), plus a minute.
double defaultTimeLimit(double pathLength);

/// Adds one dropped box to the world (axis aligned, after planning: agents keep their plans,
/// paper Figure 7); with replan, also into planning (ObstaclePlanning::Repair) so that a
/// stuck agent's re-plan goes around it. False when the world refuses it (it would
/// overlap an agent).
bool placeObstacle(NavWorld& world, const tools::DroppedBox& box, bool replan);

struct AgentOptions {
  /// The agent's disk radius, world units, > 0 (sgrl run: the level's baked robot radius
  /// unless --radius is given).
  double radius = RobotSettings{}.radius;
  double heading = 0.0;     ///< start heading, radians CCW from +x
  bool saOnly = false;      ///< drive with the SA policy alone
  bool replan = true;       ///< a stuck agent plans again once
  double maxSeconds = 0.0;  ///< simulated seconds; 0: defaultTimeLimit of the (longest) plan
  /// ArbitrationSettings::releaseMargin, world units (0: the paper's Figure 5 rule).
  double releaseMargin = ArbitrationSettings{}.releaseMargin;
  /// ArbitrationSettings::safeDistance (D_sa), world units: OA acts while S_min is below it.
  double safeDistance = ArbitrationSettings{}.safeDistance;
  double stuckSeconds = AgentDef{}.stuckSeconds;                     ///< AgentDef::stuckSeconds
  double stuckRadius = AgentDef{}.stuckRadius;                       ///< AgentDef::stuckRadius
  double laneOffset = AgentDef{}.laneOffset;                         ///< AgentDef::laneOffset
  HandOverRule handOver = ArbitrationSettings{}.handOver;            ///< ArbitrationSettings::handOver
  double subgoalTolerance = ArbitrationSettings{}.subgoalTolerance;  ///< ArbitrationSettings::subgoalTolerance
  bool lookAhead = AgentDef{}.lookAhead;                             ///< AgentDef::lookAhead
  bool straightenPlan = AgentDef{}.straightenPlan;                   ///< AgentDef::straightenPlan
  bool holdCourse = AgentDef{}.holdCourse;                           ///< AgentDef::holdCourse
  double lookAheadMargin = AgentDef{}.lookAheadMargin;               ///< AgentDef::lookAheadMargin
};

/// base with the options of tightSpacesAgentDef() (look-ahead, straightened plans, held
/// courses, the blocked-way hand-over, subgoal tolerance): `sgrl run --agent tight` and the evaluation
/// routes of `sgrl bake --train-policies` drive with it.
AgentOptions withTightSpaces(AgentOptions base);

/// The NPC that options describe, at from (world units) with options.heading.
AgentDef agentDef(const AgentOptions& options, Vec2 from);

struct RouteSpec {
  Vec2 from{};
  Vec2 to{};
  AgentOptions agent;
  tools::ObstacleDropSettings obstacles;  ///< count 0: none dropped
};

struct RouteRun {
  GoalPlan plan;
  std::vector<Vec2> planPoints;  ///< the start, then the subgoal sequence (the goal last), world units
  std::vector<tools::DroppedBox> boxes;
  AgentState final;
  std::vector<RobotPose> poses;   ///< the start, then the pose after every fixed step
  std::string trajectoryBytes;    ///< x, y, theta of every pose as exact doubles
  double trajectoryLength = 0.0;  ///< world units
  double simSeconds = 0.0;
  double timeLimitSeconds = 0.0;
  bool arrived() const { return final.status == AgentStatus::Arrived; }
  double switchingFrequency() const;
  /// Share of the decisions the OA policy took (0 with none).
  double avoidingShare() const;
};

/// Runs one route in a fresh world on asset. Errors name the option: "--from ..." when the
/// start pose is refused, "--to ..." when setGoal fails.
Result<RouteRun> runRoute(const std::shared_ptr<const NavAsset>& asset, const RouteSpec& spec);

struct CrowdSpec {
  int agents = 1;  ///< >= 1
  /// Least straight-line distance of each agent's goal from its start, world units, >= 0;
  /// 0: half the extent of the largest connected region, so that routes cross the level.
  double minLength = 0.0;
  std::uint64_t seed = 0;
  AgentOptions agent;
  bool keepTrajectories = false;  ///< record every agent's positions (for a picture or CSV)
  NavWorldDef world;              ///< decision workers, staggering
};

struct CrowdRun {
  std::vector<RouteRun> agents;  ///< per agent: plan, final state, trajectory (poses if kept)
  std::string trajectoryBytes;   ///< every agent's x, y, theta, in slot order, after each fixed step
  double simSeconds = 0.0;
  double timeLimitSeconds = 0.0;
  std::vector<double> stepMilliseconds;  ///< wall time of each fixed step
};

/// Adds spec.agents agents with seeded starts and goals (RoutePairDraws on the largest
/// component; a start that overlaps an agent already there is drawn again) and steps them
/// together until none moves or the time limit. progress(line) is called now and then.
Result<CrowdRun> runCrowd(const std::shared_ptr<const NavAsset>& asset, const CrowdSpec& spec,
                          const std::function<void(const std::string&)>& progress);

}  // namespace sgrl::cli
