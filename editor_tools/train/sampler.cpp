#include "train/sampler.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "sgrl/physics_scene.h"
#include "sgrl/portable_math.h"
#include "sgrl/robot_motion.h"

namespace sgrl::tools {

namespace {

constexpr int kMaxStartAttempts = 100000;
constexpr int kMaxSubgoalAttempts = 200;
constexpr std::size_t kProgressEvery = 2000;

// Draws shared by both samplers, always in the same order for a given seed.
class EpisodeDraws {
 public:
  EpisodeDraws(const SamplingSettings& settings, std::uint64_t seed) : settings_(settings), rng_(seed) {}

  std::optional<RobotPose> startPose(const PhysicsScene& scene) {
    std::uniform_real_distribution<double> x(scene.worldMin().x, scene.worldMax().x);
    std::uniform_real_distribution<double> y(scene.worldMin().y, scene.worldMax().y);
    std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
    for (int attempt = 0; attempt < kMaxStartAttempts; ++attempt) {
      RobotPose pose;
      pose.x = x(rng_);
      pose.y = y(rng_);
      pose.theta = heading(rng_);
      if (!robotCollides(scene, pose, settings_.robot)) return pose;
    }
    return std::nullopt;
  }

  Action action() { return actionFromIndex(std::uniform_int_distribution<int>(0, kActionCount - 1)(rng_)); }

  /// A subgoal 2-10 units from pose, inside the map and not in a blocked cell.
  std::optional<Vec2> subgoal(const Grid& map, const PhysicsScene& scene, const RobotPose& pose) {
    std::uniform_real_distribution<double> distance(settings_.minSubgoalDistance, settings_.maxSubgoalDistance);
    std::uniform_real_distribution<double> direction(-std::numbers::pi, std::numbers::pi);
    for (int attempt = 0; attempt < kMaxSubgoalAttempts; ++attempt) {
      const double d = distance(rng_);
      const double a = direction(rng_);
      const Vec2 p{pose.x + d * portableCos(a), pose.y + d * portableSin(a)};
      if (!scene.insideMap(p)) continue;
      const Cell c = map.worldToCell(p);
      if (map.free(c.x, c.y)) return p;
    }
    return std::nullopt;
  }

 private:
  const SamplingSettings& settings_;
  std::mt19937_64 rng_;
};

Error noStartPose(const SamplingSettings& settings) {
  return Error{"sampling: found no collision-free start pose for the robot (radius " +
               std::to_string(settings.robot.radius) +
               ") on the training map; use a map with free space at least one robot diameter wide"};
}

EpisodeEnd collisionKind(const DecisionResult& motion) {
  return motion.contact && motion.contact->kind == BodyKind::Boundary ? EpisodeEnd::LeftMap : EpisodeEnd::Collision;
}

void count(SamplingStats& stats, EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::Collision: ++stats.collisions; break;
    case EpisodeEnd::LeftMap: ++stats.leftMap; break;
    case EpisodeEnd::SubgoalReached: ++stats.subgoalsReached; break;
    case EpisodeEnd::TimeLimit: ++stats.timeLimits; break;
    case EpisodeEnd::None: break;
  }
}

void report(const SamplingProgress& progress, std::size_t done, std::size_t total) {
  if (progress && (done % kProgressEvery == 0 || done == total)) progress(done, total);
}

std::vector<PhysicsScene> buildScenes(std::span<const Grid> maps) {
  std::vector<PhysicsScene> scenes;
  scenes.reserve(maps.size());
  for (const Grid& map : maps) scenes.emplace_back(map);
  return scenes;
}

}  // namespace

