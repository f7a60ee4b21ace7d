#pragma once
// A simple subgoal graph (conventions 4) that follows edits of its grid by local repair: a door
// closes (setBlocked) or a wall is destroyed (setFree) and only the affected subgoals and
// edges change, so that afterwards the graph equals a full rebuild of the edited grid
// (same subgoal cells, same edges; compare with subgoalCells() / edgeCellPairs()).
//
// Repair of a rectangle R (docs/two-level-and-repair.md): cells whose subgoal status can
// change lie in R grown by one cell. Clearances change only on the row and column runs
// that lead into that region (up to and including the first blocked cell or subgoal),
// and a subgoal's direct-h-reachable set can change only if its clearance scan reads one
// of those cells: such subgoals are found by walking backwards along the four diagonals
// from them. Only these subgoals are rescanned and relinked.
//
// Trade-off: unlike SubgoalGraph (immutable CSR, compact, fastest queries), this keeps a
// mutable representation (an adjacency vector per subgoal slot, subgoal ids = reusable
// slots) that costs more memory and some query speed, in exchange for edits that cost
// a tiny fraction of a rebuild.
//
// Thread safety: findPath is const and may run on several threads at once (one
// RepairQueryWorkspace each), but never concurrently with setBlocked / setFree.

#include <cstdint>
#include <utility>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/result.h"
#include "sgrl/subgoal_clearance.h"
#include "sgrl/subgoal_graph.h"

namespace sgrl {

/// Per-thread scratch memory of RepairableSubgoalGraph::findPath: the workspace of the
/// simple graph's query (the same search runs on both); allocation-free after warm-up
/// unless the graph grows.
using RepairQueryWorkspace = SubgoalQueryWorkspace;

/// What the last repair touched (for statistics and tests).
struct RepairStats {
  std::size_t changedRegionCells = 0;  ///< cells whose status was recomputed (rect grown by 1)
  std::size_t clearanceCells = 0;      ///< cells whose clearances were recomputed
  std::size_t rescannedSubgoals = 0;   ///< subgoals whose edges were recomputed
};

class RepairableSubgoalGraph {
 public:
  RepairableSubgoalGraph() = default;
  /// Full build from planningGrid (copied). Fails when a side exceeds 65535 cells.
  static Result<RepairableSubgoalGraph> build(const Grid& planningGrid);

  const Grid& grid() const { return grid_; }
  /// Blocks (or frees) every in-bounds cell of rect and repairs the graph locally.
  void setBlocked(CellRect rect) { setCells(rect, true); }
  void setFree(CellRect rect) { setCells(rect, false); }
  void setCells(CellRect rect, bool blocked);
  const RepairStats& lastRepair() const { return stats_; }

  std::size_t subgoalCount() const { return clearance_.subgoals().size() - freeSlots_.size(); }
  std::size_t edgeCount() const { return directedEdges_ / 2; }
  /// Subgoal cells in row-major order from the bottom-left.
  std::vector<Cell> subgoalCells() const;
  /// Every undirected edge once as (a, b) with index(a) < index(b), sorted.
  std::vector<std::pair<Cell, Cell>> edgeCellPairs() const;

  /// FindPath of Algorithm 1 on the current graph, same contract as SubgoalGraph::findPath.
  PathStatus findPath(Cell start, Cell goal, RepairQueryWorkspace& workspace, GridPath& out,
                      int snapRadius = kDefaultSnapRadius) const;
  GridPath findPath(Cell start, Cell goal, RepairQueryWorkspace& workspace, int snapRadius = kDefaultSnapRadius) const {
    GridPath path;
    findPath(start, goal, workspace, path, snapRadius);
    return path;
  }

 private:
  static constexpr std::uint32_t kFreeCell = SubgoalClearance::kFreeCell;
  static constexpr std::uint32_t kBlockedCell = SubgoalClearance::kBlockedCell;
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(grid_.width()) + static_cast<std::size_t>(x);
  }
  std::uint32_t code(int x, int y) const { return clearance_.code(x, y); }
  bool passable(int x, int y) const { return code(x, y) == kFreeCell; }
  bool free(int x, int y) const { return clearance_.free(x, y); }
  std::uint32_t classify(int x, int y) const;  // kBlockedCell, kFreeCell or 0 (subgoal)
  void computeClearanceRow(int y, int xFrom, int xTo);
  void computeClearanceColumn(int x, int yFrom, int yTo);
  std::uint32_t allocateSlot(Cell cell);
  void addDirected(std::uint32_t from, std::uint32_t to);
  void removeDirected(std::uint32_t from, std::uint32_t to);
  void markRescan(std::uint32_t slot);
  void walkBackDiagonal(int x, int y, int direction);
  // In-place edits of clearance_ (this class is a friend of SubgoalClearance).
  std::uint32_t& cellCode(std::size_t i) { return clearance_.clearances_[i].code; }
  std::uint16_t* cellMoves(std::size_t i) { return clearance_.clearances_[i].moves; }
  std::vector<Cell>& slotCells() { return clearance_.subgoals_; }
  const std::vector<Cell>& slotCells() const { return clearance_.subgoals_; }

  Grid grid_;
  // Cell codes (slot id, kFreeCell or kBlockedCell) and clearances, edited in place by
  // repairs; its subgoals() are the slot cells (a free slot holds {-1, -1}).
  SubgoalClearance clearance_;
  std::vector<std::vector<std::uint32_t>> adjacency_;  // per slot
  std::vector<std::uint32_t> freeSlots_;
  std::size_t directedEdges_ = 0;
  RepairStats stats_;
  // Repair scratch.
  std::vector<std::uint32_t> regionStamp_;  // per cell: collected in this repair
  std::vector<std::uint32_t> walkStamp_;    // per cell and diagonal (4 per cell)
  std::vector<std::uint32_t> rescanStamp_;  // per slot
  std::vector<std::uint32_t> rescan_;
  std::uint32_t repairStamp_ = 0;
};

}  // namespace sgrl
