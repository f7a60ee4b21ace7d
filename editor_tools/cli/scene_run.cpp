#include "scene_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "point_text.h"
#include "route_pairs.h"

#include "sgrl/portable_math.h"

namespace sgrl::cli {
namespace {

/// Appends the exact bytes of a double (little-endian on every supported target).
void appendBytes(std::string& bytes, double value) {
  char raw[sizeof value];
  std::memcpy(raw, &value, sizeof value);
  bytes.append(raw, sizeof raw);
}

void appendPose(std::string& bytes, const RobotPose& pose) {
  appendBytes(bytes, pose.x);
  appendBytes(bytes, pose.y);
  appendBytes(bytes, pose.theta);
}

std::vector<Vec2> planPoints(Vec2 from, const AgentState& state) {
  std::vector<Vec2> points{from};
  points.insert(points.end(), state.subgoals.begin(), state.subgoals.end());
  return points;
}

}  // namespace

AgentDef agentDef(const AgentOptions& options, Vec2 from) {
  AgentDef def;
  def.pose = {from.x, from.y, options.heading};
  def.robot.radius = options.radius;
  def.useObstacleAvoidance = !options.saOnly;
  def.replanWhenStuck = options.replan;
  def.arbitration.releaseMargin = options.releaseMargin;
  def.arbitration.safeDistance = options.safeDistance;
  def.stuckSeconds = options.stuckSeconds;
  def.stuckRadius = options.stuckRadius;
  def.laneOffset = options.laneOffset;
  def.arbitration.handOver = options.handOver;
  def.arbitration.subgoalTolerance = options.subgoalTolerance;
  def.lookAhead = options.lookAhead;
  def.straightenPlan = options.straightenPlan;
  def.holdCourse = options.holdCourse;
  def.lookAheadMargin = options.lookAheadMargin;
  return def;
}

double defaultTimeLimit(double pathLength) { return 60.0 + 8.0 * pathLength; }

AgentOptions withTightSpaces(AgentOptions base) {
  const AgentDef tight = tightSpacesAgentDef();
  base.lookAhead = tight.lookAhead;
  base.lookAheadMargin = tight.lookAheadMargin;
  base.straightenPlan = tight.straightenPlan;
  base.holdCourse = tight.holdCourse;
  base.handOver = tight.arbitration.handOver;
  base.subgoalTolerance = tight.arbitration.subgoalTolerance;
  return base;
}

bool placeObstacle(NavWorld& world, const tools::DroppedBox& box, bool replan) {
  const ObstaclePlanning planning = replan ? ObstaclePlanning::Repair : ObstaclePlanning::SensedOnly;
  return world.addObstacle(BoxShape{box.halfWidth, box.halfHeight}, Placement{box.centre, 0.0}, planning).ok();
}

double RouteRun::switchingFrequency() const {
  return final.decisions > 0 ? static_cast<double>(final.actionChanges) / static_cast<double>(final.decisions) : 0.0;
}

double RouteRun::avoidingShare() const {
  return final.decisions > 0 ? static_cast<double>(final.avoidingDecisions) / static_cast<double>(final.decisions)
                             : 0.0;
}

Result<RouteRun> runRoute(const std::shared_ptr<const NavAsset>& asset, const RouteSpec& spec) {
  Result<NavWorld> created = NavWorld::create(asset);
  if (!created) return created.error();
  NavWorld& world = *created;
  Result<AgentId> agent = world.addAgent(agentDef(spec.agent, spec.from));
  if (!agent) return Error{"--from " + pointText(spec.from) + ": " + agent.message()};
  Result<GoalPlan> plan = world.setGoal(*agent, spec.to);
  if (!plan) return Error{"--to " + pointText(spec.to) + ": " + plan.message()};

  RouteRun run;
  run.plan = *plan;
  AgentState state = *world.agent(*agent);
  run.planPoints = planPoints(spec.from, state);
  run.boxes = tools::dropBoxesOnPlan(asset->grid(), run.planPoints, spec.obstacles, [&](const tools::DroppedBox& box) {
    return placeObstacle(world, box, spec.agent.replan);
  });

  run.timeLimitSeconds = spec.agent.maxSeconds > 0.0 ? spec.agent.maxSeconds : defaultTimeLimit(plan->pathLength);
  run.poses.push_back(state.pose);
  appendPose(run.trajectoryBytes, state.pose);
  while (state.status == AgentStatus::Moving && world.simulatedSeconds() < run.timeLimitSeconds) {
    if (Result<NavStepInfo> stepped = world.step(world.def().fixedStepSeconds); !stepped) return stepped.error();
    const AgentState next = *world.agent(*agent);
    run.trajectoryLength += portableHypot(next.pose.x - state.pose.x, next.pose.y - state.pose.y);
    state = next;
    run.poses.push_back(state.pose);
    appendPose(run.trajectoryBytes, state.pose);
  }
  run.final = std::move(state);
  run.simSeconds = world.simulatedSeconds();
  return run;
}

Result<CrowdRun> runCrowd(const std::shared_ptr<const NavAsset>& asset, const CrowdSpec& spec,
                          const std::function<void(const std::string&)>& progress) {
  Result<NavWorld> created = NavWorld::create(asset, spec.world);
  if (!created) return created.error();
  NavWorld& world = *created;
  const Grid& planning = asset->planningGrid();
  std::vector<Cell> component = cellsThatFit(largestComponent(planning), asset->distanceMap(), spec.agent.radius);
  const double componentSpan = RoutePairDraws(planning, component, 0.0, 0).span();
  const double minLength = spec.minLength > 0.0 ? spec.minLength : 0.5 * componentSpan;
  RoutePairDraws draws(planning, std::move(component), minLength, spec.seed);

  CrowdRun crowd;
  std::vector<AgentId> ids;
  std::vector<Vec2> goals;
  // Each agent needs a start clear of the others; a crowded level gets this many tries per agent.
  constexpr int kDrawsPerAgent = 100;
  for (int draw = 0; static_cast<int>(ids.size()) < spec.agents; ++draw) {
    if (draw >= kDrawsPerAgent * spec.agents)
      return Error{"--agents " + std::to_string(spec.agents) + ": found room for only " + std::to_string(ids.size()) +
                   " agents that do not overlap in " + std::to_string(draw) + " draws; lower --agents"};
    Result<RoutePair> pair = draws.next();
    if (!pair) return pair.error();
    Result<AgentId> agent = world.addAgent(agentDef(spec.agent, pair->from));
    if (!agent) continue;  // overlaps an agent already there: draw again
    ids.push_back(*agent);
    goals.push_back(pair->to);
  }
  double longestPlan = 0.0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec2 from{world.agent(ids[i])->pose.x, world.agent(ids[i])->pose.y};
    Result<GoalPlan> plan = world.setGoal(ids[i], goals[i]);
    if (!plan) return plan.error();
    RouteRun run;
    run.plan = *plan;
    run.final = *world.agent(ids[i]);
    run.planPoints = planPoints(from, run.final);
    if (spec.keepTrajectories) run.poses.push_back(run.final.pose);
    longestPlan = std::max(longestPlan, plan->pathLength);
    crowd.agents.push_back(std::move(run));
  }
  crowd.timeLimitSeconds = spec.agent.maxSeconds > 0.0 ? spec.agent.maxSeconds : defaultTimeLimit(longestPlan);
  for (const RouteRun& run : crowd.agents) appendPose(crowd.trajectoryBytes, run.final.pose);

