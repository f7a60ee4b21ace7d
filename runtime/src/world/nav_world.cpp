// NavWorld: agents, obstacles and the fixed-step loop over one baked level (nav_world.h).
#include "sgrl/nav_world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "policy/local_decision.h"
#include "sgrl/detail/message_number.h"
#include "sgrl/portable_math.h"
#include "sgrl/sensors.h"
#include "world/decision_workers.h"
#include "world/planning_overlay.h"
#include "world/segment_clearance.h"
#include "world/shape_cells.h"

namespace sgrl {

namespace detail {

struct AgentSlot {
  std::uint16_t generation = 0;
  bool alive = false;
  AgentDef def;
  DecisionParts parts;
  BodyId body;
  RobotPose pose;
  RobotPose previousPose;
  std::optional<Action> action;
  MdpKind mdp = MdpKind::SubgoalApproaching;
  AgentStatus status = AgentStatus::Idle;
  bool hasGoal = false;
  Vec2 requestedGoal{};  ///< as setGoal was given it (teleport plans to it again)
  Vec2 goal{};           ///< the point driven to (snapped if it had to be)
  std::vector<Vec2> subgoals;
  std::size_t subgoalIndex = 0;
  int stepsPerDecision = 5;
  int stepsUntilDecision = 0;  ///< 0: decide at the next fixed step
  /// Actions whose move from the current pose was refused (detail::actionBit); cleared
  /// when the agent moves.
  std::uint8_t refusedActions = 0;
  /// After a stuck re-plan: turning on the spot towards the current subgoal of the new
  /// plan, instead of deciding (see AgentDef::replanWhenStuck).
  bool turningInPlace = false;
  /// The world heading the turn on the spot ends at (AgentDef::lookAhead's escape); none:
  /// facing the current subgoal.
  std::optional<double> turnHeading;
  /// A decision was taken in this fixed step's decision phase and is not yet counted
  /// (the move phase may still replace its action: AgentDef::lookAhead).
  bool decisionPending = false;
  std::optional<Action> actionBeforeDecision;
  bool turnedSinceDecision = false;  ///< the last thing done was a turn on the spot
  std::size_t decisions = 0;
  std::size_t actionChanges = 0;
  std::size_t avoidingDecisions = 0;
  std::size_t blockedMoves = 0;
  std::int64_t movedInCall = -1;  ///< the step() call in which the pose last changed
  // Stuck detection (AgentDef::stuckSeconds): the closest approach to the current
  // subgoal, and where the agent was at its last progress.
  std::size_t progressSubgoal = 0;
  double closestApproach = std::numeric_limits<double>::infinity();
  Vec2 progressPlace{};
  double secondsWithoutProgress = 0.0;
  bool replannedSinceProgress = false;
  std::size_t replans = 0;
};

struct ObstacleSlot {
  std::uint16_t generation = 0;
  bool alive = false;
  BodyId body;
  ObstaclePlanning planning = ObstaclePlanning::SensedOnly;
  ObstacleShape shape;         ///< kept for Repair: its cells follow a move
  std::vector<CellRun> cells;  ///< Repair: the cells it covers now
};

struct NavWorldState {
  std::shared_ptr<const NavAsset> asset;
  NavWorldDef def;
  std::uint16_t tag = 0;
  PhysicsScene scene;
  RangeSensors sensors;
  NavQueryWorkspace query;
  GridPath path;
  std::vector<AgentSlot> agents;
  std::vector<std::uint32_t> freeAgents;  ///< LIFO: the most recently freed slot is reused first
  std::size_t agentCount = 0;
  std::vector<ObstacleSlot> obstacles;
  std::vector<std::uint32_t> freeObstacles;
  std::size_t obstacleCount = 0;
  PlanningOverlay planning;  ///< Repair obstacles in the distance map and graph
  std::int64_t fixedStepNanoseconds = 0;
  std::int64_t accumulatedNanoseconds = 0;
  std::int64_t fixedStepsRun = 0;
  std::int64_t stepCalls = 0;
  std::vector<NavEvent> events;
  std::vector<NavEvent> pendingEvents;  ///< raised between steps (setGoal), sent with the next step
  std::vector<AgentId> moved;
  std::unique_ptr<DecisionWorkers> workers;  ///< null with one decision worker (the caller)

