#pragma once
// The discrete action set of the robot, both MDPs and the policies (docs/conventions.md
// section 5): one type for choosing, storing and indexing actions.
//
// The index of an action (actionIndex) is its Q-weight block in a Policy, its position in
// the "actions" and "weights" arrays of policy files and the .nav policy sections:
// 0 forward, 1 left, 2 right. Changing the order changes every stored policy.
//
// "No previous action" (the first decision of an episode or of a planner) is
// std::optional<Action>{} (std::nullopt): every Action is a real action that the robot
// can drive, and the OA previous-action features and the action-change penalty read the
// optional.

#include <array>
#include <cstdint>
#include <string_view>

namespace sgrl {

enum class Action : std::uint8_t { Forward = 0, Left = 1, Right = 2 };

inline constexpr int kActionCount = 3;
inline constexpr std::array<Action, kActionCount> kAllActions{Action::Forward, Action::Left, Action::Right};

/// The action's index in Q-weight blocks and stored policies: 0, 1 or 2.
constexpr int actionIndex(Action action) { return static_cast<int>(action); }
/// The action of index; index must be in [0, kActionCount) (callers index by an action
/// they drew or read, never by outside data).
constexpr Action actionFromIndex(int index) { return static_cast<Action>(index); }

/// "forward", "left" or "right" (the names of the policy files' "actions" array).
constexpr std::string_view actionName(Action action) {
  switch (action) {
    case Action::Left: return "left";
    case Action::Right: return "right";
    case Action::Forward: break;
  }
  return "forward";
}

}  // namespace sgrl