  const auto anyMoving = [&] {
    return std::any_of(crowd.agents.begin(), crowd.agents.end(),
                       [](const RouteRun& run) { return run.final.status == AgentStatus::Moving; });
  };
  double nextProgress = 10.0;
  while (anyMoving() && world.simulatedSeconds() < crowd.timeLimitSeconds) {
    const auto t0 = std::chrono::steady_clock::now();
    if (Result<NavStepInfo> stepped = world.step(world.def().fixedStepSeconds); !stepped) return stepped.error();
    crowd.stepMilliseconds.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::size_t arrived = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      RouteRun& run = crowd.agents[i];
      AgentState next = *world.agent(ids[i]);
      run.trajectoryLength += portableHypot(next.pose.x - run.final.pose.x, next.pose.y - run.final.pose.y);
      run.final = std::move(next);
      appendPose(crowd.trajectoryBytes, run.final.pose);
      if (spec.keepTrajectories) run.poses.push_back(run.final.pose);
      arrived += run.arrived() ? 1 : 0;
    }
    if (progress && world.simulatedSeconds() >= nextProgress) {
      progress(std::to_string(static_cast<int>(world.simulatedSeconds())) + " s simulated, " + std::to_string(arrived) +
               " of " + std::to_string(ids.size()) + " arrived");
      nextProgress += 10.0;
    }
  }
  crowd.simSeconds = world.simulatedSeconds();
  for (RouteRun& run : crowd.agents) {
    run.simSeconds = crowd.simSeconds;
    run.timeLimitSeconds = crowd.timeLimitSeconds;
  }
  return crowd;
}

}  // namespace sgrl::cli