  NavWorldState(std::shared_ptr<const NavAsset> a, const NavWorldDef& d, RangeSensors s)
      : asset(std::move(a)), def(d), scene(asset->grid()), sensors(std::move(s)) {}
};

}  // namespace detail

namespace {

using detail::AgentSlot;
using detail::CellRun;
using detail::coveredCells;
using detail::NavWorldState;
using detail::ObstacleSlot;

std::uint16_t nextWorldTag() {
  static std::atomic<std::uint32_t> counter{0};
  // 1..65535, then around again (a handle kept across 65535 worlds could alias: documented).
  return static_cast<std::uint16_t>(counter.fetch_add(1, std::memory_order_relaxed) % 65535u + 1u);
}

std::string number(double value) { return detail::messageNumber(value); }

const char* bodyKindName(BodyKind kind) {
  switch (kind) {
    case BodyKind::Map: return "the map";
    case BodyKind::Boundary: return "the map boundary";
    case BodyKind::Obstacle: return "an obstacle";
    case BodyKind::Agent: return "another agent";
  }
  return "something";
}

Error staleAgent(const char* call) {
  return Error{std::string("NavWorld::") + call +
                   ": the agent handle is null, removed or of another world; use the AgentId that addAgent "
                   "returned and check isValid",
               ErrorCode::StaleHandle};
}

Error staleObstacle(const char* call) {
  return Error{std::string("NavWorld::") + call +
                   ": the obstacle handle is null, removed or of another world; use the ObstacleId that "
                   "addObstacle returned and check isValid",
               ErrorCode::StaleHandle};
}

/// The live slot a handle names, or null for a null, stale or other world's handle.
template <class Slots, class Id>
auto liveSlot(Slots& slots, std::uint16_t tag, Id id) -> decltype(&slots[0]) {
  if (id.isNull() || id.world != tag || id.index1 > slots.size()) return nullptr;
  auto& slot = slots[id.index1 - 1];
  return slot.alive && slot.generation == id.generation ? &slot : nullptr;
}

/// Takes a slot from the free list or appends one; the slot's generation is already bumped.
template <class Slot>
std::uint32_t takeSlot(std::vector<Slot>& slots, std::vector<std::uint32_t>& freeList) {
  if (!freeList.empty()) {
    const std::uint32_t index = freeList.back();
    freeList.pop_back();
    return index;
  }
  slots.emplace_back();
  return static_cast<std::uint32_t>(slots.size() - 1);
}

/// An event of agent, at its current subgoal index.
NavEvent eventOf(NavEventKind kind, const AgentSlot& agent, AgentId id) {
  NavEvent event;
  event.kind = kind;
  event.agent = id;
  event.userData = agent.def.userData;
  event.subgoalIndex = agent.subgoalIndex;
  return event;
}

double distanceBetween(const RobotPose& pose, Vec2 p) { return portableHypot(p.x - pose.x, p.y - pose.y); }

/// Passes every subgoal the agent is within tolerance of (several at once if so),
/// recording SubgoalReached / GoalReached events.
void passReachedSubgoals(AgentSlot& agent, AgentId id, std::vector<NavEvent>& events) {
  while (agent.subgoalIndex < agent.subgoals.size()) {
    const bool isFinal = agent.subgoalIndex + 1 == agent.subgoals.size();
    if (!subgoalReached(distanceBetween(agent.pose, agent.subgoals[agent.subgoalIndex]), isFinal,
                        agent.def.arbitration))
      return;
    events.push_back(eventOf(isFinal ? NavEventKind::GoalReached : NavEventKind::SubgoalReached, agent, id));
    ++agent.subgoalIndex;
  }
  agent.status = AgentStatus::Arrived;
  agent.action.reset();
}

double remainingDistance(const AgentSlot& agent) {
  if (agent.subgoalIndex >= agent.subgoals.size()) return 0.0;
  double total = distanceBetween(agent.pose, agent.subgoals[agent.subgoalIndex]);
  for (std::size_t i = agent.subgoalIndex + 1; i < agent.subgoals.size(); ++i)
    total +=
        portableHypot(agent.subgoals[i].x - agent.subgoals[i - 1].x, agent.subgoals[i].y - agent.subgoals[i - 1].y);
  return total;
}

/// The planning grid plans are made on now: with the Repair obstacles once there were any.
const Grid& currentPlanningGrid(const NavWorldState& w) {
  const Grid* repaired = w.planning.planningGrid();
  return repaired ? *repaired : w.asset->planningGrid();
}

/// Forgets the events still queued for the next step about agent (it was removed, or
/// got a new goal, so they no longer describe it).
void dropQueuedEvents(NavWorldState& w, AgentId id) {
  w.pendingEvents.erase(
      std::remove_if(w.pendingEvents.begin(), w.pendingEvents.end(), [&](const NavEvent& e) { return e.agent == id; }),
      w.pendingEvents.end());
}

/// Checks an agent's settings against the world; the fixed step count of a decision.
Result<int> stepsPerDecision(const AgentDef& def, const NavWorldDef& world) {
  if (Status s = def.robot.validate(); !s) return Error{"NavWorld::addAgent: AgentDef.robot: " + s.message()};
  if (Status s = def.arbitration.validate(); !s)
    return Error{"NavWorld::addAgent: AgentDef.arbitration: " + s.message()};
  if (!std::isfinite(def.pose.x) || !std::isfinite(def.pose.y) || !std::isfinite(def.pose.theta))
    return Error{"NavWorld::addAgent: AgentDef.pose is not finite; give world coordinates and a heading in radians"};
  if (!(std::isfinite(def.stuckSeconds) && def.stuckSeconds > 0.0))
    return Error{"NavWorld::addAgent: AgentDef.stuckSeconds is " + number(def.stuckSeconds) +
                 "; expected seconds > 0 (default 10)"};
  if (!std::isfinite(def.laneOffset))
    return Error{"NavWorld::addAgent: AgentDef.laneOffset is " + number(def.laneOffset) +
                 "; expected finite world units (0: the plan's own subgoals, > 0 keep right, < 0 keep left)"};
  if (!(std::isfinite(def.stuckRadius) && def.stuckRadius > 0.0))
    return Error{"NavWorld::addAgent: AgentDef.stuckRadius is " + number(def.stuckRadius) +
                 "; expected world units > 0 (default 1.25)"};
  if (!(std::isfinite(def.lookAheadMargin) && def.lookAheadMargin >= 0.0))
    return Error{"NavWorld::addAgent: AgentDef.lookAheadMargin is " + number(def.lookAheadMargin) +
                 "; expected world units >= 0 (default 0.05)"};
  const double ratio = def.robot.decisionInterval / world.fixedStepSeconds;
  const double steps = std::round(ratio);
  if (steps < 1.0 || std::abs(ratio - steps) > 1e-9 * steps)
    return Error{"NavWorld::addAgent: AgentDef.robot.decisionInterval " + number(def.robot.decisionInterval) +
                 " s is not a whole number of the world's fixed steps (" + number(world.fixedStepSeconds) +
                 " s); use a multiple of NavWorldDef.fixedStepSeconds"};
  return static_cast<int>(steps);
}

}  // namespace

// --- settings and names ------------------------------------------------------------

Status NavWorldDef::validate() const {
  if (!(std::isfinite(fixedStepSeconds) && fixedStepSeconds > 0.0 && fixedStepSeconds <= 10.0))
    return Error{"NavWorldDef.fixedStepSeconds is " + number(fixedStepSeconds) +
                 "; expected seconds in (0, 10] (default 0.1, the paper's control step)"};
  if (maxFixedStepsPerCall < 1 || maxFixedStepsPerCall > 1000000)
    return Error{"NavWorldDef.maxFixedStepsPerCall is " + std::to_string(maxFixedStepsPerCall) +
                 "; expected 1 to 1000000 (default 5)"};
  if (snapRadius < 0 || snapRadius > 64)
    return Error{"NavWorldDef.snapRadius is " + std::to_string(snapRadius) + "; expected 0 to 64 cells (default " +
                 std::to_string(kDefaultSnapRadius) + ")"};
  if (decisionWorkers < 1 || decisionWorkers > kMaxDecisionWorkers)
    return Error{"NavWorldDef.decisionWorkers is " + std::to_string(decisionWorkers) + "; expected 1 to " +
                 std::to_string(kMaxDecisionWorkers) + " threads, the calling one included (default 1)"};
  return {};
}

AgentDef tightSpacesAgentDef() {
  AgentDef def;
  def.lookAhead = true;
  def.lookAheadMargin = 0.0;
  def.straightenPlan = true;
  def.arbitration.handOver = HandOverRule::BlockedWay;
  def.arbitration.subgoalTolerance = 0.5;
  def.holdCourse = true;
  return def;
}

const char* agentStatusName(AgentStatus status) {
  switch (status) {
    case AgentStatus::Idle: return "idle";
    case AgentStatus::Moving: return "moving";
    case AgentStatus::Arrived: return "arrived";
    case AgentStatus::Unreachable: return "unreachable";
    case AgentStatus::Stuck: return "stuck";
  }
  return "unknown";
}

const char* navEventKindName(NavEventKind kind) {
  switch (kind) {
    case NavEventKind::SubgoalReached: return "subgoal reached";
    case NavEventKind::GoalReached: return "goal reached";
    case NavEventKind::PathNotFound: return "path not found";
    case NavEventKind::BlockedMove: return "blocked move";
    case NavEventKind::Replanned: return "replanned";
    case NavEventKind::Stuck: return "stuck";
  }
  return "unknown";
}

// --- the world ---------------------------------------------------------------------

Result<NavWorld> NavWorld::create(std::shared_ptr<const NavAsset> asset, const NavWorldDef& def) {
  if (!asset) return Error{"NavWorld::create: the asset is null; load one with NavAsset::loadFile"};
  if (Status s = def.validate(); !s) return Error{"NavWorld::create: " + s.message()};
  if (asset->grid().cellCount() == 0)
    return Error{"NavWorld::create: the asset is empty; load a baked level (.nav) first"};
  // The sensors take D_max from the OA policy's basis (the one range it was trained for).
  SensorSettings sensorSettings;
  const Policy& oa = asset->oaPolicy().policy;
  if (!oa.basisSpec().inputs.empty()) sensorSettings.range = oa.basisSpec().inputs.front().scale;
  Result<RangeSensors> sensors = RangeSensors::create(sensorSettings);
  if (!sensors) return Error{"NavWorld::create: the asset's OA policy: " + sensors.message()};
  auto state = std::make_unique<NavWorldState>(std::move(asset), def, std::move(*sensors));
  const detail::DecisionParts parts{&state->sensors, &state->asset->saPolicy().policy, &oa, {}};
  if (Status s = detail::checkDecisionParts(parts, "NavWorld::create"); !s) return s.error();
  if (def.decisionWorkers > 1) {
    Result<std::unique_ptr<detail::DecisionWorkers>> workers = detail::DecisionWorkers::start(def.decisionWorkers);
    if (!workers) return Error{"NavWorld::create: " + workers.message()};
    state->workers = std::move(*workers);
  }
  state->tag = nextWorldTag();
  state->fixedStepNanoseconds = std::llround(def.fixedStepSeconds * 1e9);
  return NavWorld(std::move(state));
}

NavWorld::NavWorld(std::unique_ptr<NavWorldState> state) : state_(std::move(state)) {}
NavWorld::~NavWorld() = default;
NavWorld::NavWorld(NavWorld&&) noexcept = default;
NavWorld& NavWorld::operator=(NavWorld&&) noexcept = default;

const NavAsset& NavWorld::asset() const { return *state_->asset; }
const NavWorldDef& NavWorld::def() const { return state_->def; }
const PhysicsScene& NavWorld::scene() const { return state_->scene; }
const RangeSensors& NavWorld::sensors() const { return state_->sensors; }
double NavWorld::simulatedSeconds() const {
  return static_cast<double>(state_->fixedStepsRun) * state_->def.fixedStepSeconds;
}

// --- agents ------------------------------------------------------------------------

Result<AgentId> NavWorld::addAgent(const AgentDef& def) {
  NavWorldState& w = *state_;
  Result<int> steps = stepsPerDecision(def, w.def);
  if (!steps) return steps.error();
  const Vec2 centre{def.pose.x, def.pose.y};
  // Outside the map is blocked (conventions 2); the scene's boundary frame is only so thick.
  if (!w.scene.insideMap(centre))
    return Error{"NavWorld::addAgent: the agent's centre (" + number(centre.x) + ", " + number(centre.y) +
                 ") is outside the map; place it on free ground inside the level"};
  if (const std::optional<DiskContact> contact = w.scene.diskOverlap(centre, def.robot.radius))
    return Error{"NavWorld::addAgent: the agent's disk (radius " + number(def.robot.radius) + ") at (" +
                 number(centre.x) + ", " + number(centre.y) + ") overlaps " + bodyKindName(contact->kind) +
                 "; place it on free ground"};
  Result<BodyId> body = w.scene.addAgent(def.robot.radius, centre);
  if (!body) return Error{"NavWorld::addAgent: " + body.message()};
  const std::uint32_t index = takeSlot(w.agents, w.freeAgents);
  AgentSlot& agent = w.agents[index];
  agent.alive = true;
  agent.def = def;
  agent.parts = {&w.sensors, &w.asset->saPolicy().policy,
                 def.useObstacleAvoidance ? &w.asset->oaPolicy().policy : nullptr, def.arbitration, def.robot.radius};
  agent.body = *body;
  agent.pose = def.pose;
  agent.previousPose = def.pose;
  agent.stepsPerDecision = *steps;
  ++w.agentCount;
  return AgentId{index + 1, agent.generation, w.tag};
}

Status NavWorld::removeAgent(AgentId id) {
  NavWorldState& w = *state_;
  AgentSlot* agent = liveSlot(w.agents, w.tag, id);
  if (!agent) return staleAgent("removeAgent");
  (void)w.scene.remove(agent->body);
  dropQueuedEvents(w, id);
  const std::uint16_t generation = agent->generation;
  *agent = AgentSlot{};
  agent->generation = static_cast<std::uint16_t>(generation + 1);
  w.freeAgents.push_back(id.index1 - 1);
  --w.agentCount;
  return {};
}

bool NavWorld::isValid(AgentId id) const { return liveSlot(state_->agents, state_->tag, id) != nullptr; }
std::size_t NavWorld::agentCount() const { return state_->agentCount; }

namespace {

/// AgentDef::laneOffset: moves each intermediate subgoal, in order, laneOffset to the
/// right of the bisector of its legs in and out, where the moved point and both legs
/// (from the subgoal before it as already moved, to the next as planned) cross only free
/// cells of the planning grid.
void keepToLane(const Grid& planning, AgentSlot& agent) {
  Vec2 previous{agent.pose.x, agent.pose.y};
  for (std::size_t i = 0; i + 1 < agent.subgoals.size(); ++i) {
    const Vec2 here = agent.subgoals[i];
    const Vec2 next = agent.subgoals[i + 1];
    const double legIn = portableHypot(here.x - previous.x, here.y - previous.y);
    const double legOut = portableHypot(next.x - here.x, next.y - here.y);
    if (legIn > 0.0 && legOut > 0.0) {
      // The direction of travel through the subgoal: the mean of the two legs' directions.
      const double dx = (here.x - previous.x) / legIn + (next.x - here.x) / legOut;
      const double dy = (here.y - previous.y) / legIn + (next.y - here.y) / legOut;
      const double length = portableHypot(dx, dy);
      if (length > 1e-9) {
        const double scale = agent.def.laneOffset / length;
        const Vec2 moved{here.x + dy * scale, here.y - dx * scale};  // right of (dx, dy)
        if (detail::segmentClear(planning, previous, moved) && detail::segmentClear(planning, moved, next))
          agent.subgoals[i] = moved;
      }
    }
    previous = agent.subgoals[i];
  }
}

/// AgentDef::straightenPlan: drops each subgoal the agent can skip, going straight from
/// where it is (or from the subgoal kept before) to a later one over free cells of the
/// planning grid only; scans forward and stops at the first later subgoal not so reached.
void straightenPlan(const Grid& planning, AgentSlot& agent) {
  std::vector<Vec2>& subgoals = agent.subgoals;
  std::size_t kept = 0;
  Vec2 from{agent.pose.x, agent.pose.y};
  for (std::size_t next = 0; next < subgoals.size();) {
    std::size_t farthest = next;
    while (farthest + 1 < subgoals.size() && detail::segmentClear(planning, from, subgoals[farthest + 1])) ++farthest;
    subgoals[kept++] = subgoals[farthest];
    from = subgoals[farthest];
    next = farthest + 1;
  }
  subgoals.resize(kept);
}

/// AgentDef::straightenPlan while driving, before a decision: passes the current subgoal
/// while a later one is in straight sight from the agent's pose over free cells of the
/// planning grid (SubgoalReached events), so the agent aims at the farthest it can go to.
void skipSubgoalsInSight(const NavWorldState& w, AgentSlot& agent, AgentId id, std::vector<NavEvent>& events) {
  const Grid& planning = currentPlanningGrid(w);
  while (agent.subgoalIndex + 1 < agent.subgoals.size() &&
         detail::segmentClear(planning, {agent.pose.x, agent.pose.y}, agent.subgoals[agent.subgoalIndex + 1])) {
    events.push_back(eventOf(NavEventKind::SubgoalReached, agent, id));
    ++agent.subgoalIndex;
  }
}

/// Plans agent from its pose to goal; fills its subgoals and status. Its events (no path,
/// or already there) go to `events`: the queue of the next step when the host set the
/// goal, the current step's events when the world re-planned during a step.
GoalPlan plan(NavWorldState& w, AgentSlot& agent, AgentId id, Vec2 goal, std::vector<NavEvent>& events) {
  const Grid& planning = w.asset->planningGrid();
  GoalPlan result;
  result.pathStatus = w.planning.findPath(*w.asset, planning.worldToCell({agent.pose.x, agent.pose.y}),
                                          planning.worldToCell(goal), w.query, w.path, w.def.snapRadius);
  agent.subgoals.clear();
  agent.subgoalIndex = 0;
  agent.action.reset();
  agent.stepsUntilDecision = 0;
  agent.turningInPlace = false;
  agent.progressSubgoal = 0;
  agent.closestApproach = std::numeric_limits<double>::infinity();
  agent.progressPlace = {agent.pose.x, agent.pose.y};
  agent.secondsWithoutProgress = 0.0;
  if (!w.path.found()) {
    agent.status = AgentStatus::Unreachable;
    result.status = AgentStatus::Unreachable;
    events.push_back(eventOf(NavEventKind::PathNotFound, agent, id));
    return result;
  }
  result.startSnapped = w.path.startSnapped;
  result.goalSnapped = w.path.goalSnapped;
  // Subgoals: the waypoints after the start cell, as cell centres; the final one is the
  // goal point itself unless it had to snap (then the centre of the cell it snapped to).
  const std::vector<Cell>& waypoints = w.path.waypoints;
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i)
    agent.subgoals.push_back(planning.cellCenter(waypoints[i].x, waypoints[i].y));
  agent.goal = w.path.goalSnapped ? planning.cellCenter(w.path.goal.x, w.path.goal.y) : goal;
  agent.subgoals.push_back(agent.goal);
  if (agent.def.straightenPlan) straightenPlan(currentPlanningGrid(w), agent);
  if (agent.def.laneOffset != 0.0) keepToLane(currentPlanningGrid(w), agent);
  result.goal = agent.goal;
  result.subgoalCount = agent.subgoals.size();
  result.pathLength = remainingDistance(agent);
  agent.status = AgentStatus::Moving;
  passReachedSubgoals(agent, id, events);
  result.status = agent.status;
  return result;
}

}  // namespace