Status SamplingSettings::validate() const {
  if (sampleCount < 1) return Error{"sampling: samples must be >= 1"};
  if (decisionsPerAction < 1)
    return Error{"sampling: decisions per action = " + std::to_string(decisionsPerAction) + "; give >= 1"};
  if (!(minSubgoalDistance > 0.0 && minSubgoalDistance <= maxSubgoalDistance && std::isfinite(maxSubgoalDistance)))
    return Error{"sampling: subgoal distance range [" + std::to_string(minSubgoalDistance) + ", " +
                 std::to_string(maxSubgoalDistance) + "]; give 0 < min <= max, finite"};
  if (maxEpisodeDecisions < 1)
    return Error{"sampling: max episode decisions = " + std::to_string(maxEpisodeDecisions) + "; give >= 1"};
  if (Status s = robot.validate(); !s) return s;
  if (Status s = sensors.validate(); !s) return s;
  if (Status s = arbitration.validate(); !s) return s;
  return {};
}

Result<OaSamples> sampleOa(std::span<const Grid> maps, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress) {
  if (Status s = settings.validate(); !s) return Error{s.message()};
  if (maps.empty()) return Error{"sampling: no training map"};
  const std::vector<PhysicsScene> scenes = buildScenes(maps);
  const Result<RangeSensors> sensors = RangeSensors::create(settings.sensors);
  if (!sensors) return sensors.error();
  EpisodeDraws draws(settings, seed);
  const PhysicsScene* current = &scenes[0];

  OaSamples out;
  out.transitions.reserve(settings.sampleCount);
  bool inEpisode = false;
  RobotPose pose;
  SensorReadings readings{};
  Action previousAction = Action::Forward, action = Action::Forward;
  int holdLeft = 0, decisions = 0;
  while (out.transitions.size() < settings.sampleCount) {
    if (!inEpisode) {
      current = &scenes[out.stats.episodes % scenes.size()];
      std::optional<RobotPose> start = draws.startPose(*current);
      if (!start) return noStartPose(settings);
      pose = *start;
      previousAction = draws.action();
      readings = sensors->read(*current, pose);
      holdLeft = 0;
      decisions = 0;
      inEpisode = true;
      ++out.stats.episodes;
    }
    if (holdLeft == 0) {
      action = draws.action();
      holdLeft = settings.decisionsPerAction;
    }
    const PhysicsScene& scene = *current;
    const DecisionResult motion = runDecision(scene, pose, action, settings.robot);
    OaTransition t;
    t.state = readings;
    t.previousAction = previousAction;
    t.action = action;
    t.next = sensors->read(scene, motion.pose);
    t.terminal = motion.collided();
    t.reward = oaReward(t.next, t.terminal, action, previousAction, settings.oa, settings.arbitration);
    t.episode = static_cast<std::uint32_t>(out.stats.episodes - 1);
    t.from = pose;
    t.to = motion.pose;
    --holdLeft;
    ++decisions;
    if (t.terminal) {
      t.end = collisionKind(motion);
    } else if (decisions >= settings.maxEpisodeDecisions) {
      t.end = EpisodeEnd::TimeLimit;
    }
    count(out.stats, t.end);
    inEpisode = t.end == EpisodeEnd::None;
    pose = motion.pose;
    readings = t.next;
    previousAction = action;
    out.transitions.push_back(t);
    report(progress, out.transitions.size(), settings.sampleCount);
  }
  return out;
}

