// Six cone range sensors from Box2D ray fans (docs/conventions.md section 6).
#include "sgrl/sensors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sgrl/detail/assert.h"
#include "sgrl/portable_math.h"

namespace sgrl {

namespace {

constexpr int kMaxRaysPerSensor = 64;
constexpr int kMaxRays = kSensorCount * (kMaxRaysPerSensor - 1) + 1;
constexpr double kConeWidth = std::numbers::pi / 6.0;  // 30 degrees

}  // namespace

Status SensorSettings::validate() const {
  if (!std::isfinite(range) || !(range > 0.0))
    return Error{"sensor settings: range = " + std::to_string(range) +
                 " world units; give a finite range > 0 (default 5)"};
  if (raysPerSensor < 1 || raysPerSensor > kMaxRaysPerSensor)
    return Error{"sensor settings: raysPerSensor = " + std::to_string(raysPerSensor) + "; give 1 to " +
                 std::to_string(kMaxRaysPerSensor) + " rays per cone (default 5)"};
  return {};
}

SensorCone sensorCone(int sensor) {
  const double left = std::numbers::pi / 2.0 - kConeWidth * sensor;
  return {left, left - kConeWidth};
}

RangeSensors::RangeSensors() : RangeSensors(SensorSettings{}) {}

Result<RangeSensors> RangeSensors::create(const SensorSettings& settings) {
  if (Status s = settings.validate(); !s) return s.error();
  return RangeSensors(settings);
}

RangeSensors::RangeSensors(const SensorSettings& settings) : settings_(settings) {
  SGRL_ASSERT(settings.validate().ok());

  const int n = settings_.raysPerSensor;
  if (n == 1) {
    raysStride_ = 1;
    for (int i = 0; i < kSensorCount; ++i) {
      const SensorCone cone = sensorCone(i);
      rayAngles_.push_back((cone.left + cone.right) / 2.0);
    }
  } else {
    // Edges shared by adjacent cones: 6 (n - 1) + 1 rays, evenly spaced from +90 to -90 degrees.
    raysStride_ = n - 1;
    const int count = kSensorCount * raysStride_ + 1;
    const double spacing = kConeWidth / raysStride_;
    for (int k = 0; k < count; ++k) rayAngles_.push_back(std::numbers::pi / 2.0 - spacing * k);
  }
  for (double a : rayAngles_) rayDirections_.push_back({portableCos(a), portableSin(a)});
}

void RangeSensors::readRays(const PhysicsScene& scene, const RobotPose& pose, BodyId self, Span<double> rayDistances,
                            FanCastMethod method) const {
  SGRL_ASSERT(rayDistances.size() == rayDirections_.size());
  const double c = portableCos(pose.theta), s = portableSin(pose.theta);
  std::array<Vec2, kMaxRays> world;
  for (std::size_t k = 0; k < rayDirections_.size(); ++k) {
    const Vec2 d = rayDirections_[k];
    world[k] = {c * d.x - s * d.y, s * d.x + c * d.y};
  }
  scene.castFan({pose.x, pose.y}, Span<const Vec2>(world.data(), rayDirections_.size()), settings_.range, self,
                rayDistances, method);
}

SensorReadings RangeSensors::read(const PhysicsScene& scene, const RobotPose& pose, BodyId self,
                                  FanCastMethod method) const {
  std::array<double, kMaxRays> distances;
  const Span<double> rays(distances.data(), rayDirections_.size());
  readRays(scene, pose, self, rays, method);
  SensorReadings readings;
  for (int i = 0; i < kSensorCount; ++i) {
    const auto first = rays.begin() + firstRay(i);
    readings[static_cast<std::size_t>(i)] =
        std::min(settings_.range, *std::min_element(first, first + settings_.raysPerSensor));
  }
  return readings;
}

}  // namespace sgrl