Result<GoalPlan> NavWorld::setGoal(AgentId id, Vec2 goal) {
  NavWorldState& w = *state_;
  AgentSlot* agent = liveSlot(w.agents, w.tag, id);
  if (!agent) return staleAgent("setGoal");
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y))
    return Error{"NavWorld::setGoal: the goal is not finite; give world coordinates"};
  dropQueuedEvents(w, id);
  agent->hasGoal = true;
  agent->requestedGoal = goal;
  agent->decisions = agent->actionChanges = agent->avoidingDecisions = agent->blockedMoves = agent->replans = 0;
  agent->replannedSinceProgress = false;
  agent->turnedSinceDecision = false;
  return plan(w, *agent, id, goal, w.pendingEvents);
}

Status NavWorld::clearGoal(AgentId id) {
  AgentSlot* agent = liveSlot(state_->agents, state_->tag, id);
  if (!agent) return staleAgent("clearGoal");
  dropQueuedEvents(*state_, id);
  agent->status = AgentStatus::Idle;
  agent->hasGoal = false;
  agent->subgoals.clear();
  agent->subgoalIndex = 0;
  agent->action.reset();
  return {};
}

Result<AgentStatus> NavWorld::teleport(AgentId id, RobotPose pose) {
  NavWorldState& w = *state_;
  AgentSlot* agent = liveSlot(w.agents, w.tag, id);
  if (!agent) return staleAgent("teleport");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    return Error{"NavWorld::teleport: the pose is not finite; give world coordinates and a heading in radians"};
  if (!w.scene.insideMap({pose.x, pose.y}))
    return Error{"NavWorld::teleport: (" + number(pose.x) + ", " + number(pose.y) +
                 ") is outside the map; pick free ground inside the level"};
  if (const std::optional<DiskContact> contact =
          w.scene.diskOverlap({pose.x, pose.y}, agent->def.robot.radius, agent->body))
    return Error{"NavWorld::teleport: the agent's disk at (" + number(pose.x) + ", " + number(pose.y) +
                 ") would overlap " + bodyKindName(contact->kind) + "; pick free ground"};
  if (Status s = w.scene.move(agent->body, {{pose.x, pose.y}, 0.0}); !s)
    return Error{"NavWorld::teleport: " + s.message(), ErrorCode::Internal};
  agent->pose = pose;
  agent->previousPose = pose;
  agent->refusedActions = 0;
  if (agent->hasGoal) return plan(w, *agent, id, agent->requestedGoal, w.pendingEvents).status;
  return agent->status;
}

