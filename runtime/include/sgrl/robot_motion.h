#pragma once
// Moving the robot through a PhysicsScene: one decision (an action held for
// RobotSettings::decisionInterval, 0.5 s by default) integrated in substeps
// (integrationStep, 0.1 s), with a collision check after every substep.
//
// Collision (conventions 6): the robot's disk (radius RobotSettings::radius, centred
// on the pose) overlaps map geometry, the map boundary (outside the map is blocked, so
// leaving the map collides), an obstacle or another agent. Touching is not overlapping.
// The robot's own registered body (`self`, may be null) is ignored.
//
// On the first colliding substep the motion stops there: the result holds that pose,
// its 1-based substep number and what was hit. The start pose is not checked (call
// robotCollides for that).
//
// Example:
//     sgrl::DecisionResult r = sgrl::runDecision(scene, pose, sgrl::Action::Left, settings);
//     if (r.collided()) { /* terminal: r.collisionSubstep in 1..5, r.contact->kind */ }
//     pose = r.pose;
//
// Pure functions of their arguments and the scene: deterministic; const on the scene.

#include <optional>

#include "sgrl/physics_scene.h"
#include "sgrl/robot.h"

namespace sgrl {

struct DecisionResult {
  RobotPose pose;                      ///< after the last substep run
  int substepsRun = 0;                 ///< 1..settings.substepCount()
  int collisionSubstep = 0;            ///< 1-based substep of the first collision; 0 = none
  std::optional<DiskContact> contact;  ///< what the disk hit, when it collided
  bool collided() const { return collisionSubstep != 0; }
};

/// True when the robot's disk at pose overlaps anything but `self`.
bool robotCollides(const PhysicsScene& scene, const RobotPose& pose, const RobotSettings& settings, BodyId self = {});

/// Holds action for one decision interval, checking collisions after every substep.
DecisionResult runDecision(const PhysicsScene& scene, const RobotPose& start, Action action,
                           const RobotSettings& settings, BodyId self = {});

}  // namespace sgrl
