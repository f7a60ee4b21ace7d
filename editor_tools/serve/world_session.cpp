#include "serve/world_session.h"

#include <algorithm>
#include <cmath>

#include "import/import_text.h"
#include "serve/level_json.h"
#include "serve/replay.h"
#include "sgrl/portable_math.h"

namespace sgrl::serve {
namespace {

/// Ids requests may name: viewer ids are positive and never that large.
constexpr std::int64_t kLargestId = std::int64_t{1} << 50;
/// Fixed steps one advance() may run (8x speed for 1 s of stalled wall time).
constexpr int kMaxStepsPerAdvance = 80;
/// Trail points kept per NPC (about 30 minutes of driving at 0.1 s steps).
constexpr std::size_t kMaxTrailPoints = 20000;
/// Agent rows a recording holds (about 200 NPCs for 17 minutes); recording stops there.
constexpr std::size_t kMaxRecordedRows = 2'000'000;
/// A trail point is added once the NPC moved this far from the last one (world units).
constexpr double kTrailSpacing = 0.05;

nlohmann::json pointJson(Vec2 p) { return nlohmann::json::array({compact(p.x), compact(p.y)}); }

}  // namespace

Result<WorldSession> WorldSession::create(std::shared_ptr<const NavAsset> asset, SessionSettings settings) {
  if (settings.maxAgents < 1 || settings.maxAgents > 10000)
    return Error{"--max-agents " + std::to_string(settings.maxAgents) + " is not valid; expected 1 to 10000"};
  if (settings.maxObstacles < 0 || settings.maxObstacles > 10000)
    return Error{"--max-obstacles " + std::to_string(settings.maxObstacles) + " is not valid; expected 0 to 10000"};
  if (!settings.drawRoute) return Error{"WorldSession::create: no route drawer for spawning; pass drawRoute"};
  NavWorldDef def;
  def.staggerDecisions = true;  // crowds from "spawn N" decide spread over the steps
  Result<NavWorld> world = NavWorld::create(asset, def);
  if (!world) return world.error();
  return WorldSession(std::move(asset), std::move(*world), std::move(settings));
}

WorldSession::WorldSession(std::shared_ptr<const NavAsset> asset, NavWorld world, SessionSettings settings)
    : asset_(std::move(asset)), world_(std::move(world)), settings_(std::move(settings)) {
  bounds_ = {world_.scene().worldMin(), world_.scene().worldMax()};
}

Result<WorldSession::Npc*> WorldSession::findNpc(const nlohmann::json& request) {
  const Result<std::int64_t> id = integerField(request, "id", 1, kLargestId);
  if (!id) return id.error();
  const auto it = npcs_.find(*id);
  if (it == npcs_.end())
    return Error{"NPC " + std::to_string(*id) + " does not exist (removed, or never placed); pick one on the map",
                 ErrorCode::StaleHandle};
  return &it->second;
}

Result<WorldSession::Box*> WorldSession::findBox(const nlohmann::json& request) {
  const Result<std::int64_t> id = integerField(request, "id", 1, kLargestId);
  if (!id) return id.error();
  const auto it = boxes_.find(*id);
  if (it == boxes_.end())
    return Error{"box " + std::to_string(*id) + " does not exist (removed, or never placed)", ErrorCode::StaleHandle};
  return &it->second;
}

Result<nlohmann::json> WorldSession::addAgent(const nlohmann::json& request) {
  const Result<Vec2> at = pointField(request, bounds_);
  if (!at) return at.error();
  if (static_cast<int>(npcs_.size()) >= settings_.maxAgents)
    return Error{"the world already has " + std::to_string(npcs_.size()) + " NPCs, the most allowed (--max-agents " +
                 std::to_string(settings_.maxAgents) + "); remove some first"};
  AgentDef def = settings_.agent;
  def.pose = {at->x, at->y, 0.0};
  Result<AgentId> handle = world_.addAgent(def);
  if (!handle)
    return Error{"no NPC at " + tools::detail::formatNumber(at->x) + "," + tools::detail::formatNumber(at->y) + ": " +
                 handle.message()};
  const std::int64_t id = nextId_++;
  Npc& npc = npcs_[id];
  npc.handle = *handle;
  npc.planRevision = ++revision_;
  appendTrail(npc, def.pose);
  return nlohmann::json{{"id", id}};
}

nlohmann::json WorldSession::planJson(const Npc& npc) const {
  const AgentState state = *world_.agent(npc.handle);
  std::vector<Vec2> points{{state.pose.x, state.pose.y}};
  if (state.status == AgentStatus::Moving)
    points.insert(points.end(), state.subgoals.begin() + static_cast<std::ptrdiff_t>(state.subgoalIndex),
                  state.subgoals.end());
  else if (state.status != AgentStatus::Arrived)
    points.clear();  // idle, unreachable or stuck: no plan to draw
  return flatPoints(points);
}

Result<nlohmann::json> WorldSession::setGoal(const nlohmann::json& request) {
  Result<Npc*> npc = findNpc(request);
  if (!npc) return npc.error();
  const Result<Vec2> goal = pointField(request, bounds_);
  if (!goal) return goal.error();
  Result<GoalPlan> plan = world_.setGoal((*npc)->handle, *goal);
  if (!plan) return plan.error();
  (*npc)->travelled = 0.0;
  (*npc)->ssgLength = plan->pathLength;
  (*npc)->replansSeen = 0;
  (*npc)->planRevision = ++revision_;
  return nlohmann::json{{"status", agentStatusName(plan->status)}, {"goal", pointJson(plan->goal)},
                        {"subgoals", plan->subgoalCount},          {"pathLength", compact(plan->pathLength)},
                        {"startSnapped", plan->startSnapped},      {"goalSnapped", plan->goalSnapped}};
}

Result<nlohmann::json> WorldSession::removeAgent(const nlohmann::json& request) {
  Result<Npc*> npc = findNpc(request);
  if (!npc) return npc.error();
  if (Status removed = world_.removeAgent((*npc)->handle); !removed) return removed.error();
  npcs_.erase(request["id"].get<std::int64_t>());
  ++revision_;
  return nlohmann::json{{"removed", true}};
}

Result<nlohmann::json> WorldSession::spawn(const nlohmann::json& request) {
  const int room = settings_.maxAgents - static_cast<int>(npcs_.size());
  const Result<std::int64_t> count = integerField(request, "count", 1, settings_.maxAgents);
  if (!count) return count.error();
  if (*count > room)
    return Error{"spawning " + std::to_string(*count) + " NPCs would pass the most allowed (--max-agents " +
                 std::to_string(settings_.maxAgents) + "; " + std::to_string(room) + " more fit); ask for fewer"};
  // A start may overlap an NPC already there: that many draws per NPC before giving up.
  constexpr int kDrawsPerNpc = 100;
  std::int64_t added = 0;
  for (std::int64_t draw = 0; added < *count && draw < kDrawsPerNpc * *count; ++draw) {
    Result<RandomRoute> route = settings_.drawRoute();
    if (!route) return route.error();
    Result<nlohmann::json> placed = addAgent({{"x", route->from.x}, {"y", route->from.y}});
    if (!placed) continue;
    const std::int64_t id = (*placed)["id"].get<std::int64_t>();
    if (Result<nlohmann::json> goal = setGoal({{"id", id}, {"x", route->to.x}, {"y", route->to.y}}); !goal)
      return goal.error();
    ++added;
  }
  return nlohmann::json{{"added", added}};
}

Result<nlohmann::json> WorldSession::addBox(const nlohmann::json& request) {
  const Result<Vec2> centre = pointField(request, bounds_);
  if (!centre) return centre.error();
  const double largest = std::max(bounds_.max.x - bounds_.min.x, bounds_.max.y - bounds_.min.y);
  Vec2 half{};
  for (const char* name : {"w", "h"}) {
    const Result<double> side = finiteField(request, name);
    if (!side) return side.error();
    if (!(*side > 0.0) || *side > largest)
      return Error{"field '" + std::string(name) + "' is " + tools::detail::formatNumber(*side) +
                   "; expected a box side in world units, > 0 and at most the map's extent " +
                   tools::detail::formatNumber(largest)};
    (name[0] == 'w' ? half.x : half.y) = *side / 2.0;
  }
  if (static_cast<int>(boxes_.size()) >= settings_.maxObstacles)
    return Error{"the world already has " + std::to_string(boxes_.size()) +
                 " boxes, the most allowed (--max-obstacles " + std::to_string(settings_.maxObstacles) +
                 "); remove some first"};
  const ObstaclePlanning planning = repair_ ? ObstaclePlanning::Repair : ObstaclePlanning::SensedOnly;
  Result<ObstacleId> handle = world_.addObstacle(BoxShape{half.x, half.y}, Placement{*centre, 0.0}, planning);
  if (!handle) return Error{"no box there: " + handle.message()};
  const std::int64_t id = nextId_++;
  boxes_[id] = Box{*handle, *centre, half, repair_};
  ++revision_;
  if (repair_) planningRevision_ = revision_;
  return nlohmann::json{{"id", id}};
}

Result<nlohmann::json> WorldSession::moveBox(const nlohmann::json& request) {
  Result<Box*> box = findBox(request);
  if (!box) return box.error();
  const Result<Vec2> centre = pointField(request, bounds_);
  if (!centre) return centre.error();
  if (Status moved = world_.moveObstacle((*box)->handle, Placement{*centre, 0.0}); !moved)
    return Error{"the box cannot go there: " + moved.message()};
  (*box)->centre = *centre;
  ++revision_;
  if ((*box)->repair) planningRevision_ = revision_;
  return nlohmann::json{{"moved", true}};
}

Result<nlohmann::json> WorldSession::removeBox(const nlohmann::json& request) {
  Result<Box*> box = findBox(request);
  if (!box) return box.error();
  if (Status removed = world_.removeObstacle((*box)->handle); !removed) return removed.error();
  const bool repaired = (*box)->repair;
  boxes_.erase(request["id"].get<std::int64_t>());
  ++revision_;
  if (repaired) planningRevision_ = revision_;
  return nlohmann::json{{"removed", true}};
}

Result<nlohmann::json> WorldSession::control(const nlohmann::json& request) {
  // Check every field before changing anything: a bad request changes nothing.
  const Result<std::optional<bool>> playing = optionalBool(request, "playing");
  if (!playing) return playing.error();
  const Result<std::optional<bool>> repair = optionalBool(request, "repair");
  if (!repair) return repair.error();
  const Result<std::optional<bool>> step = optionalBool(request, "step");
  if (!step) return step.error();
  const Result<std::optional<bool>> clear = optionalBool(request, "clear");
  if (!clear) return clear.error();
  std::optional<double> speed;
  if (request.contains("speed")) {
    const Result<double> value = finiteField(request, "speed");
    if (!value) return value.error();
    if (*value < kMinSpeed || *value > kMaxSpeed)
      return Error{"field 'speed' is " + tools::detail::formatNumber(*value) +
                   "; expected 0.25 to 8 (times real time)"};
    speed = *value;
  }
  if (*playing) playing_ = **playing;
  if (*repair) repair_ = **repair;
  if (speed) speed_ = *speed;
  if (*clear && **clear) {
    for (auto& [id, npc] : npcs_) (void)world_.removeAgent(npc.handle);
    for (auto& [id, box] : boxes_) (void)world_.removeObstacle(box.handle);
    npcs_.clear();
    boxes_.clear();
    planningRevision_ = revision_ + 1;
  }
  ++revision_;
  if (*step && **step)
    if (Status stepped = stepOnce(); !stepped) return stepped.error();
  return nlohmann::json{{"playing", playing_}, {"speed", speed_}, {"repair", repair_}};
}

Result<nlohmann::json> WorldSession::record(const nlohmann::json& request) {
  const Result<std::optional<bool>> on = optionalBool(request, "on");
  if (!on) return on.error();
  if (!*on) return Error{"field 'on' is missing; send {\"on\": true} to start recording, false to stop"};
  recording_ = **on;
  if (recording_) {
    recordedFrames_ = nlohmann::json::array();
    recordedRows_ = 0;
    recordedPlanRevision_.clear();
    recordFrame();
  }
  return nlohmann::json{{"recording", recording_}, {"frames", recordedFrames_.size()}};
}

void WorldSession::appendTrail(Npc& npc, const RobotPose& pose) const {
  const std::size_t n = npc.trail.size();
  if (n >= 2 * kMaxTrailPoints) return;
  if (n >= 2 && portableHypot(pose.x - npc.trail[n - 2], pose.y - npc.trail[n - 1]) < kTrailSpacing) return;
  npc.trail.push_back(compact(pose.x));
  npc.trail.push_back(compact(pose.y));
  npc.trailRevision.push_back(revision_);
}

Status WorldSession::stepOnce() {
  Result<NavStepInfo> stepped = world_.step(world_.def().fixedStepSeconds);
  if (!stepped) return stepped.error();
  ++revision_;
  for (auto& [id, npc] : npcs_) {
    const AgentState state = *world_.agent(npc.handle);
    npc.travelled += portableHypot(state.pose.x - state.previousPose.x, state.pose.y - state.previousPose.y);
    if (state.replans != npc.replansSeen) {  // the world planned again on its own
      npc.replansSeen = state.replans;
      npc.planRevision = revision_;
    }
    appendTrail(npc, state.pose);
  }
  // Arrivals and stops end a plan: the page drops its drawing.
  for (const NavEvent& event : world_.events())
    if (event.kind == NavEventKind::GoalReached || event.kind == NavEventKind::Stuck)
      for (auto& [id, npc] : npcs_)
        if (npc.handle == event.agent) npc.planRevision = revision_;
  if (recording_) recordFrame();
  return Status::success();
}

Status WorldSession::advance(double wallSeconds) {
  if (!playing_ || !(wallSeconds > 0.0) || !std::isfinite(wallSeconds)) return Status::success();
  // Whole nanoseconds, as NavWorld keeps time: many short calls add up to exact steps.
  const auto fixed = static_cast<std::int64_t>(std::llround(world_.def().fixedStepSeconds * 1e9));
  pendingNanoseconds_ += std::llround(std::min(wallSeconds, 10.0) * speed_ * 1e9);
  int steps = 0;
  while (pendingNanoseconds_ >= fixed && steps < kMaxStepsPerAdvance) {
    if (Status stepped = stepOnce(); !stepped) return stepped;
    pendingNanoseconds_ -= fixed;
    ++steps;
  }
  if (steps == kMaxStepsPerAdvance) pendingNanoseconds_ = 0;  // behind: drop the rest rather than burst
  return Status::success();
}

void WorldSession::recordFrame() {
  if (recordedRows_ + npcs_.size() > kMaxRecordedRows) {
    recording_ = false;  // full: the replay ends here
    return;
  }
  nlohmann::json frame{{"t", compact(world_.simulatedSeconds())}, {"a", agentRows()}, {"o", boxRows()}};
  nlohmann::json plans = nlohmann::json::object();
  for (const auto& [id, npc] : npcs_) {
    auto seen = recordedPlanRevision_.find(id);
    if (seen != recordedPlanRevision_.end() && seen->second == npc.planRevision) continue;
    recordedPlanRevision_[id] = npc.planRevision;
    plans[std::to_string(id)] = planJson(npc);
  }
  if (!plans.empty()) frame["p"] = std::move(plans);
  recordedRows_ += npcs_.size();
  recordedFrames_.push_back(std::move(frame));
}

nlohmann::json WorldSession::agentRows() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [id, npc] : npcs_) {
    const AgentState state = *world_.agent(npc.handle);
    std::optional<MdpKind> policy;
    if (state.action) policy = state.mdp;
    rows.push_back(agentRow(id, state.pose, state.status, policy));
  }
  return rows;
}

