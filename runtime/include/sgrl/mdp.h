#pragma once
// The two MDPs of the local planner (paper Table 1, Table 2; docs/conventions.md section 7) as
// pure functions on plain numbers, plus the SA/OA arbitration of paper Fig. 5.
//
// Units: distances and sensor readings in world units (cells at the default cell
// size 1), angles in radians. Actions are sgrl::Action (sgrl/action.h); "no previous
// action" is std::nullopt.
//
// SA (subgoal approaching): raw state (d_g, a_g): distance to the current subgoal
//   (>= 0) and the signed angle from the heading to it, in [-pi, pi], positive when
//   the subgoal is on the left. Basis inputs: d~ = min(d_g / d_norm, 1) and the
//   SIGNED a_g / pi (the sign must reach the basis, conventions 7.1).
// OA (obstacle avoiding): raw state (S1..S6): sensor readings in (0, D_max], sensors
//   1-3 on the left, 4-6 on the right (conventions 6). Basis inputs S_i / D_max. The default
//   OA basis also reads the previous action (two indicator features).
//
// Each parameter has one home: D_max is the sensors' range (SensorSettings::range; the
// OA basis stores it as its inputs' scale), D_sa the arbitration's safe distance
// (ArbitrationSettings::safeDistance; the comparative reward reads it from there, so the
// OA policy is trained for the zone it will act in).
//
// Rewards are evaluated on the transition (s, a, s'): pass the state REACHED by the
// action (s') and whether the action collided. Terminal transitions (collision,
// leaving the map, reaching the SA goal) must not bootstrap in LSTDQ.
//
// Everything here is allocation-free except the *BasisSpec() factories.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "sgrl/action.h"
#include "sgrl/basis.h"
#include "sgrl/result.h"
#include "sgrl/span.h"

namespace sgrl {

struct SensorSettings;  // sgrl/sensors.h: the home of D_max

/// Which MDP a policy solves / which one acts.
enum class MdpKind {
  SubgoalApproaching,  ///< "sa"
  ObstacleAvoiding,    ///< "oa"
};
/// "sa" / "oa" (policy files); parseMdpKind fails (BadArgument) for other names, and the
/// message lists the accepted ones (callers prefix the file or option it came from).
const char* mdpKindName(MdpKind kind);
Result<MdpKind> parseMdpKind(const std::string& name);

/// Number of raw inputs of each MDP's state: SA 2, OA 6.
inline constexpr int kSaInputCount = 2;
inline constexpr int kOaInputCount = 6;

/// Signed angle from heading to the direction (dx, dy), in [-pi, pi], positive when the
/// target is on the left (counter-clockwise). heading in radians, any value; (dx, dy) in
/// world units (target minus robot). Returns 0 for dx = dy = 0.
double signedAngleTo(double heading, double dx, double dy);

// ------------------------------------------------------------------- arbitration

/// When OA may act (ArbitrationSettings::handOver).
enum class HandOverRule : std::uint8_t {
  /// Paper Fig. 5: OA acts while the nearest reading is below D_sa.
  NearestReading,
  /// OA acts only while the nearest reading is below D_sa AND the way to the current
  /// subgoal is not clear: a disk of the robot's radius swept from the robot straight
  /// towards the subgoal, up to the sensor range, would touch something. Walls the plan
  /// already passes at a safe distance then leave SA in charge, so a robot in a corridor
  /// narrower than 2 D_sa still heads for its subgoal; an obstacle the plan did not know
  /// of, on the way, hands over to OA as in the paper (docs/real-scale.md).
  BlockedWay,
};

/// Paper Fig. 5. Also the home of D_sa for the OA comparative reward (Table 2).
struct ArbitrationSettings {
  /// D_sa: OA takes over when S_min < this; world units, finite, >= 0.
  double safeDistance = 1.5;
  /// Once OA acts, it keeps acting until S_min >= safeDistance + releaseMargin; world
  /// units, finite, >= 0. The default 0 is the paper's rule (OA exactly while S_min < D_sa).
  /// A margin such as 0.5 damps the hand-overs between the policies near D_sa, which tend
  /// to reverse the turn: on the building routes of docs/nav-world-results.md it lowers
  /// the action-switching frequency by about a tenth, but one route in 80 then circled its
  /// goal (conventions 7.7).
  double releaseMargin = 0.0;
  /// Move on from an intermediate subgoal within this distance; world units, finite, >= 0.
  double subgoalTolerance = 1.5;
  /// The final goal is reached within this distance; world units, finite, >= 0.
  double finalGoalTolerance = 0.5;
  /// When OA may act; the default is the paper's rule.
  HandOverRule handOver = HandOverRule::NearestReading;
  /// Ok, or a BadArgument error naming the first bad field, its value and the limits.
  Status validate() const;
};

/// Paper Fig. 5: OA when the smallest reading is below D_sa, else SA; with acting == OA (the
/// policy of the decision before), OA while it is below D_sa + releaseMargin. readings.size() == 6.
MdpKind chooseMdp(Span<const double> readings, const ArbitrationSettings& settings = {},
                  MdpKind acting = MdpKind::SubgoalApproaching);
/// Tolerance for the current subgoal: finalGoalTolerance for the last one, else subgoalTolerance.
inline double subgoalToleranceFor(bool isFinalGoal, const ArbitrationSettings& settings = {}) {
  return isFinalGoal ? settings.finalGoalTolerance : settings.subgoalTolerance;
}
/// True when the robot is within tolerance (distance < tolerance) of the current subgoal.
inline bool subgoalReached(double distance, bool isFinalGoal, const ArbitrationSettings& settings = {}) {
  return distance < subgoalToleranceFor(isFinalGoal, settings);
}

// ---------------------------------------------------------------------------- SA

struct SaSettings {
  double distanceNorm = 10.0;  ///< d_norm, world units, > 0
  double goalTolerance = 1.5;  ///< d_n: reward +goalReward when d_g < d_n; world units
  double goalReward = 10.0;    ///< reward on reaching the goal
  /// |a_g| above this: subgoal behind, reward -a~; radians. pi / 2, the digits written
  /// out for C++17 consumers (equal to std::numbers::pi / 2, checked in mdp.cpp).
  double behindThreshold = 3.141592653589793238462643383279502884 / 2.0;
};

/// Basis inputs (d~, a_g / pi) of the SA state; same normalisation as saBasisSpec().
std::array<double, kSaInputCount> saBasisInputs(double distance, double angle, const SaSettings& settings = {});
/// SA reward (conventions 7.2) with a~ = |a_g| / pi, d~ = min(d_g / d_norm, 1):
///   +goalReward if d_g < d_n; else -a~ if |a_g| > behindThreshold; else 1 - d~ - a~.
double saReward(double distance, double angle, const SaSettings& settings = {});
/// The SA goal test (terminal transition): d_g < d_n.
inline bool saReachedGoal(double distance, const SaSettings& settings = {}) {
  return distance < settings.goalTolerance;
}
/// Polynomial basis of order 4 on (d_g, a_g): 15 state features. Raw inputs (d_g, a_g).
BasisSpec saBasisSpec(const SaSettings& settings = {}, int order = 4);

// ---------------------------------------------------------------------------- OA

enum class OaRewardKind {
  Concise,           ///< collisionReward on collision, else 0
  ComparativeValue,  ///< paper Table 2 (see oaComparativeReward)
};
/// "concise" / "comparative"; parseOaRewardKind fails (BadArgument) for other names,
/// listing the accepted ones.
const char* oaRewardKindName(OaRewardKind kind);
Result<OaRewardKind> parseOaRewardKind(const std::string& name);

struct OaSettings {
  OaRewardKind reward = OaRewardKind::Concise;  ///< default (conventions 7.4): concise plus penalty
  bool actionChangePenalty = true;              ///< add -penalty when the action differs from the previous one
  double penalty = 0.1;                         ///< size of the action-change penalty (>= 0); paper: 0.2
  bool previousActionFeatures = true;           ///< basis appends "previous was left/right" (86 terms)
  double collisionReward = -4.0;                ///< concise reward on collision, and Table 2 row 1
  double comparativeScale = 0.9;                ///< P of Table 2
  double brakeDistance = 0.5;                   ///< D_ur of Table 2, world units (D_sa: ArbitrationSettings)
  double tieTolerance = 1e-9;                   ///< readings closer than this count as equal (Table 2 rows 3-4)

