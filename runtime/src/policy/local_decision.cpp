#include "policy/local_decision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sgrl/portable_math.h"

namespace sgrl::detail {

Status checkDecisionParts(const DecisionParts& parts, const char* who) {
  const Policy& sa = *parts.sa;
  if (sa.actionCount() == 0 || sa.mdp() != MdpKind::SubgoalApproaching)
    return Error{std::string(who) +
                 ": the sa policy is empty or not a subgoal-approaching policy; pass the SA policy "
                 "(mdp \"sa\") of the policy file or NavAsset::saPolicy()"};
  const Policy* oa = parts.oa;
  if (oa == nullptr) return {};
  if (oa->actionCount() == 0 || oa->mdp() != MdpKind::ObstacleAvoiding)
    return Error{std::string(who) +
                 ": the oa policy is empty or not an obstacle-avoiding policy; pass the OA policy "
                 "(mdp \"oa\") or null for SA only"};
  // The OA basis divides each reading by D_max; readings of another range would reach
  // the policy outside the scale it was trained on.
  const double range = parts.sensors->settings().range;
  for (const InputNormalisation& input : oa->basisSpec().inputs) {
    if (input.scale != range)
      return Error{std::string(who) + ": the oa policy was trained for sensor range " + std::to_string(input.scale) +
                   " (its basis input scale), the sensors have range " + std::to_string(range) +
                   "; set SensorSettings::range to the policy's range or train a policy for this range"};
  }
  return {};
}

namespace {

/// The policy's greedy action, or the best action not refused (lowest index on ties).
Action chooseAction(const Policy& policy, Span<const double> raw, const PreviousDecision& previous) {
  constexpr std::uint8_t kAllRefused = (1u << kActionCount) - 1;
  if (previous.refusedActions == 0 || previous.refusedActions == kAllRefused)
    return policy.greedyAction(raw, previous.action).value();
  std::array<double, kActionCount> q{};
  (void)policy.qValues(raw, previous.action, q);  // checked parts: cannot fail
  std::optional<Action> best;
  for (Action a : kAllActions) {
    if (previous.refusedActions & actionBit(a)) continue;
    if (!best || q[static_cast<std::size_t>(actionIndex(a))] > q[static_cast<std::size_t>(actionIndex(*best))])
      best = a;
  }
  return *best;
}

}  // namespace

bool wayClear(const PhysicsScene& scene, Vec2 from, Vec2 target, double radius, double reach, BodyId self) {
  const double dx = target.x - from.x;
  const double dy = target.y - from.y;
  const double length = portableHypot(dx, dy);
  if (length == 0.0) return true;
  const Vec2 along{dx / length, dy / length};
  const Vec2 across{-along.y, along.x};
  const double distance = std::min(length, reach);
  constexpr int kRaysPerSide = 2;  // rays at 0, r/2 and r on each side
  for (int i = -kRaysPerSide; i <= kRaysPerSide; ++i) {
    const double offset = radius * i / kRaysPerSide;
    const Vec2 start{from.x + across.x * offset, from.y + across.y * offset};
    if (scene.rayDistance(start, along, distance, self) < distance) return false;
  }
  return true;
}

LocalDecision decide(const PhysicsScene& scene, const DecisionParts& parts, const RobotPose& pose, const Vec2* subgoal,
                     std::size_t subgoalIndex, const PreviousDecision& previous, BodyId self) {
  LocalDecision d;
  d.subgoalIndex = subgoalIndex;
  d.readings = parts.sensors->read(scene, pose, self);
  if (subgoal != nullptr) {
    d.subgoalDistance = portableHypot(subgoal->x - pose.x, subgoal->y - pose.y);
    d.subgoalAngle = signedAngleTo(pose.theta, subgoal->x - pose.x, subgoal->y - pose.y);
  }
  const MdpKind acting = previous.action ? previous.mdp : MdpKind::SubgoalApproaching;
  d.mdp = parts.oa != nullptr ? chooseMdp(d.readings, parts.arbitration, acting) : MdpKind::SubgoalApproaching;
  if (d.mdp == MdpKind::ObstacleAvoiding && parts.arbitration.handOver == HandOverRule::BlockedWay &&
      subgoal != nullptr &&
      wayClear(scene, {pose.x, pose.y}, *subgoal, parts.robotRadius, parts.sensors->settings().range, self))
    d.mdp = MdpKind::SubgoalApproaching;
  // checkDecisionParts matched each policy to its MDP, whose state has exactly these
  // inputs, so the policy's queries cannot fail here.
  if (d.mdp == MdpKind::ObstacleAvoiding) {
    d.action = chooseAction(*parts.oa, d.readings, previous);
  } else {
    const double state[] = {d.subgoalDistance, d.subgoalAngle};
    d.action = chooseAction(*parts.sa, state, previous);
  }
  return d;
}

}  // namespace sgrl::detail