Result<AgentState> NavWorld::agent(AgentId id) const {
  const NavWorldState& w = *state_;
  const AgentSlot* agent = liveSlot(w.agents, w.tag, id);
  if (!agent) return staleAgent("agent");
  AgentState s;
  s.pose = agent->pose;
  s.previousPose = agent->previousPose;
  s.velocity = agent->action ? twist(wheelSpeeds(*agent->action), agent->def.robot) : Twist{};
  s.action = agent->action;
  s.mdp = agent->mdp;
  s.status = agent->status;
  s.subgoals = agent->subgoals;
  s.subgoalIndex = agent->subgoalIndex;
  s.remainingDistance = remainingDistance(*agent);
  s.decisions = agent->decisions;
  s.actionChanges = agent->actionChanges;
  s.avoidingDecisions = agent->avoidingDecisions;
  s.blockedMoves = agent->blockedMoves;
  s.replans = agent->replans;
  s.turningInPlace = agent->turningInPlace;
  s.userData = agent->def.userData;
  return s;
}

// --- obstacles -----------------------------------------------------------------------

namespace {

/// The first agent whose disk overlaps something (after an obstacle was added or moved:
/// agents overlap nothing else, so it is that obstacle); null if none.
const AgentSlot* agentNowOverlapping(const NavWorldState& w) {
  for (const AgentSlot& agent : w.agents)
    if (agent.alive && w.scene.overlapsDisk({agent.pose.x, agent.pose.y}, agent.def.robot.radius, agent.body))
      return &agent;
  return nullptr;
}

Error obstacleOnAgent(const char* call, const AgentSlot& agent) {
  return Error{std::string("NavWorld::") + call + ": the obstacle would overlap the agent at (" + number(agent.pose.x) +
               ", " + number(agent.pose.y) + "); place it clear of the agents (agents never overlap anything)"};
}

}  // namespace

