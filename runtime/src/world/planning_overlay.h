#pragma once
// Run-time obstacles written into planning (NavWorld's ObstaclePlanning::Repair): the
// asset's distance map, planning grid and subgoal graph, edited by local repair so that
// later plans go around the obstacles. Private to the world module.
//
// It is made on the first such obstacle (copying the distance map and building a
// RepairableSubgoalGraph of the planning grid, which costs a full graph build once) and
// kept afterwards. A cell is blocked while the level blocks it or at least one
// obstacle covers it (a count per cell), so overlapping obstacles come and go in any
// order. While no obstacle covers any cell the asset's own graph answers the queries:
// plans are then exactly those of a world that never had such obstacles. The repaired
// map and graph also equal the asset's again (a test compares them with full rebuilds).

#include <cstdint>
#include <optional>
#include <vector>

#include "sgrl/distance_map.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"
#include "sgrl/subgoal_graph_repair.h"
#include "world/shape_cells.h"

namespace sgrl::detail {

class PlanningOverlay {
 public:
  /// Adds (+1) or removes (-1) one obstacle's cover of cells and repairs the distance
  /// map, the planning grid and the graph where it changed. Fails only when the first
  /// cover cannot build the repairable graph (a side over 65,535 cells); then nothing
  /// changed.
  Status cover(const NavAsset& asset, const std::vector<CellRun>& cells);
  void uncover(const NavAsset& asset, const std::vector<CellRun>& cells);

  /// Some obstacle covers some cell now: queries must go to this graph.
  bool active() const { return coveredCells_ > 0; }
  /// The planning grid with the covered cells and their alert areas (only while made).
  const Grid* planningGrid() const { return graph_ ? &graph_->grid() : nullptr; }
  const DistanceMap* distanceMap() const { return distances_ ? &*distances_ : nullptr; }
  const RepairableSubgoalGraph* graph() const { return graph_ ? &*graph_ : nullptr; }

  /// The asset's query, or this graph's while active().
  PathStatus findPath(const NavAsset& asset, Cell start, Cell goal, NavQueryWorkspace& workspace, GridPath& out,
                      int snapRadius) const;

 private:
  Status make(const NavAsset& asset);
  /// Applies the count change to cells; returns the bounding box of the runs.
  CellRect count(const NavAsset& asset, const std::vector<CellRun>& cells, int change);
  /// Recomputes the planning grid around changed (the bounding box of changed cells,
  /// grown by the alert reach) and repairs the graph on the cells that flipped.
  void repairPlanning(const NavAsset& asset, CellRect changed);

  std::optional<DistanceMap> distances_;
  std::optional<RepairableSubgoalGraph> graph_;
  std::vector<std::uint32_t> coverCount_;  ///< per cell: obstacles covering it
  std::size_t coveredCells_ = 0;           ///< cells with a non-zero count
};

}  // namespace sgrl::detail