  /// The default variant (conventions 7.5): previous-action features on, penalty 0.1.
  static OaSettings defaults(OaRewardKind reward = OaRewardKind::Concise);
  /// The paper's exact variant: the 6-reading state only (84 terms), penalty 0.2.
  static OaSettings paper(OaRewardKind reward = OaRewardKind::Concise);
};

/// Basis inputs S_i / D_max (clamped to [0, 1]), D_max = sensors.range; readings.size() == 6.
std::array<double, kOaInputCount> oaBasisInputs(Span<const double> readings, const SensorSettings& sensors);
/// Paper Table 2, conditions checked in order (S_min = min S_i; S_l1 <= S_l2 <= S_l3 the
/// sorted left readings S1..S3, S_r1 <= S_r2 <= S_r3 the sorted right readings S4..S6):
///   1. S_min < D_ur                         -> collisionReward (-4)
///   2. S_min >= D_sa                        -> 0   (paper: S_min > D_sa; at equality
///                                                   row 3 would also give 0)
///   3. S_l1 != S_r1                         -> -P * (D_sa - min(S_l1, S_r1))
///   4. S_l2 != S_r2                         -> -P * (D_sa - min(S_l2, S_r2))
///   5. otherwise                            -> -P * (D_sa - min(S_l3, S_r3))
/// Rows 3-5 apply only when S_min < D_sa (rows 1-2 failed). Rows 4-5 are taken
/// literally: they may be positive when the second/third minima exceed D_sa.
/// readings.size() == 6. D_sa is arbitration.safeDistance. No collision term: see oaReward.
double oaComparativeReward(Span<const double> readings, const OaSettings& settings = {},
                           const ArbitrationSettings& arbitration = {});
/// Full OA reward of one transition: base reward (concise: collisionReward if collided
/// else 0; comparative: collisionReward if collided else Table 2 on the readings of s')
/// plus, if enabled, -penalty when there is a previous action and action differs from it.
double oaReward(Span<const double> readings, bool collided, Action action, std::optional<Action> previousAction,
                const OaSettings& settings = {}, const ArbitrationSettings& arbitration = {});
/// Polynomial basis of order 3 on S1..S6 (84 terms), plus the two previous-action
/// indicators when settings.previousActionFeatures (86 terms). Every input's scale is
/// D_max = sensors.range (the policy file and the .nav keep it there).
BasisSpec oaBasisSpec(const SensorSettings& sensors, const OaSettings& settings = {}, int order = 3);

}  // namespace sgrl
