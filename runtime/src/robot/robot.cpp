// Skid-steer kinematics with closed-form arc integration (docs/conventions.md section 5).
#include "sgrl/robot.h"

#include <cmath>
#include <numbers>
#include <string>

#include "sgrl/portable_math.h"

namespace sgrl {

namespace {

// sin(x) / x, accurate near 0 where the quotient would lose digits.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return portableSin(x) / x;
}

Status checkPositive(const char* field, double value, const char* unit) {
  if (std::isfinite(value) && value > 0.0) return {};
  return Error{std::string("robot settings: ") + field + " = " + std::to_string(value) + " " + unit +
               "; it must be finite and > 0"};
}

}  // namespace

int RobotSettings::substepCount() const {
  // The small tolerance keeps 0.5 / 0.1 (= 5.000000000000001 in doubles) at 5.
  const double ratio = decisionInterval / integrationStep;
  const int count = static_cast<int>(std::ceil(ratio - 1e-9));
  return count < 1 ? 1 : count;
}

Status RobotSettings::validate() const {
  if (Status s = checkPositive("wheelRadius", wheelRadius, "world units"); !s) return s;
  if (Status s = checkPositive("trackWidth", trackWidth, "world units"); !s) return s;
  if (Status s = checkPositive("radius", radius, "world units"); !s) return s;
  if (Status s = checkPositive("integrationStep", integrationStep, "s"); !s) return s;
  if (Status s = checkPositive("decisionInterval", decisionInterval, "s"); !s) return s;
  if (decisionInterval < integrationStep * (1.0 - 1e-9))
    return Error{"robot settings: decisionInterval = " + std::to_string(decisionInterval) +
                 " s is shorter than integrationStep = " + std::to_string(integrationStep) +
                 " s; make it at least one integration step"};
  if (substepCount() > 100000)
    return Error{"robot settings: decisionInterval / integrationStep = " + std::to_string(substepCount()) +
                 " substeps; keep it at most 100000"};
  return {};
}

Twist twist(WheelSpeeds wheels, const RobotSettings& settings) {
  return {settings.wheelRadius * (wheels.left + wheels.right) / 2.0,
          settings.wheelRadius * (wheels.left - wheels.right) / settings.trackWidth};
}

double wrapAngle(double radians) { return std::remainder(radians, 2.0 * std::numbers::pi); }

RobotPose stepPose(const RobotPose& pose, WheelSpeeds wheels, double dt, const RobotSettings& settings) {
  const Twist t = twist(wheels, settings);
  // Constant v and omega trace an arc. With half-angle h = omega*dt/2 the chord is
  // v*dt*sinc(h) long and points along theta + h; omega = 0 reduces to a line.
  const double half = t.angular * dt / 2.0;
  const double chord = t.linear * dt * sinc(half);
  const double chordHeading = pose.theta + half;
  return {pose.x + chord * portableCos(chordHeading), pose.y + chord * portableSin(chordHeading),
          wrapAngle(pose.theta + t.angular * dt)};
}

}  // namespace sgrl
