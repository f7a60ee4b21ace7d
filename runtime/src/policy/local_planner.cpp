// The Fig. 5 local planner: SA/OA arbitration along a subgoal sequence (conventions 7.7).
#include "sgrl/local_planner.h"

#include <cmath>
#include <string>
#include <utility>

namespace sgrl {

namespace {

Status checkPolicies(const RangeSensors& sensors, const Policy& sa, const Policy* oa) {
  if (sa.actionCount() == 0 || sa.mdp() != MdpKind::SubgoalApproaching)
    return Error{
        "local planner: the sa policy is empty or not a subgoal-approaching policy; pass the SA policy "
        "(mdp \"sa\") of the policy file or NavAsset::saPolicy()"};
  if (oa == nullptr) return {};
  if (oa->actionCount() == 0 || oa->mdp() != MdpKind::ObstacleAvoiding)
    return Error{
        "local planner: the oa policy is empty or not an obstacle-avoiding policy; pass the OA policy "
        "(mdp \"oa\") or null for SA only"};
  // The OA basis divides each reading by D_max; readings of another range would reach
  // the policy outside the scale it was trained on.
  const double range = sensors.settings().range;
  for (const InputNormalisation& input : oa->basisSpec().inputs) {
    if (input.scale != range)
      return Error{"local planner: the oa policy was trained for sensor range " + std::to_string(input.scale) +
                   " (its basis input scale), the sensors have range " + std::to_string(range) +
                   "; set SensorSettings::range to the policy's range or train a policy for this range"};
  }
  return {};
}

}  // namespace

Result<LocalPlanner> LocalPlanner::create(const PhysicsScene& scene, const RangeSensors& sensors,
                                          const RobotSettings& robot, const Policy& sa, const Policy* oa,
                                          std::vector<Vec2> subgoals, RobotPose start,
                                          const ArbitrationSettings& arbitration, BodyId self) {
  if (Status s = robot.validate(); !s) return Error{"local planner: " + s.message()};
  if (Status s = arbitration.validate(); !s) return Error{"local planner: " + s.message()};
  if (Status s = checkPolicies(sensors, sa, oa); !s) return s.error();
  return LocalPlanner(scene, sensors, robot, sa, oa, std::move(subgoals), start, arbitration, self);
}

LocalPlanner::LocalPlanner(const PhysicsScene& scene, const RangeSensors& sensors, const RobotSettings& robot,
                           const Policy& sa, const Policy* oa, std::vector<Vec2> subgoals, RobotPose start,
                           const ArbitrationSettings& arbitration, BodyId self)
    : scene_(scene),
      sensors_(sensors),
      robot_(robot),
      sa_(sa),
      oa_(oa),
      subgoals_(std::move(subgoals)),
      arbitration_(arbitration),
      self_(self),
      pose_(start) {
  passReachedSubgoals();
}

void LocalPlanner::passReachedSubgoals() {
  while (subgoal_ < subgoals_.size()) {
    const Vec2 g = subgoals_[subgoal_];
    const bool isFinal = subgoal_ + 1 == subgoals_.size();
    if (!subgoalReached(std::hypot(g.x - pose_.x, g.y - pose_.y), isFinal, arbitration_)) return;
    ++subgoal_;
  }
  arrived_ = true;
}

LocalDecision LocalPlanner::decide() const {
  LocalDecision d;
  d.subgoalIndex = subgoal_;
  d.readings = sensors_.read(scene_, pose_, self_);
  if (subgoal_ < subgoals_.size()) {
    const Vec2 g = subgoals_[subgoal_];
    d.subgoalDistance = std::hypot(g.x - pose_.x, g.y - pose_.y);
    d.subgoalAngle = signedAngleTo(pose_.theta, g.x - pose_.x, g.y - pose_.y);
  }
  d.mdp = oa_ != nullptr ? chooseMdp(d.readings, arbitration_) : MdpKind::SubgoalApproaching;
  // create() matched each policy to its MDP, whose state has exactly these inputs, so
  // greedyAction cannot fail here.
  if (d.mdp == MdpKind::ObstacleAvoiding) {
    d.action = oa_->greedyAction(d.readings, previousAction_).value();
  } else {
    const double state[] = {d.subgoalDistance, d.subgoalAngle};
    d.action = sa_.greedyAction(state, previousAction_).value();
  }
  return d;
}

LocalStep LocalPlanner::step() {
  LocalStep s;
  s.from = pose_;
  s.to = pose_;
  if (finished()) {
    s.collided = collided_;
    return s;
  }
  s.decision = decide();
  const DecisionResult motion = runDecision(scene_, pose_, s.decision.action, robot_, self_);
  if (previousAction_ && *previousAction_ != s.decision.action) ++actionChanges_;
  if (s.decision.mdp == MdpKind::ObstacleAvoiding) ++oaDecisions_;
  previousAction_ = s.decision.action;
  ++decisions_;
  pose_ = motion.pose;
  s.to = pose_;
  if (motion.collided()) {
    collided_ = true;
    s.collided = true;
    return s;
  }
  passReachedSubgoals();
  s.arrived = arrived_;
  return s;
}

}  // namespace sgrl
