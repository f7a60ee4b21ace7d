#pragma once
// The robot's six range sensors (paper 3.1, docs/conventions.md section 6): the OA state S1..S6.
//
// Sensor i (1..6 in the paper, index i-1 here) covers the 30 degree cone
// [90 - 30(i-1), 90 - 30 i] degrees from the heading, positive angles to the LEFT
// (counter-clockwise): S1 = [90, 60] ... S3 = [30, 0] on the left, S4 = [0, -30] ...
// S6 = [-60, -90] on the right.
//
// A reading is the distance from the robot's CENTRE to the nearest hit in the cone,
// capped at the range D_max (5 by default; also the value when nothing is hit). A cone
// is sampled by raysPerSensor rays, evenly spread with both edges included; adjacent
// cones share their edge ray, which is cast once (25 rays for 6 x 5). With
// raysPerSensor = 1 each cone is sampled by its centre ray.
//
// Rays are Box2D ray casts in a PhysicsScene (map geometry, boundary, obstacles, other
// agents); the robot's own registered body (`self`) is never seen. Shapes that contain
// the robot's centre are not seen either (Box2D's ray rule); that only happens in a
// pose that already collides.
//
// Cost: one b2World::QueryAABB for the fan, then 25 exact shape ray casts against the
// few candidates (see docs/robot-and-sensors.md for the measured microseconds).
// Deterministic: the same scene, pose and settings give the same bits. read() is
// const and may run concurrently on one scene.
//
// Example:
//     sgrl::RangeSensors sensors;                       // defaults of conventions 6
//     sgrl::SensorReadings s = sensors.read(scene, pose, selfBody);
//     double leftFront = s[2];                          // S3, cone [30, 0] degrees
//     sgrl::Result<sgrl::RangeSensors> wide = sgrl::RangeSensors::create({8.0, 5});  // range 8

#include <array>
#include <vector>

#include "sgrl/physics_scene.h"
#include "sgrl/result.h"
#include "sgrl/robot.h"
#include "sgrl/span.h"

namespace sgrl {

inline constexpr int kSensorCount = 6;

/// readings[i] is sensor S(i+1), world units, in [0, range].
using SensorReadings = std::array<double, kSensorCount>;

struct SensorSettings {
  /// D_max, world units; finite, > 0. The one home of D_max: the OA basis takes its scale
  /// from here (oaBasisSpec), and LocalPlanner checks that an OA policy matches it.
  double range = 5.0;
  int raysPerSensor = 5;  ///< rays per 30 degree cone, edges included; 1 to 64
  /// Ok, or an error naming the bad field, its value and the allowed range.
  Status validate() const;
};

/// A cone in the robot frame: from `left` down to `right` (radians, CCW from the
/// heading, left > right).
struct SensorCone {
  double left = 0.0;
  double right = 0.0;
};
/// The cone of sensor index 0..5 (S1..S6).
SensorCone sensorCone(int sensor);

class RangeSensors {
 public:
  /// The defaults of conventions 6 (range 5, 5 rays per cone).
  RangeSensors();
  /// Sensors with the given settings; a BadArgument error (settings.validate()) names a
  /// bad field, its limits and the fix.
  static Result<RangeSensors> create(const SensorSettings& settings);

  const SensorSettings& settings() const { return settings_; }
  /// The distinct rays' angles in the robot frame (radians, from +pi/2 down to -pi/2).
  Span<const double> rayAngles() const { return rayAngles_; }
  /// Index into rayAngles() of sensor's first (leftmost) ray; its rays are
  /// [firstRay(sensor), firstRay(sensor) + raysPerSensor).
  int firstRay(int sensor) const { return sensor * raysStride_; }

  /// The six readings at pose; `self` (the robot's own body, may be null) is ignored.
  SensorReadings read(const PhysicsScene& scene, const RobotPose& pose, BodyId self = {},
                      FanCastMethod method = FanCastMethod::LocalCandidates) const;
  /// The distance along every ray of rayAngles() (same rules); rayDistances must hold
  /// rayAngles().size() values.
  void readRays(const PhysicsScene& scene, const RobotPose& pose, BodyId self, Span<double> rayDistances,
                FanCastMethod method = FanCastMethod::LocalCandidates) const;

 private:
  explicit RangeSensors(const SensorSettings& settings);  // settings are valid

  SensorSettings settings_;
  std::vector<double> rayAngles_;
  std::vector<Vec2> rayDirections_;  // unit vectors in the robot frame
  int raysStride_ = 0;               // rays between the first rays of adjacent cones
};

}  // namespace sgrl
