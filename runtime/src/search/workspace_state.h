#pragma once
// How the graph queries reach the private state behind an opaque query workspace.
// Not API.

#include <memory>

namespace sgrl::detail {

/// The state of a workspace, created by its first query (so a default-constructed or
/// moved-from workspace works too, and constructing one allocates nothing). Call once
/// per query, never per node.
template <class State>
State& stateOf(std::unique_ptr<State>& state) {
  if (!state) [[unlikely]]
    state = std::make_unique<State>();
  return *state;
}

}  // namespace sgrl::detail
