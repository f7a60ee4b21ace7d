#pragma once
// The tracked (skid-steer) robot of paper section 3.1, as fixed by docs/conventions.md section 5.
//
// Frames (docs/conventions.md section 1): world x right, y up; theta in radians, counter-clockwise
// from +x. The pose is the centre of the robot's disk and its heading.
//
// Kinematics (the paper's equation (1) with its typo fixed; its turning sign kept):
//     v      = R * (wl + wr) / 2              linear speed, world units / s
//     omega  = R * (wl - wr) / lB             turn rate, rad / s (positive = CCW)
//     x'     = v * cos(theta),  y' = v * sin(theta),  theta' = omega
// With wheel speeds held constant over a step the motion is a circular arc (a line
// when omega == 0); stepPose() integrates it in closed form, so one 0.1 s step equals
// any number of tiny Euler steps up to rounding.
//
// The three actions (sgrl/action.h, docs/conventions.md section 5), index 0, 1, 2 in this order:
//     Forward (wl, wr) = (0.5, 0.5): straight, v = 0.5
//     Left    (wl, wr) = (0.5, 0):   CCW arc, v = 0.25, omega = +0.5, radius 0.5
//     Right   (wl, wr) = (0, 0.5):   CW arc,  v = 0.25, omega = -0.5, radius 0.5
// (speeds at the default R = 1, lB = 1). No action turns in place.
//
// Example:
//     sgrl::RobotSettings settings;                     // defaults of conventions 5
//     sgrl::RobotPose pose{2.5, 3.5, 0.0};
//     pose = sgrl::stepPose(pose, sgrl::Action::Left, settings.decisionInterval, settings);
// For motion through a scene with collision checks see robot_motion.h.
//
// Everything here is a pure function of its arguments: deterministic, thread-safe.

#include "sgrl/action.h"
#include "sgrl/result.h"

namespace sgrl {

/// Robot pose in the world frame.
struct RobotPose {
  double x = 0.0;      ///< world units
  double y = 0.0;      ///< world units
  double theta = 0.0;  ///< heading, radians CCW from +x; stepPose() keeps it in [-pi, pi]
  friend constexpr bool operator==(const RobotPose& a, const RobotPose& b) {
    return a.x == b.x && a.y == b.y && a.theta == b.theta;
  }
  friend constexpr bool operator!=(const RobotPose& a, const RobotPose& b) { return !(a == b); }
};

/// Track (wheel) angular speeds in rad/s.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
  friend constexpr bool operator==(const WheelSpeeds& a, const WheelSpeeds& b) {
    return a.left == b.left && a.right == b.right;
  }
  friend constexpr bool operator!=(const WheelSpeeds& a, const WheelSpeeds& b) { return !(a == b); }
};

/// The wheel speeds of an action (docs/conventions.md section 5): forward (0.5, 0.5),
/// left (0.5, 0), right (0, 0.5).
constexpr WheelSpeeds wheelSpeeds(Action action) {
  switch (action) {
    case Action::Left: return {0.5, 0.0};
    case Action::Right: return {0.0, 0.5};
    case Action::Forward: break;
  }
  return {0.5, 0.5};
}

/// Physical and timing parameters of the robot (a plain "Def" struct: fill, validate, use).
struct RobotSettings {
  double wheelRadius = 1.0;       ///< R, world units; > 0
  double trackWidth = 1.0;        ///< lB, distance between the tracks, world units; > 0
  double radius = 0.3;            ///< collision disk radius, world units; > 0
  double integrationStep = 0.1;   ///< s; > 0. Collisions are checked after each step.
  double decisionInterval = 0.5;  ///< s; >= integrationStep. One action is held this long.

  /// Substeps per decision: ceil(decisionInterval / integrationStep), 5 at the defaults.
  /// Every substep lasts decisionInterval / substepCount() (0.1 s at the defaults).
  int substepCount() const;
  double substepDuration() const { return decisionInterval / substepCount(); }
  /// Ok, or an error naming the first bad field, its value and the allowed range.
  Status validate() const;
};

/// Body-frame velocity of the robot for the given wheel speeds.
struct Twist {
  double linear = 0.0;   ///< v, world units / s, along the heading
  double angular = 0.0;  ///< omega, rad / s, positive = counter-clockwise
};
Twist twist(WheelSpeeds wheels, const RobotSettings& settings);

/// The pose after holding the wheel speeds for dt seconds (exact arc integration).
/// dt >= 0 in seconds; the result's theta is wrapped into [-pi, pi].
RobotPose stepPose(const RobotPose& pose, WheelSpeeds wheels, double dt, const RobotSettings& settings);
inline RobotPose stepPose(const RobotPose& pose, Action action, double dt, const RobotSettings& settings) {
  return stepPose(pose, wheelSpeeds(action), dt, settings);
}

/// Angle wrapped into [-pi, pi].
double wrapAngle(double radians);

}  // namespace sgrl
