#pragma once
// The test course of the OA study (paper 4.2, Figure 8; docs/conventions.md section 9.2).
//
// The 50 x 50 simplified office (samples/office/office.tmj). The robot starts in the
// north-east open-plan office and must cross a finish line drawn across the south-east
// lower lab, driven by the full planner:
//   1. plan: SSG FindPath on the planning grid (obstacles + alert cells, robot radius
//      0.3 + safety 0.9) from the start cell to a goal cell beyond the finish line;
//   2. drop obstacles the plan did not know: a 2 x 2 box (axis aligned) centred on the
//      middle of every subgoal segment at least 8 units long (Euclidean, between cell
//      centres), added to the physics scene after planning; the plan is not redone;
//   3. drive: the LocalPlanner (SA + OA, Fig. 5) along the subgoal sequence.
// A policy succeeds when the robot crosses the finish line (the chord of a decision's
// motion intersects the line segment) without a collision within the time limit
// (timeFactor x plan length / forward speed; 3 x at the defaults). Crossing ends the run.
//
// The course is immutable once built; run() is const and may be called from several
// threads at once.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sgrl/alert_areas.h"
#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/local_planner.h"
#include "sgrl/physics_scene.h"
#include "sgrl/policy.h"
#include "sgrl/robot.h"
#include "sgrl/sensors.h"

namespace sgrl::tools {

struct CourseSettings {
  Cell start{29, 47};       ///< north-east office, top-left corner (grid cells, row 0 at the bottom)
  Cell goal{45, 3};         ///< south-east lower lab, beyond the finish line
  Vec2 finishA{44.0, 1.0};  ///< finish line across the lower lab (x = 44), world units
  Vec2 finishB{44.0, 11.0};
  double boxSide = 2.0;     ///< side of the dropped boxes, world units
  double minSegment = 8.0;  ///< segments at least this long get a box, world units
  double timeFactor = 3.0;  ///< time limit = timeFactor x plan length / forward speed
  AlertSettings alert;
  RobotSettings robot;
  SensorSettings sensors;
  /// The paper's Figure 5 rule (no release margin), pinned here whatever the library
  /// default: Tables 6-8 evaluate trained policies under the paper's planner. With a
  /// margin of 0.5 the bundled pair's row gains and the penalty-0.2 row loses
  /// (docs/training-study.md).
  ArbitrationSettings arbitration = paperArbitration();

  static ArbitrationSettings paperArbitration() {
    ArbitrationSettings paper;
    paper.releaseMargin = 0.0;
    return paper;
  }
};

/// Centres of the boxes for a subgoal sequence (world points): the midpoint of every
/// segment whose length is >= minSegment.
std::vector<Vec2> boxCentres(const std::vector<Vec2>& waypoints, double minSegment);

/// True when segments p0-p1 and q0-q1 share a point (touching counts). Orientation tests.
bool segmentsIntersect(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1);

struct CourseRun {
  bool success = false;  ///< crossed the finish line, no collision, in time
  bool crossed = false;
  bool collided = false;
  bool timedOut = false;
  double seconds = 0.0;  ///< simulated time of the run
  std::size_t decisions = 0;
  std::size_t actionChanges = 0;
  std::size_t oaDecisions = 0;
  /// changed actions / all actions (0 for an empty run).
  double switchingFrequency() const {
    return decisions == 0 ? 0.0 : static_cast<double>(actionChanges) / static_cast<double>(decisions);
  }
  std::vector<Vec2> trajectory;  ///< poses after every decision, start first (if recorded)
};

class Course {
 public:
  /// Plans on office and drops the boxes. Errors: start/goal blocked or unreachable.
  static Result<Course> build(const Grid& office, const CourseSettings& settings = {});

  const CourseSettings& settings() const { return settings_; }
  const Grid& map() const { return map_; }
  const Grid& planningGrid() const { return planning_; }
  /// The SSG plan on the planning grid (without the boxes).
  const GridPath& plan() const { return plan_; }
  /// World centres of the plan's waypoints, start first.
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  const std::vector<Vec2>& boxes() const { return boxes_; }
  /// The office with the boxes.
  const PhysicsScene& scene() const { return *scene_; }
  RobotPose startPose() const { return start_; }
  double timeLimit() const { return timeLimit_; }

  /// Drives the course with sa and oa (null: SA only). Errors: the policies do not fit
  /// the course's sensors and settings (LocalPlanner::create names the mismatch).
  Result<CourseRun> run(const Policy& sa, const Policy* oa, bool recordTrajectory = false) const;

 private:
  CourseSettings settings_;
  Grid map_;
  Grid planning_;
  GridPath plan_;
  std::vector<Vec2> waypoints_;
  std::vector<Vec2> boxes_;
  std::unique_ptr<PhysicsScene> scene_;
  std::unique_ptr<RangeSensors> sensors_;
  RobotPose start_;
  double timeLimit_ = 0.0;
};

}  // namespace sgrl::tools