Result<ObstacleId> NavWorld::addObstacle(const ObstacleShape& shape, Placement placement, ObstaclePlanning planning) {
  NavWorldState& w = *state_;
  if (planning != ObstaclePlanning::SensedOnly && planning != ObstaclePlanning::Repair)
    return Error{"NavWorld::addObstacle: planning is not an ObstaclePlanning value; use SensedOnly or Repair"};
  Result<BodyId> body = w.scene.addObstacle(shape, placement);
  if (!body) return Error{"NavWorld::addObstacle: " + body.message()};
  if (const AgentSlot* agent = agentNowOverlapping(w)) {
    (void)w.scene.remove(*body);
    return obstacleOnAgent("addObstacle", *agent);
  }
  std::vector<CellRun> cells;
  if (planning == ObstaclePlanning::Repair) {
    cells = coveredCells(w.asset->grid(), shape, placement);
    if (Status covered = w.planning.cover(*w.asset, cells); !covered) {
      (void)w.scene.remove(*body);
      return Error{"NavWorld::addObstacle: " + covered.message()};
    }
  }
  const std::uint32_t index = takeSlot(w.obstacles, w.freeObstacles);
  ObstacleSlot& obstacle = w.obstacles[index];
  obstacle.alive = true;
  obstacle.body = *body;
  obstacle.planning = planning;
  if (planning == ObstaclePlanning::Repair) obstacle.shape = shape;
  obstacle.cells = std::move(cells);
  ++w.obstacleCount;
  return ObstacleId{index + 1, obstacle.generation, w.tag};
}

Status NavWorld::moveObstacle(ObstacleId id, Placement placement) {
  NavWorldState& w = *state_;
  ObstacleSlot* obstacle = liveSlot(w.obstacles, w.tag, id);
  if (!obstacle) return staleObstacle("moveObstacle");
  const Placement before = *w.scene.placementOf(obstacle->body);
  if (Status s = w.scene.move(obstacle->body, placement); !s) return Error{"NavWorld::moveObstacle: " + s.message()};
  if (const AgentSlot* agent = agentNowOverlapping(w)) {
    (void)w.scene.move(obstacle->body, before);  // back where it was: nothing changed
    return obstacleOnAgent("moveObstacle", *agent);
  }
  if (obstacle->planning == ObstaclePlanning::Repair) {
    // Cover the new cells before uncovering the old: cells in both never flip.
    std::vector<CellRun> cells = coveredCells(w.asset->grid(), obstacle->shape, placement);
    (void)w.planning.cover(*w.asset, cells);  // made when the obstacle was added: cannot fail
    w.planning.uncover(*w.asset, obstacle->cells);
    obstacle->cells = std::move(cells);
  }
  return {};
}

