#include "render/graph_drawing.h"

#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl::tools {
namespace {

/// Works for both graph classes: their neighbours() return different containers.
template <typename Graph>
GraphDrawing collect(const Graph& graph) {
  GraphDrawing drawing;
  drawing.subgoals = graph.clearance().subgoals();
  for (std::uint32_t a = 0; a < graph.subgoalCount(); ++a)
    for (const std::uint32_t b : graph.neighbours(a))
      if (a < b) drawing.edges.push_back({graph.subgoal(a), graph.subgoal(b)});
  return drawing;
}

}  // namespace

GraphDrawing graphDrawing(const SubgoalGraph& graph) { return collect(graph); }

GraphDrawing graphDrawing(const NavAsset& asset) {
  if (const SubgoalGraph* simple = asset.simpleGraph()) return collect(*simple);
  return collect(asset.twoLevelGraph() ? *asset.twoLevelGraph() : asset.hierarchy()->twoLevel());
}

}  // namespace sgrl::tools
