// The Fig. 5 local planner: SA/OA arbitration along a subgoal sequence (conventions 7.7).
#include "sgrl/local_planner.h"

#include <cmath>
#include <utility>

namespace sgrl {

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
  int action = 0;
  if (d.mdp == MdpKind::ObstacleAvoiding) {
    action = oa_->greedyAction(d.readings, previousAction_);
  } else {
    const double state[] = {d.subgoalDistance, d.subgoalAngle};
    action = sa_.greedyAction(state, previousAction_);
  }
  d.action = actionFromIndex(action);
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
  const int action = actionIndex(s.decision.action);
  if (previousAction_ != action_index::kNone && previousAction_ != action) ++actionChanges_;
  if (s.decision.mdp == MdpKind::ObstacleAvoiding) ++oaDecisions_;
  previousAction_ = action;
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
