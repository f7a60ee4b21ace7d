// One decision of the robot through a scene, collision-checked per substep.
#include "sgrl/robot_motion.h"

namespace sgrl {

bool robotCollides(const PhysicsScene& scene, const RobotPose& pose, const RobotSettings& settings, BodyId self) {
  return scene.overlapsDisk({pose.x, pose.y}, settings.radius, self);
}

DecisionResult runDecision(const PhysicsScene& scene, const RobotPose& start, Action action,
                           const RobotSettings& settings, BodyId self) {
  const int substeps = settings.substepCount();
  const double dt = settings.substepDuration();
  const WheelSpeeds wheels = wheelSpeeds(action);
  DecisionResult result;
  result.pose = start;
  for (int k = 1; k <= substeps; ++k) {
    result.pose = stepPose(result.pose, wheels, dt, settings);
    result.substepsRun = k;
    if (auto contact = scene.diskOverlap({result.pose.x, result.pose.y}, settings.radius, self)) {
      result.collisionSubstep = k;
      result.contact = contact;
      break;
    }
  }
  return result;
}

}  // namespace sgrl