Status NavWorld::removeObstacle(ObstacleId id) {
  NavWorldState& w = *state_;
  ObstacleSlot* obstacle = liveSlot(w.obstacles, w.tag, id);
  if (!obstacle) return staleObstacle("removeObstacle");
  (void)w.scene.remove(obstacle->body);
  if (obstacle->planning == ObstaclePlanning::Repair) w.planning.uncover(*w.asset, obstacle->cells);
  const std::uint16_t generation = obstacle->generation;
  *obstacle = ObstacleSlot{};
  obstacle->generation = static_cast<std::uint16_t>(generation + 1);
  w.freeObstacles.push_back(id.index1 - 1);
  --w.obstacleCount;
  return {};
}

bool NavWorld::isValid(ObstacleId id) const { return liveSlot(state_->obstacles, state_->tag, id) != nullptr; }
std::size_t NavWorld::obstacleCount() const { return state_->obstacleCount; }
const Grid& NavWorld::planningGrid() const { return currentPlanningGrid(*state_); }

// --- stepping --------------------------------------------------------------------------

namespace {

/// An agent this close to facing its subgoal needs no turn on the spot.
constexpr double kFacingRadians = 1e-9;

/// Radians from the agent's heading to its current subgoal, positive to the left.
double angleToSubgoal(const AgentSlot& agent) {
  const Vec2 subgoal = agent.subgoals[agent.subgoalIndex];
  return signedAngleTo(agent.pose.theta, subgoal.x - agent.pose.x, subgoal.y - agent.pose.y);
}

/// One fixed step of the recovery turn: the tracks at full speed in opposite directions
/// (the disk stays where it is, so nothing can be overlapped), stopping when the agent
/// faces its current subgoal; it then decides at once.
void turnInPlace(AgentSlot& agent, double dt) {
  const double track = wheelSpeeds(Action::Left).left;  // the actions' track speed, rad/s
  const double angle = agent.turnHeading ? wrapAngle(*agent.turnHeading - agent.pose.theta) : angleToSubgoal(agent);
  const WheelSpeeds spin = angle > 0.0 ? WheelSpeeds{track, -track} : WheelSpeeds{-track, track};
  const double rate = std::abs(twist(spin, agent.def.robot).angular);
  // A relative margin, so that rounding never leaves a last turn too small to change
  // the heading's bits.
  const bool lastStep = std::abs(angle) <= rate * dt * (1.0 + 1e-9);
  agent.pose = stepPose(agent.pose, spin, lastStep ? std::abs(angle) / rate : dt, agent.def.robot);
  if (lastStep) {
    agent.turningInPlace = false;
    agent.turnHeading.reset();
    agent.refusedActions = 0;
    agent.stepsUntilDecision = 0;
  }
}

/// Stuck detection after the agent's fixed step: progress is a new subgoal, a new
/// closest approach to the current one by kProgressDistance, or getting more than
/// stuckRadius from where the last progress was.
void checkProgress(NavWorldState& w, AgentSlot& agent, AgentId id) {
  if (agent.status != AgentStatus::Moving) return;
  const double distance = distanceBetween(agent.pose, agent.subgoals[agent.subgoalIndex]);
  const auto progressed = [&] {
    agent.progressPlace = {agent.pose.x, agent.pose.y};
    agent.secondsWithoutProgress = 0.0;
  };
  if (agent.subgoalIndex != agent.progressSubgoal) {
    agent.progressSubgoal = agent.subgoalIndex;
    agent.replannedSinceProgress = false;
    agent.closestApproach = distance;
    progressed();
    return;
  }
  if (distance <= agent.closestApproach - AgentDef::kProgressDistance) {
    agent.closestApproach = distance;
    progressed();
    return;
  }
  if (distanceBetween(agent.pose, agent.progressPlace) > agent.def.stuckRadius) {
    progressed();
    return;
  }
  agent.secondsWithoutProgress += w.def.fixedStepSeconds;
  if (agent.secondsWithoutProgress < agent.def.stuckSeconds) return;
  if (agent.def.replanWhenStuck && !agent.replannedSinceProgress) {
    agent.replannedSinceProgress = true;
    ++agent.replans;
    w.events.push_back(eventOf(NavEventKind::Replanned, agent, id));
    plan(w, agent, id, agent.requestedGoal, w.events);
    // Every action drives forward: a jammed agent may have none free, and one circling
    // its subgoal has it inside its turning circle. So it first turns on the spot to face
    // the new plan, as a tracked robot can.
    agent.turningInPlace = agent.status == AgentStatus::Moving && std::abs(angleToSubgoal(agent)) > kFacingRadians;
    return;
  }
  agent.status = AgentStatus::Stuck;
  agent.action.reset();
  w.events.push_back(eventOf(NavEventKind::Stuck, agent, id));
}

/// Fixed steps from this one to the agent's next decision (1 to stepsPerDecision).
/// Staggered: the next fixed step whose number is the slot index modulo the interval.
int stepsToNextDecision(const NavWorldState& w, const AgentSlot& agent, std::size_t index) {
  const std::int64_t n = agent.stepsPerDecision;
  if (!w.def.staggerDecisions) return static_cast<int>(n);
  const std::int64_t phase = static_cast<std::int64_t>(index % static_cast<std::size_t>(n));
  const std::int64_t wait = ((phase - w.fixedStepsRun) % n + n) % n;
  return static_cast<int>(wait == 0 ? n : wait);
}

/// How far the straight course from `from` passes the agent's current subgoal, and the
/// point of closest approach; nullopt when the subgoal is not ahead.
struct CoursePass {
  double miss = 0.0;
  Vec2 closest{};
};
std::optional<CoursePass> coursePass(const AgentSlot& agent, const RobotPose& from) {
  const Vec2 subgoal = agent.subgoals[agent.subgoalIndex];
  const double cosTheta = portableCos(from.theta);
  const double sinTheta = portableSin(from.theta);
  const double dx = subgoal.x - from.x;
  const double dy = subgoal.y - from.y;
  const double ahead = dx * cosTheta + dy * sinTheta;
  if (ahead <= 0.0) return std::nullopt;
  return CoursePass{std::abs(dy * cosTheta - dx * sinTheta), {from.x + ahead * cosTheta, from.y + ahead * sinTheta}};
}

/// The subgoal's pass tolerance (intermediate or final) times kHoldCourseShare: below the
/// tolerance itself, since the pose is tested every fixed step, not continuously.
double holdTolerance(const AgentSlot& agent) {
  constexpr double kHoldCourseShare = 0.9;
  const bool isFinal = agent.subgoalIndex + 1 == agent.subgoals.size();
  return kHoldCourseShare *
         (isFinal ? agent.def.arbitration.finalGoalTolerance : agent.def.arbitration.subgoalTolerance);
}

/// AgentDef::holdCourse: the SA policy's action after the course rule. A turn becomes
/// Forward when the straight course already passes the subgoal within tolerance over free
/// cells of the planning grid. A Forward right after an SA turn stays that turn while the
/// course misses and one more decision of the turn brings the course nearer the subgoal.
Action holdCourse(const NavWorldState& w, const AgentSlot& agent, Action chosen, std::optional<Action> turnBefore) {
  // A Forward after a Forward (most decisions) needs no course test.
  const bool afterTurn = turnBefore && *turnBefore != Action::Forward;
  if (chosen == Action::Forward && !afterTurn) return chosen;
  const std::optional<CoursePass> now = coursePass(agent, agent.pose);
  const bool onCourse = now && now->miss < holdTolerance(agent) &&
                        detail::segmentClear(currentPlanningGrid(w), {agent.pose.x, agent.pose.y}, now->closest);
  if (chosen != Action::Forward) return onCourse ? Action::Forward : chosen;
  if (onCourse) return chosen;
  const RobotPose turned =
      stepPose(agent.pose, *turnBefore, w.def.fixedStepSeconds * agent.stepsPerDecision, agent.def.robot);
  const std::optional<CoursePass> after = coursePass(agent, turned);
  return after && (!now || after->miss < now->miss) ? *turnBefore : chosen;
}

/// The decision of slot index if one is due: reads the scene and writes only this slot
/// (so that any number of slots may decide at once on different threads).
void decideIfDue(NavWorldState& w, std::size_t index) {
  AgentSlot& agent = w.agents[index];
  if (!agent.alive || agent.status != AgentStatus::Moving || agent.turningInPlace || agent.stepsUntilDecision != 0)
    return;
  const Vec2* subgoal = &agent.subgoals[agent.subgoalIndex];
  LocalDecision d = detail::decide(w.scene, agent.parts, agent.pose, subgoal, agent.subgoalIndex,
                                   {agent.action, agent.mdp, agent.refusedActions}, agent.body);
  if (agent.def.holdCourse && d.mdp == MdpKind::SubgoalApproaching)
    d.action = holdCourse(w, agent, d.action, agent.mdp == MdpKind::SubgoalApproaching ? agent.action : std::nullopt);
  agent.decisionPending = true;
  agent.actionBeforeDecision = agent.action;
  agent.action = d.action;
  agent.mdp = d.mdp;
  agent.stepsUntilDecision = stepsToNextDecision(w, agent, index);
}

/// AgentDef::lookAhead: true when holding action from `from` for the coming decision
/// interval keeps the disk, grown by the margin (none if the agent is already that close),
/// off everything.
bool moveClear(const NavWorldState& w, const AgentSlot& agent, const RobotPose& from, Action action) {
  const double radius = agent.def.robot.radius;
  double grown = radius + agent.def.lookAheadMargin;
  if (grown > radius && w.scene.overlapsDisk({from.x, from.y}, grown, agent.body)) grown = radius;
  const double dt = w.def.fixedStepSeconds;
  for (int step = 1; step <= agent.stepsPerDecision; ++step) {
    const RobotPose pose = stepPose(from, action, dt * step, agent.def.robot);
    if (w.scene.overlapsDisk({pose.x, pose.y}, grown, agent.body)) return false;
  }
  return true;
}

/// With every action's move refused: the heading nearest the direction of the current
/// subgoal, in steps of kEscapeStep either way, from which driving forward is clear
/// (none such: the subgoal's direction, and the stuck rules take over).
double escapeHeading(const NavWorldState& w, const AgentSlot& agent) {
  constexpr int kStepsPerHalfTurn = 12;
  constexpr double kEscapeStep = std::numbers::pi / kStepsPerHalfTurn;
  const Vec2 subgoal = agent.subgoals[agent.subgoalIndex];
  const double towards = portableAtan2(subgoal.y - agent.pose.y, subgoal.x - agent.pose.x);
  RobotPose probe = agent.pose;
  for (int k = 0; k <= kStepsPerHalfTurn; ++k) {
    for (int side : {1, -1}) {
      if (k == 0 && side < 0) continue;
      probe.theta = wrapAngle(towards + side * k * kEscapeStep);
      if (moveClear(w, agent, probe, Action::Forward)) return probe.theta;
    }
  }
  return towards;
}

/// AgentDef::lookAhead, in the move phase (overlap tests run on one thread): replaces a
/// decided action whose move is not clear by the policy's best clear one, or by a turn on
/// the spot when none is.
void lookAheadAtDecision(NavWorldState& w, AgentSlot& agent) {
  constexpr std::uint8_t kAllRefused = (1u << kActionCount) - 1;
  while (!moveClear(w, agent, agent.pose, *agent.action)) {
    agent.refusedActions |= detail::actionBit(*agent.action);
    if (agent.refusedActions == kAllRefused) {
      agent.turningInPlace = true;
      agent.turnHeading = escapeHeading(w, agent);
      return;
    }
    const LocalDecision d =
        detail::decide(w.scene, agent.parts, agent.pose, &agent.subgoals[agent.subgoalIndex], agent.subgoalIndex,
                       {agent.actionBeforeDecision, agent.mdp, agent.refusedActions}, agent.body);
    agent.action = d.action;
    agent.mdp = d.mdp;
  }
}

/// Counts the decision of this fixed step (after lookAhead had its say): a turn on the
/// spot, and whatever follows one, is an action change.
void countDecision(AgentSlot& agent) {
  agent.decisionPending = false;
  ++agent.decisions;
  if (agent.turningInPlace) {
    if (agent.actionBeforeDecision || agent.turnedSinceDecision) ++agent.actionChanges;
    agent.turnedSinceDecision = true;
    return;
  }
  if (agent.turnedSinceDecision || (agent.actionBeforeDecision && *agent.actionBeforeDecision != *agent.action))
    ++agent.actionChanges;
  agent.turnedSinceDecision = false;
  if (agent.mdp == MdpKind::ObstacleAvoiding) ++agent.avoidingDecisions;
}

// Slots a worker takes at a time: enough to amortise the shared counter, few enough to
// share out a crowd evenly.
constexpr std::size_t kSlotsPerChunk = 32;

/// The decision phase shared by the workers: each takes the next chunk of slots until none is left.
struct DecisionRound {
  NavWorldState* world;
  std::atomic<std::size_t> nextSlot{0};
};

void decideChunks(void* context) {
  DecisionRound& round = *static_cast<DecisionRound*>(context);
  const std::size_t slots = round.world->agents.size();
  for (;;) {
    const std::size_t begin = round.nextSlot.fetch_add(kSlotsPerChunk, std::memory_order_relaxed);
    if (begin >= slots) return;
    const std::size_t end = std::min(slots, begin + kSlotsPerChunk);
    for (std::size_t i = begin; i < end; ++i) decideIfDue(*round.world, i);
  }
}

/// One fixed step: decisions first (on a scene nothing writes), then every moving agent
/// in slot order holds its action for one step, unless that would overlap something.
void runFixedStep(NavWorldState& w) {
  if (w.workers && w.agents.size() > kSlotsPerChunk) {
    DecisionRound round{&w};
    w.workers->run(decideChunks, &round);
  } else {
    for (std::size_t i = 0; i < w.agents.size(); ++i) decideIfDue(w, i);
  }
  const double dt = w.def.fixedStepSeconds;
  for (std::uint32_t i = 0; i < w.agents.size(); ++i) {
    AgentSlot& agent = w.agents[i];
    if (!agent.alive || agent.status != AgentStatus::Moving) continue;
    const AgentId id{i + 1, agent.generation, w.tag};
    agent.previousPose = agent.pose;
    if (agent.decisionPending) {
      if (agent.def.lookAhead) lookAheadAtDecision(w, agent);
      countDecision(agent);
    }
    if (agent.turningInPlace) {
      turnInPlace(agent, dt);
      agent.movedInCall = w.stepCalls;
      checkProgress(w, agent, id);
      continue;
    }
    const RobotPose next = stepPose(agent.pose, *agent.action, dt, agent.def.robot);
    --agent.stepsUntilDecision;
    if (const std::optional<DiskContact> contact =
            w.scene.diskOverlap({next.x, next.y}, agent.def.robot.radius, agent.body)) {
      NavEvent event = eventOf(NavEventKind::BlockedMove, agent, id);
      event.blockedBy = contact->kind;
      w.events.push_back(event);
      ++agent.blockedMoves;
      agent.refusedActions |= detail::actionBit(*agent.action);
      agent.stepsUntilDecision = 0;  // decide again from the last free pose
      checkProgress(w, agent, id);
      continue;
    }
    (void)w.scene.move(agent.body, {{next.x, next.y}, 0.0});  // a live body: cannot fail
    agent.pose = next;
    agent.refusedActions = 0;
    agent.movedInCall = w.stepCalls;
    passReachedSubgoals(agent, id, w.events);
    if (agent.def.straightenPlan && agent.status == AgentStatus::Moving && agent.stepsUntilDecision == 0)
      skipSubgoalsInSight(w, agent, id, w.events);
    checkProgress(w, agent, id);
  }
  ++w.fixedStepsRun;
}

}  // namespace

