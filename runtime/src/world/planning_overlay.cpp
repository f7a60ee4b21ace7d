// Run-time obstacles in the distance map, planning grid and subgoal graph (planning_overlay.h).
#include "world/planning_overlay.h"

#include <algorithm>
#include <cmath>

#include "sgrl/alert_areas.h"

namespace sgrl::detail {

Status PlanningOverlay::make(const NavAsset& asset) {
  Result<RepairableSubgoalGraph> graph = RepairableSubgoalGraph::build(asset.planningGrid());
  if (!graph)
    return Error{"cannot write obstacles into this level's planning: " + graph.message() +
                 "; add the obstacle with ObstaclePlanning::SensedOnly"};
  graph_ = std::move(*graph);
  distances_ = asset.distanceMap();
  coverCount_.assign(asset.grid().cellCount(), 0);
  return {};
}

CellRect PlanningOverlay::count(const NavAsset& asset, const std::vector<CellRun>& cells, int change) {
  const Grid& level = asset.grid();
  CellRect bounds{level.width(), level.height(), 0, 0};
  for (const CellRun& run : cells) {
    bounds.x0 = std::min(bounds.x0, run.x0), bounds.x1 = std::max(bounds.x1, run.x1);
    bounds.y0 = std::min(bounds.y0, run.y), bounds.y1 = std::max(bounds.y1, run.y + 1);
    // Cells whose blocked state flips (the first cover of a free cell, or the last one
    // leaving it), grouped into sub-runs for the distance map's rectangle updates.
    int flipStart = -1;
    for (int x = run.x0; x <= run.x1; ++x) {
      bool flips = false;
      if (x < run.x1) {
        std::uint32_t& n = coverCount_[level.index(x, run.y)];
        const bool wasCovered = n > 0;
        n = change > 0 ? n + 1 : n - 1;
        if (wasCovered != (n > 0)) coveredCells_ = n > 0 ? coveredCells_ + 1 : coveredCells_ - 1;
        flips = wasCovered != (n > 0) && !level.blocked(x, run.y);
      }
      if (flips && flipStart < 0) flipStart = x;
      if (!flips && flipStart >= 0) {
        const CellRect rect{flipStart, run.y, x, run.y + 1};
        if (change > 0)
          distances_->setBlocked(rect);
        else
          distances_->setFree(rect);
        flipStart = -1;
      }
    }
  }
  return bounds;
}

void PlanningOverlay::repairPlanning(const NavAsset& asset, CellRect changed) {
  if (changed.empty()) return;
  const Grid& planning = graph_->grid();
  // An alert state flips only within the threshold of a cell that flipped (plus half a
  // cell diagonal under the face rule, which measures to the cell's square).
  const int reach = static_cast<int>(std::ceil(asset.alert().threshold() / planning.cellSize())) + 2;
  const CellRect region{std::max(0, changed.x0 - reach), std::max(0, changed.y0 - reach),
                        std::min(planning.width(), changed.x1 + reach),
                        std::min(planning.height(), changed.y1 + reach)};
  for (int y = region.y0; y < region.y1; ++y) {
    int runStart = -1;
    bool runBlocked = false;
    for (int x = region.x0; x <= region.x1; ++x) {
      bool flips = false, blocked = false;
      if (x < region.x1) {
        blocked = distances_->grid().blocked(x, y) || isAlertCell(*distances_, x, y, asset.alert());
        flips = blocked != planning.blocked(x, y);
      }
      if (runStart >= 0 && (!flips || blocked != runBlocked)) {
        graph_->setCells({runStart, y, x, y + 1}, runBlocked);
        runStart = -1;
      }
      if (flips && runStart < 0) runStart = x, runBlocked = blocked;
    }
  }
}

Status PlanningOverlay::cover(const NavAsset& asset, const std::vector<CellRun>& cells) {
  if (!graph_)
    if (Status made = make(asset); !made) return made;
  repairPlanning(asset, count(asset, cells, +1));
  return {};
}

void PlanningOverlay::uncover(const NavAsset& asset, const std::vector<CellRun>& cells) {
  if (!graph_) return;
  repairPlanning(asset, count(asset, cells, -1));
}

PathStatus PlanningOverlay::findPath(const NavAsset& asset, Cell start, Cell goal, NavQueryWorkspace& workspace,
                                     GridPath& out, int snapRadius) const {
  if (!active()) return asset.findPath(start, goal, workspace, out, snapRadius);
  return graph_->findPath(start, goal, workspace.simple, out, snapRadius);
}

}  // namespace sgrl::detail
