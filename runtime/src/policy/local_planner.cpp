// The Fig. 5 local planner: SA/OA arbitration along a subgoal sequence (conventions 7.7).
#include "sgrl/local_planner.h"

#include <cmath>
#include <string>
#include <utility>

#include "policy/local_decision.h"
#include "sgrl/portable_math.h"

namespace sgrl {

Result<LocalPlanner> LocalPlanner::create(const PhysicsScene& scene, const RangeSensors& sensors,
                                          const RobotSettings& robot, const Policy& sa, const Policy* oa,
                                          std::vector<Vec2> subgoals, RobotPose start,
                                          const ArbitrationSettings& arbitration, BodyId self) {
  if (Status s = robot.validate(); !s) return Error{"local planner: " + s.message()};
  if (Status s = arbitration.validate(); !s) return Error{"local planner: " + s.message()};
  if (Status s = detail::checkDecisionParts({&sensors, &sa, oa, arbitration}, "local planner"); !s) return s.error();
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
    if (!subgoalReached(portableHypot(g.x - pose_.x, g.y - pose_.y), isFinal, arbitration_)) return;
    ++subgoal_;
  }
  arrived_ = true;
}

LocalDecision LocalPlanner::decide() const {
  const Vec2* subgoal = subgoal_ < subgoals_.size() ? &subgoals_[subgoal_] : nullptr;
  return detail::decide(scene_, {&sensors_, &sa_, oa_, arbitration_, robot_.radius}, pose_, subgoal, subgoal_,
                        {previousAction_, previousMdp_}, self_);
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
  previousMdp_ = s.decision.mdp;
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
