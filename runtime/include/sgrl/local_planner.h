#pragma once
// The local (feasible-trajectory) planner of paper Fig. 5 (conventions 7.7): drives
// the robot along a subgoal sequence with the SA and OA policies, one decision at a
// time.
//
// Each decision:
//   1. read the six range sensors at the current pose;
//   2. OA acts when S_min < D_sa (ArbitrationSettings::safeDistance, 1.5), else SA
//      (with no OA policy SA always acts: the "SA only" baseline);
//   3. SA sees (d_g, a_g) to the current subgoal, OA sees S1..S6 and the previous action;
//   4. the action is held for one decision interval (runDecision: 0.5 s, collision
//      checked every 0.1 s substep).
// Subgoals: the current subgoal is passed as soon as the robot is within tolerance of it
// (1.5 for intermediate subgoals, 0.5 for the final goal; distance < tolerance), checked
// at construction and after every decision; several may be passed at once. Passing the
// final goal sets arrived(). A collision sets collided(). After either, step() does
// nothing.
//
// The planner holds references to the scene, sensors and policies (keep them alive and
// unchanged meanwhile) and copies the subgoals. It never changes the scene: several
// planners may share one scene from different threads when no one mutates it. The robot's
// own body, if registered in the scene, is passed as `self` (ignored by its sensors and
// collision checks) and is NOT moved by the planner.
//
// create() checks once that the parts fit together (valid robot and arbitration
// settings, an SA policy for SA, an OA policy for OA whose basis expects this sensor
// range), so no decision can fail afterwards: step() and decide() return plain values.
//
// Example:
//     sgrl::Result<sgrl::LocalPlanner> planner =
//         sgrl::LocalPlanner::create(scene, sensors, robot, saPolicy, &oaPolicy, subgoals, start);
//     if (!planner) return planner.error();
//     while (!planner->finished() && planner->decisions() < limit) planner->step();
//
// Deterministic: same inputs, same trajectory, bit for bit.

#include <cstddef>
#include <optional>
#include <vector>

#include "sgrl/mdp.h"
#include "sgrl/physics_scene.h"
#include "sgrl/policy.h"
#include "sgrl/result.h"
#include "sgrl/robot.h"
#include "sgrl/robot_motion.h"
#include "sgrl/sensors.h"

namespace sgrl {

/// What one decision chose (decide()) or did (step()).
struct LocalDecision {
  Action action = Action::Forward;
  MdpKind mdp = MdpKind::SubgoalApproaching;  ///< which policy chose the action
  std::size_t subgoalIndex = 0;               ///< the subgoal being approached
  SensorReadings readings{};                  ///< S1..S6 at the decision pose
  double subgoalDistance = 0.0;               ///< d_g, world units
  double subgoalAngle = 0.0;                  ///< a_g, radians, positive = left
};

struct LocalStep {
  LocalDecision decision;
  RobotPose from;  ///< pose before the decision
  RobotPose to;    ///< pose after it (the collision pose if it collided)
  bool collided = false;
  bool arrived = false;  ///< the final goal was reached by this step
};

class LocalPlanner {
 public:
  /// subgoals: world points, the last one is the final goal (empty: arrived at once).
  /// oa may be null (SA only). start: world units, radians. BadArgument errors, each
  /// naming the part and the fix: robot or arbitration settings invalid (their
  /// validate()); sa not an SA policy (or empty); oa not an OA policy, or its basis
  /// inputs' scale (the D_max it was trained with) differs from sensors.settings().range.
  static Result<LocalPlanner> create(const PhysicsScene& scene, const RangeSensors& sensors, const RobotSettings& robot,
                                     const Policy& sa, const Policy* oa, std::vector<Vec2> subgoals, RobotPose start,
                                     const ArbitrationSettings& arbitration = {}, BodyId self = {});

  /// The decision the planner would take now (no state change).
  LocalDecision decide() const;
  /// Takes one decision and moves the robot; no-op (returns the current pose, no move)
  /// once finished().
  LocalStep step();

  const RobotPose& pose() const { return pose_; }
  std::size_t subgoalIndex() const { return subgoal_; }
  const std::vector<Vec2>& subgoals() const { return subgoals_; }
  /// The last action taken (std::nullopt before the first decision).
  std::optional<Action> previousAction() const { return previousAction_; }
  std::size_t decisions() const { return decisions_; }
  /// Decisions whose action differed from the previous decision's.
  std::size_t actionChanges() const { return actionChanges_; }
  std::size_t oaDecisions() const { return oaDecisions_; }
  bool arrived() const { return arrived_; }
  bool collided() const { return collided_; }
  bool finished() const { return arrived_ || collided_; }

 private:
  // The parts were checked by create().
  LocalPlanner(const PhysicsScene& scene, const RangeSensors& sensors, const RobotSettings& robot, const Policy& sa,
               const Policy* oa, std::vector<Vec2> subgoals, RobotPose start, const ArbitrationSettings& arbitration,
               BodyId self);
  void passReachedSubgoals();

  const PhysicsScene& scene_;
  const RangeSensors& sensors_;
  RobotSettings robot_;
  const Policy& sa_;
  const Policy* oa_;
  std::vector<Vec2> subgoals_;
  ArbitrationSettings arbitration_;
  BodyId self_;
  RobotPose pose_;
  std::size_t subgoal_ = 0;
  std::optional<Action> previousAction_;
  MdpKind previousMdp_ = MdpKind::SubgoalApproaching;
  std::size_t decisions_ = 0;
  std::size_t actionChanges_ = 0;
  std::size_t oaDecisions_ = 0;
  bool arrived_ = false;
  bool collided_ = false;
};

}  // namespace sgrl
