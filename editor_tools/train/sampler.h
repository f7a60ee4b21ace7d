#pragma once
// Random-policy sample collection for the SA and OA MDPs (paper 3.4.3, 4.2;
// docs/conventions.md sections 7 and 8.5).
//
// Protocol (one std::mt19937_64 per call, draws in a fixed order, so the same map,
// settings and seed give the same transitions bit for bit):
//   * An episode starts at a random pose: x, y uniform over the map's world rectangle,
//     heading uniform in [-pi, pi), redrawn until the robot's disk overlaps nothing.
//     Its "previous action" is drawn uniformly from the three actions, as if the robot
//     had been moving before (the OA penalty and previous-action features need one).
//   * Actions are random: a new one, uniform over the three, is drawn every
//     decisionsPerAction decisions (2 = every 1 s at the 0.5 s decision interval; the
//     new draw may repeat the old action). Every episode starts with a fresh draw.
//   * One decision = one transition (s, a, r, s'), the motion run by runDecision with a
//     collision check after every 0.1 s substep.
//   * Terminal transitions (phi(s') = 0 in LSTDQ): a collision with the map, and leaving
//     the map (the disk touching the boundary frame: outside the map is blocked). The
//     next transition starts a new episode at a new random pose.
//   * SA only: a random subgoal 2-10 units away (uniform distance, uniform direction,
//     inside the map, not in a blocked cell) at every episode start. Reaching it
//     (d_g' < SaSettings::goalTolerance) is terminal with reward +10; the episode then
//     goes on from the same pose with a new subgoal (no restart: the robot keeps its
//     motion, as between subgoals on a real route).
//   * An episode that reaches maxEpisodeDecisions without ending restarts at a random
//     pose; its last transition is NOT terminal (the robot was stopped, not failed).
//
// Rewards: SA saReward(d_g', a_g') (sgrl/mdp.h; a collision adds nothing: the SA state
// cannot see obstacles); OA oaReward(readings of s', collided, a, previous action).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/mdp.h"
#include "sgrl/result.h"
#include "sgrl/robot.h"
#include "sgrl/sensors.h"
#include "train/lstdq.h"

namespace sgrl::tools {

struct SamplingSettings {
  std::size_t sampleCount = 60000;  ///< transitions to collect, >= 1
  int decisionsPerAction = 2;       ///< decisions one random action is held, >= 1
  double minSubgoalDistance = 2.0;  ///< SA subgoal distance range, world units, 0 < min <= max
  double maxSubgoalDistance = 10.0;
  int maxEpisodeDecisions = 500;  ///< restart (non-terminal) after this many decisions, >= 1
  RobotSettings robot;
  SensorSettings sensors;
  SaSettings sa;
  OaSettings oa;
  /// D_sa of the comparative OA reward: the zone the policy will act in (the planner's arbitration).
  ArbitrationSettings arbitration;
  /// Ok, or an error naming the first bad field.
  Status validate() const;
};

/// Why an episode ended at a transition.
enum class EpisodeEnd : std::uint8_t { None, Collision, LeftMap, SubgoalReached, TimeLimit };

struct OaTransition {
  SensorReadings state{};                   ///< S1..S6 of s, world units
  Action previousAction = Action::Forward;  ///< action before s (drawn at an episode start)
  Action action = Action::Forward;          ///< a
  double reward = 0.0;
  SensorReadings next{};  ///< S1..S6 of s' (its previous action is `action`)
  bool terminal = false;  ///< collision or left the map
  EpisodeEnd end = EpisodeEnd::None;
  std::uint32_t episode = 0;  ///< 0-based episode number
  RobotPose from;             ///< pose of s
  RobotPose to;               ///< pose of s' (where the motion stopped on a collision)
};

struct SaTransition {
  double distance = 0.0;  ///< d_g of s, world units
  double angle = 0.0;     ///< a_g of s, radians, positive = subgoal on the left
  Action action = Action::Forward;
  double reward = 0.0;
  double nextDistance = 0.0;  ///< d_g of s' (to the same subgoal)
  double nextAngle = 0.0;
  bool terminal = false;  ///< collision, left the map, or subgoal reached
  EpisodeEnd end = EpisodeEnd::None;
  std::uint32_t episode = 0;
  RobotPose from;  ///< pose of s
  RobotPose to;    ///< pose of s'
  Vec2 subgoal;    ///< the subgoal of s and s'
};

struct SamplingStats {
  std::size_t episodes = 0;
  std::size_t collisions = 0;
  std::size_t leftMap = 0;
  std::size_t subgoalsReached = 0;  ///< SA only
  std::size_t timeLimits = 0;
};

/// Called now and then with (samples collected, samples wanted).
using SamplingProgress = std::function<void(std::size_t done, std::size_t total)>;

struct OaSamples {
  std::vector<OaTransition> transitions;
  SamplingStats stats;
};
struct SaSamples {
  std::vector<SaTransition> transitions;
  SamplingStats stats;
};

/// Collects OA transitions on map. Errors: invalid settings, or no collision-free start
/// pose found (the map has no room for the robot).
Result<OaSamples> sampleOa(const Grid& map, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress = {});
/// Collects SA transitions on map (same errors).
Result<SaSamples> sampleSa(const Grid& map, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress = {});
/// The same over several maps: episode e runs on maps[e % maps.size()] (maps not empty).
Result<OaSamples> sampleOa(std::span<const Grid> maps, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress = {});
Result<SaSamples> sampleSa(std::span<const Grid> maps, const SamplingSettings& settings, std::uint64_t seed,
                           const SamplingProgress& progress = {});

/// The LSTDQ sample set of transitions under basis (oaBasisSpec / saBasisSpec).
Result<SampleSet> toSampleSet(const Basis& basis, const std::vector<OaTransition>& transitions);
Result<SampleSet> toSampleSet(const Basis& basis, const std::vector<SaTransition>& transitions);

}  // namespace sgrl::tools
