#pragma once
// The subgoals and edges of a subgoal graph as plain cells, for drawing (the subgoals and
// edges layers of `sgrl render`, the viewer of `sgrl serve`). A baked level's own graph:
// every level of a two-level graph or a hierarchy.
#include <vector>

#include "render/layers.h"
#include "sgrl/nav_asset.h"
#include "sgrl/subgoal_graph.h"

namespace sgrl::tools {

struct GraphDrawing {
  std::vector<Cell> subgoals;
  std::vector<CellEdge> edges;  ///< each undirected edge once
};

GraphDrawing graphDrawing(const SubgoalGraph& graph);
GraphDrawing graphDrawing(const NavAsset& asset);

}  // namespace sgrl::tools