nlohmann::json WorldSession::boxRows() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [id, box] : boxes_) rows.push_back(boxRow(id, box.centre, box.half, box.repair));
  return rows;
}

nlohmann::json WorldSession::level() const { return levelJson(*asset_, world_.planningGrid(), settings_.levelName); }

nlohmann::json WorldSession::selectedDetails(const Npc& npc, std::int64_t id) const {
  const AgentState state = *world_.agent(npc.handle);
  const SensorReadings readings = world_.sensors().read(world_.scene(), state.pose);
  nlohmann::json rays = nlohmann::json::array();
  for (int s = 0; s < kSensorCount; ++s) {
    const SensorCone cone = sensorCone(s);
    const double angle = state.pose.theta + 0.5 * (cone.left + cone.right);  // the cone's middle, world frame
    rays.push_back({compact(angle), compact(readings[static_cast<std::size_t>(s)])});
  }
  const bool approaching = state.subgoalIndex < state.subgoals.size();
  const double switching = state.decisions > 0 ? static_cast<double>(state.actionChanges) / state.decisions : 0.0;
  return {{"id", id},
          {"status", agentStatusName(state.status)},
          {"action", state.action ? std::string(actionName(*state.action)) : std::string("none")},
          {"policy", !state.action ? "none" : (state.mdp == MdpKind::ObstacleAvoiding ? "OA" : "SA")},
          {"turningInPlace", state.turningInPlace},
          {"pose", {compact(state.pose.x), compact(state.pose.y), compact(state.pose.theta)}},
          {"rays", std::move(rays)},
          {"safeDistance", settings_.agent.arbitration.safeDistance},
          {"sensorRange", world_.sensors().settings().range},
          {"subgoalIndex", state.subgoalIndex},
          {"subgoalCount", state.subgoals.size()},
          {"subgoal", approaching ? pointJson(state.subgoals[state.subgoalIndex]) : nlohmann::json()},
          {"remaining", compact(state.remainingDistance)},
          {"decisions", state.decisions},
          {"actionChanges", state.actionChanges},
          {"switching", compact(switching)},
          {"avoidingDecisions", state.avoidingDecisions},
          {"blockedMoves", state.blockedMoves},
          {"replans", state.replans},
          {"travelled", compact(npc.travelled)},
          {"ssgLength", compact(npc.ssgLength)}};
}

