#include "sgrl/subgoal_graph.h"

#include <string>

#include "sgrl/detail/portability.h"
#include "subgoal/subgoal_search.h"

namespace sgrl {

SubgoalQueryWorkspace::SubgoalQueryWorkspace() noexcept = default;
SubgoalQueryWorkspace::~SubgoalQueryWorkspace() = default;
SubgoalQueryWorkspace::SubgoalQueryWorkspace(SubgoalQueryWorkspace&&) noexcept = default;
SubgoalQueryWorkspace& SubgoalQueryWorkspace::operator=(SubgoalQueryWorkspace&&) noexcept = default;
std::size_t SubgoalQueryWorkspace::expandedCount() const { return state_ ? state_->expanded : 0; }

Result<SubgoalGraph> SubgoalGraph::build(const Grid& planningGrid) {
  if (planningGrid.width() > SubgoalClearance::kMaxSide || planningGrid.height() > SubgoalClearance::kMaxSide)
    return Error{"subgoal graph: map of " + std::to_string(planningGrid.width()) + " x " +
                 std::to_string(planningGrid.height()) + " cells exceeds the limit of " +
                 std::to_string(SubgoalClearance::kMaxSide) + " cells per side; down-sample the map"};
  SubgoalGraph graph;
  graph.grid_ = planningGrid;
  graph.clearance_ = SubgoalClearance(planningGrid);
  const auto& subgoals = graph.clearance_.subgoals();
  graph.offsets_.reserve(subgoals.size() + 1);
  graph.offsets_.push_back(0);
  for (const Cell& s : subgoals) {
    graph.clearance_.forEachDirectHReachable(s, [&](std::uint32_t id, Cell) { graph.neighbours_.push_back(id); });
    graph.offsets_.push_back(static_cast<std::uint32_t>(graph.neighbours_.size()));
  }
  graph.neighbours_.shrink_to_fit();
  return graph;
}

std::size_t SubgoalGraph::memoryBytes() const {
  return clearance_.memoryBytes() + grid_.cellCount() + offsets_.capacity() * sizeof(std::uint32_t) +
         neighbours_.capacity() * sizeof(std::uint32_t);
}

PathStatus SubgoalGraph::findPath(Cell start, Cell goal, SubgoalQueryWorkspace& workspace, GridPath& out,
                                  int snapRadius) const {
  // The arrays' addresses by value: the search's stores cannot make them reload.
  const std::uint32_t* const offsets = offsets_.data();
  const std::uint32_t* const neighbours = neighbours_.data();
  const auto forEachNeighbour = [offsets, neighbours](std::uint32_t id, auto&& visit) SGRL_LAMBDA_FORCE_INLINE {
    for (std::uint32_t i = offsets[id], end = offsets[id + 1]; i < end; ++i) visit(neighbours[i]);
  };
  return detail::findSubgoalPath(grid_, clearance_, forEachNeighbour, start, goal, snapRadius,
                                 detail::stateOf(workspace.state_), out);
}

}  // namespace sgrl