Result<SaSamples> sampleSa(std::span<const Grid> maps, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress) {
  if (Status s = settings.validate(); !s) return Error{s.message()};
  if (maps.empty()) return Error{"sampling: no training map"};
  const std::vector<PhysicsScene> scenes = buildScenes(maps);
  EpisodeDraws draws(settings, seed);
  std::size_t current = 0;

  SaSamples out;
  out.transitions.reserve(settings.sampleCount);
  bool inEpisode = false;
  RobotPose pose;
  Vec2 goal;
  Action action = Action::Forward;
  int holdLeft = 0, decisions = 0;
  const auto distanceTo = [&](const RobotPose& p) { return portableHypot(goal.x - p.x, goal.y - p.y); };
  const auto angleTo = [&](const RobotPose& p) { return signedAngleTo(p.theta, goal.x - p.x, goal.y - p.y); };
  while (out.transitions.size() < settings.sampleCount) {
    if (!inEpisode) {
      std::optional<Vec2> subgoal;
      current = out.stats.episodes % scenes.size();
      for (int attempt = 0; attempt < 100 && !subgoal; ++attempt) {
        std::optional<RobotPose> start = draws.startPose(scenes[current]);
        if (!start) return noStartPose(settings);
        pose = *start;
        subgoal = draws.subgoal(maps[current], scenes[current], pose);
      }
      if (!subgoal)
        return Error{"sampling: found no free subgoal 2-10 units from any start pose; the training map is too cramped"};
      goal = *subgoal;
      holdLeft = 0;
      decisions = 0;
      inEpisode = true;
      ++out.stats.episodes;
    }
    if (holdLeft == 0) {
      action = draws.action();
      holdLeft = settings.decisionsPerAction;
    }
    const DecisionResult motion = runDecision(scenes[current], pose, action, settings.robot);
    SaTransition t;
    t.distance = distanceTo(pose);
    t.angle = angleTo(pose);
    t.action = action;
    t.nextDistance = distanceTo(motion.pose);
    t.nextAngle = angleTo(motion.pose);
    t.subgoal = goal;
    t.reward = saReward(t.nextDistance, t.nextAngle, settings.sa);
    t.episode = static_cast<std::uint32_t>(out.stats.episodes - 1);
    t.from = pose;
    t.to = motion.pose;
    --holdLeft;
    ++decisions;
    if (motion.collided()) {
      t.end = collisionKind(motion);
    } else if (saReachedGoal(t.nextDistance, settings.sa)) {
      t.end = EpisodeEnd::SubgoalReached;
    } else if (decisions >= settings.maxEpisodeDecisions) {
      t.end = EpisodeEnd::TimeLimit;
    }
    t.terminal = t.end == EpisodeEnd::Collision || t.end == EpisodeEnd::LeftMap || t.end == EpisodeEnd::SubgoalReached;
    count(out.stats, t.end);
    pose = motion.pose;
    inEpisode = t.end == EpisodeEnd::None;
    if (t.end == EpisodeEnd::SubgoalReached) {
      // Keep going from here towards a new subgoal; restart only if none fits.
      if (std::optional<Vec2> next = draws.subgoal(maps[current], scenes[current], pose)) {
        goal = *next;
        inEpisode = true;
      }
    }
    out.transitions.push_back(t);
    report(progress, out.transitions.size(), settings.sampleCount);
  }
  return out;
}

Result<OaSamples> sampleOa(const Grid& map, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress) {
  return sampleOa(std::span<const Grid>(&map, 1), settings, seed, progress);
}

Result<SaSamples> sampleSa(const Grid& map, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress) {
  return sampleSa(std::span<const Grid>(&map, 1), settings, seed, progress);
}

Result<SampleSet> toSampleSet(const Basis& basis, const std::vector<OaTransition>& transitions) {
  if (basis.inputCount() != kOaInputCount) return Error{"OA samples need a basis with 6 inputs"};
  SampleSet set(basis.stateFeatureCount(), kActionCount);
  set.reserve(transitions.size());
  for (const OaTransition& t : transitions) {
    if (Status s =
            set.addRaw(basis, t.state, t.previousAction, actionIndex(t.action), t.reward, t.next, t.action, t.terminal);
        !s)
      return Error{s.message()};
  }
  return set;
}

Result<SampleSet> toSampleSet(const Basis& basis, const std::vector<SaTransition>& transitions) {
  if (basis.inputCount() != kSaInputCount) return Error{"SA samples need a basis with 2 inputs"};
  SampleSet set(basis.stateFeatureCount(), kActionCount);
  set.reserve(transitions.size());
  for (const SaTransition& t : transitions) {
    const double state[] = {t.distance, t.angle};
    const double next[] = {t.nextDistance, t.nextAngle};
    if (Status s =
            set.addRaw(basis, state, std::nullopt, actionIndex(t.action), t.reward, next, std::nullopt, t.terminal);
        !s)
      return Error{s.message()};
  }
  return set;
}

}  // namespace sgrl::tools