nlohmann::json WorldSession::state(std::uint64_t since, std::int64_t selected) const {
  nlohmann::json plans = nlohmann::json::object();
  nlohmann::json trails = nlohmann::json::object();
  for (const auto& [id, npc] : npcs_) {
    if (npc.planRevision > since) plans[std::to_string(id)] = planJson(npc);
    const auto first = std::upper_bound(npc.trailRevision.begin(), npc.trailRevision.end(), since);
    if (first == npc.trailRevision.end()) continue;
    const std::size_t from = 2 * static_cast<std::size_t>(first - npc.trailRevision.begin());
    trails[std::to_string(id)] =
        std::vector<double>(npc.trail.begin() + static_cast<std::ptrdiff_t>(from), npc.trail.end());
  }
  nlohmann::json answer{{"rev", revision_},
                        {"t", compact(world_.simulatedSeconds())},
                        {"playing", playing_},
                        {"speed", speed_},
                        {"repair", repair_},
                        {"recording", recording_},
                        {"recordedFrames", recordedFrames_.size()},
                        {"planningRev", planningRevision_},
                        {"agents", agentRows()},
                        {"obstacles", boxRows()},
                        {"plans", std::move(plans)},
                        {"trails", std::move(trails)}};
  if (const auto it = npcs_.find(selected); it != npcs_.end())
    answer["selected"] = selectedDetails(it->second, selected);
  return answer;
}

Result<nlohmann::json> WorldSession::replay() const {
  if (recordedFrames_.empty()) return Error{"nothing was recorded; press record, let the world run, then save"};
  return replayDocument(levelJson(*asset_, world_.planningGrid(), settings_.levelName), recordedFrames_,
                        world_.def().fixedStepSeconds, settings_.levelName + " (recorded in sgrl serve)");
}

}  // namespace sgrl::serve
