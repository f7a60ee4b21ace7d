#include "sgrl/mdp.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sgrl/sensors.h"

#include "sgrl/detail/assert.h"
#include "sgrl/portable_math.h"

namespace sgrl {
namespace {

constexpr double kPi = std::numbers::pi;
// The header spells pi out for C++17 consumers; it must be the same double.
static_assert(SaSettings{}.behindThreshold == std::numbers::pi / 2.0);
static_assert(3.141592653589793238462643383279502884 == std::numbers::pi);

InputNormalisation saDistanceInput(const SaSettings& s) { return {"distance_to_goal", s.distanceNorm, 0.0, 1.0}; }
InputNormalisation saAngleInput() { return {"angle_to_goal", kPi, -1.0, 1.0}; }
// Unnamed so that the per-call use in oaBasisInputs builds no string.
InputNormalisation oaReadingInput(const SensorSettings& sensors) { return {{}, sensors.range, 0.0, 1.0}; }

Status checkDistance(const char* field, double value) {
  if (std::isfinite(value) && value >= 0.0) return {};
  return Error{std::string("arbitration settings: ") + field + " = " + std::to_string(value) +
               " world units; give a finite distance >= 0"};
}

// The three readings of one side, ascending.
std::array<double, 3> sortedSide(Span<const double> readings, std::size_t first) {
  std::array<double, 3> side{readings[first], readings[first + 1], readings[first + 2]};
  std::sort(side.begin(), side.end());
  return side;
}

}  // namespace

const char* mdpKindName(MdpKind kind) { return kind == MdpKind::SubgoalApproaching ? "sa" : "oa"; }

Result<MdpKind> parseMdpKind(const std::string& name) {
  for (MdpKind kind : {MdpKind::SubgoalApproaching, MdpKind::ObstacleAvoiding})
    if (name == mdpKindName(kind)) return kind;
  return Error{"unknown MDP kind \"" + name + "\"; expected \"" + mdpKindName(MdpKind::SubgoalApproaching) +
                   "\" or \"" + mdpKindName(MdpKind::ObstacleAvoiding) + "\"",
               ErrorCode::BadArgument};
}

double signedAngleTo(double heading, double dx, double dy) {
  if (dx == 0.0 && dy == 0.0) return 0.0;
  const double hx = portableCos(heading);
  const double hy = portableSin(heading);
  // atan2(cross, dot) is in [-pi, pi] and positive for a target on the left.
  return portableAtan2(hx * dy - hy * dx, hx * dx + hy * dy);
}

std::array<double, kSaInputCount> saBasisInputs(double distance, double angle, const SaSettings& settings) {
  return {saDistanceInput(settings).apply(distance), saAngleInput().apply(angle)};
}

double saReward(double distance, double angle, const SaSettings& settings) {
  if (distance < settings.goalTolerance) return settings.goalReward;
  const double absAngle = std::abs(angle);
  const double a = absAngle / kPi;
  if (absAngle > settings.behindThreshold) return -a;
  const double d = std::min(distance / settings.distanceNorm, 1.0);
  return 1.0 - d - a;
}

BasisSpec saBasisSpec(const SaSettings& settings, int order) {
  BasisSpec spec;
  spec.kind = BasisKind::Polynomial;
  spec.order = order;
  spec.inputs = {saDistanceInput(settings), saAngleInput()};
  return spec;
}

const char* oaRewardKindName(OaRewardKind kind) { return kind == OaRewardKind::Concise ? "concise" : "comparative"; }

Result<OaRewardKind> parseOaRewardKind(const std::string& name) {
  for (OaRewardKind kind : {OaRewardKind::Concise, OaRewardKind::ComparativeValue})
    if (name == oaRewardKindName(kind)) return kind;
  return Error{"unknown OA reward kind \"" + name + "\"; expected \"" + oaRewardKindName(OaRewardKind::Concise) +
                   "\" or \"" + oaRewardKindName(OaRewardKind::ComparativeValue) + "\"",
               ErrorCode::BadArgument};
}

OaSettings OaSettings::defaults(OaRewardKind reward) {
  OaSettings s;
  s.reward = reward;
  return s;
}

OaSettings OaSettings::paper(OaRewardKind reward) {
  OaSettings s;
  s.reward = reward;
  s.previousActionFeatures = false;
  s.penalty = 0.2;
  return s;
}

std::array<double, kOaInputCount> oaBasisInputs(Span<const double> readings, const SensorSettings& sensors) {
  SGRL_ASSERT(readings.size() == kOaInputCount);
  const InputNormalisation input = oaReadingInput(sensors);
  std::array<double, kOaInputCount> x{};
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = input.apply(readings[i]);
  return x;
}

double oaComparativeReward(Span<const double> readings, const OaSettings& settings,
                           const ArbitrationSettings& arbitration) {
  const double safeDistance = arbitration.safeDistance;
  SGRL_ASSERT(readings.size() == kOaInputCount);
  const std::array<double, 3> left = sortedSide(readings, 0);
  const std::array<double, 3> right = sortedSide(readings, 3);
  const double sMin = std::min(left[0], right[0]);
  if (sMin < settings.brakeDistance) return settings.collisionReward;  // row 1
  if (sMin >= safeDistance) return 0.0;                                // row 2
  const auto differ = [&](std::size_t rank) { return std::abs(left[rank] - right[rank]) > settings.tieTolerance; };
  // Rows 3-5: the first rank at which the two sides differ decides (rank 3 regardless).
  std::size_t rank = 2;
  if (differ(0))
    rank = 0;
  else if (differ(1))
    rank = 1;
  return -settings.comparativeScale * (safeDistance - std::min(left[rank], right[rank]));
}

double oaReward(Span<const double> readings, bool collided, Action action, std::optional<Action> previousAction,
                const OaSettings& settings, const ArbitrationSettings& arbitration) {
  double reward = 0.0;
  if (collided) {
    reward = settings.collisionReward;
  } else if (settings.reward == OaRewardKind::ComparativeValue) {
    reward = oaComparativeReward(readings, settings, arbitration);
  }
  if (settings.actionChangePenalty && previousAction && action != *previousAction) {
    reward -= settings.penalty;
  }
  return reward;
}

BasisSpec oaBasisSpec(const SensorSettings& sensors, const OaSettings& settings, int order) {
  BasisSpec spec;
  spec.kind = BasisKind::Polynomial;
  spec.order = order;
  for (int i = 1; i <= kOaInputCount; ++i) {
    spec.inputs.push_back(oaReadingInput(sensors));
    spec.inputs.back().name = "S" + std::to_string(i);
  }
  if (settings.previousActionFeatures) {
    spec.extras = {ExtraFeature::PreviousActionLeft, ExtraFeature::PreviousActionRight};
  }
  return spec;
}

Status ArbitrationSettings::validate() const {
  if (Status s = checkDistance("safeDistance", safeDistance); !s) return s;
  if (Status s = checkDistance("releaseMargin", releaseMargin); !s) return s;
  if (Status s = checkDistance("subgoalTolerance", subgoalTolerance); !s) return s;
  return checkDistance("finalGoalTolerance", finalGoalTolerance);
}

MdpKind chooseMdp(Span<const double> readings, const ArbitrationSettings& settings, MdpKind acting) {
  SGRL_ASSERT(readings.size() == kOaInputCount);
  const double sMin = *std::min_element(readings.begin(), readings.end());
  const double threshold =
      acting == MdpKind::ObstacleAvoiding ? settings.safeDistance + settings.releaseMargin : settings.safeDistance;
  return sMin < threshold ? MdpKind::ObstacleAvoiding : MdpKind::SubgoalApproaching;
}

}  // namespace sgrl
