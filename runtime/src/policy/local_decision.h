#pragma once
// Not API: one decision of the Figure 5 planner (conventions 7.7), shared by LocalPlanner
// and NavWorld's agents so that the arbitration exists once.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "sgrl/local_planner.h"

namespace sgrl::detail {

/// The policies and sensors a decision uses; checked once by checkDecisionParts.
struct DecisionParts {
  const RangeSensors* sensors = nullptr;
  const Policy* sa = nullptr;
  const Policy* oa = nullptr;  ///< null: SA only
  ArbitrationSettings arbitration{};
  /// The robot's disk radius, world units (HandOverRule::BlockedWay sweeps it).
  double robotRadius = 0.0;
};

/// Ok when sa is a non-empty SA policy and oa (if any) a non-empty OA policy whose basis
/// expects the sensors' range; else a BadArgument error prefixed with `who`.
Status checkDecisionParts(const DecisionParts& parts, const char* who);

/// The action and policy of the decision before (none: the first since the plan was made).
struct PreviousDecision {
  std::optional<Action> action;
  MdpKind mdp = MdpKind::SubgoalApproaching;
  /// Bit actionIndex(a) set: the move of action a from this very pose was refused as
  /// overlapping (NavWorld's blocked moves). The policy then chooses the best of the
  /// other actions, since choosing from the same state again would repeat the refused
  /// one for ever; with all of them refused, its greedy action.
  std::uint8_t refusedActions = 0;
};

/// Bit of one action in PreviousDecision::refusedActions.
constexpr std::uint8_t actionBit(Action action) { return static_cast<std::uint8_t>(1u << actionIndex(action)); }

/// True when a disk of `radius` swept from `from` straight towards `target`, for
/// min(distance to target, reach), touches nothing but `self` (HandOverRule::BlockedWay).
/// Approximated by parallel rays across the disk's width, at most half a radius apart,
/// so an obstacle or agent narrower than that could slip between them.
bool wayClear(const PhysicsScene& scene, Vec2 from, Vec2 target, double radius, double reach, BodyId self);

/// Reads the sensors at pose and lets SA or OA choose (parts checked). subgoal: the one
/// being approached (null once none is left: SA then sees distance and angle 0).
LocalDecision decide(const PhysicsScene& scene, const DecisionParts& parts, const RobotPose& pose, const Vec2* subgoal,
                     std::size_t subgoalIndex, const PreviousDecision& previous, BodyId self);

}  // namespace sgrl::detail