Result<NavStepInfo> NavWorld::step(double frameSeconds) {
  NavWorldState& w = *state_;
  if (!std::isfinite(frameSeconds) || frameSeconds < 0.0 || frameSeconds > 1e6)
    return Error{"NavWorld::step: frameSeconds is " + number(frameSeconds) +
                 "; expected the frame's duration in seconds, 0 to 1e6"};
  w.events.clear();
  w.moved.clear();
  w.events.insert(w.events.end(), w.pendingEvents.begin(), w.pendingEvents.end());
  w.pendingEvents.clear();
  // Whole nanoseconds: the same total time gives the same number of fixed steps, whatever
  // the frames it came in.
  w.accumulatedNanoseconds += std::llround(frameSeconds * 1e9);
  NavStepInfo info;
  while (w.accumulatedNanoseconds >= w.fixedStepNanoseconds) {
    if (info.fixedSteps == w.def.maxFixedStepsPerCall) {
      info.droppedSeconds =
          static_cast<double>(w.accumulatedNanoseconds - w.accumulatedNanoseconds % w.fixedStepNanoseconds) * 1e-9;
      w.accumulatedNanoseconds %= w.fixedStepNanoseconds;
      break;
    }
    w.accumulatedNanoseconds -= w.fixedStepNanoseconds;
    runFixedStep(w);
    ++info.fixedSteps;
  }
  // Once per agent, in slot order, however many fixed steps moved it.
  for (std::uint32_t i = 0; i < w.agents.size(); ++i)
    if (w.agents[i].alive && w.agents[i].movedInCall == w.stepCalls)
      w.moved.push_back(AgentId{i + 1, w.agents[i].generation, w.tag});
  ++w.stepCalls;
  info.alpha = static_cast<double>(w.accumulatedNanoseconds) / static_cast<double>(w.fixedStepNanoseconds);
  return info;
}

Span<const NavEvent> NavWorld::events() const { return state_->events; }
Span<const AgentId> NavWorld::movedAgents() const { return state_->moved; }

}  // namespace sgrl
