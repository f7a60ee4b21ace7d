// Local repair of a simple subgoal graph after grid edits (see subgoal_graph_repair.h).
#include "sgrl/subgoal_graph_repair.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "sgrl/detail/portability.h"
#include "sgrl/octile.h"
#include "subgoal/subgoal_search.h"

namespace sgrl {

std::uint32_t RepairableSubgoalGraph::classify(int x, int y) const {
  if (grid_.blocked(x, y)) return kBlockedCell;
  return isSubgoalCell(grid_, x, y) ? 0 : kFreeCell;
}

// E clearances for x in [xFrom, xTo] of row y from right to left, W from left to right
// (cells right of xTo / left of xFrom must already be right).
void RepairableSubgoalGraph::computeClearanceRow(int y, int xFrom, int xTo) {
  for (int x = xTo; x >= xFrom; --x)
    cellMoves(index(x, y))[0] = passable(x + 1, y) ? static_cast<std::uint16_t>(cellMoves(index(x + 1, y))[0] + 1) : 0;
  for (int x = xFrom; x <= xTo; ++x)
    cellMoves(index(x, y))[2] = passable(x - 1, y) ? static_cast<std::uint16_t>(cellMoves(index(x - 1, y))[2] + 1) : 0;
}

void RepairableSubgoalGraph::computeClearanceColumn(int x, int yFrom, int yTo) {
  for (int y = yTo; y >= yFrom; --y)
    cellMoves(index(x, y))[1] = passable(x, y + 1) ? static_cast<std::uint16_t>(cellMoves(index(x, y + 1))[1] + 1) : 0;
  for (int y = yFrom; y <= yTo; ++y)
    cellMoves(index(x, y))[3] = passable(x, y - 1) ? static_cast<std::uint16_t>(cellMoves(index(x, y - 1))[3] + 1) : 0;
}

std::uint32_t RepairableSubgoalGraph::allocateSlot(Cell cell) {
  std::uint32_t slot;
  if (!freeSlots_.empty()) {
    slot = freeSlots_.back();
    freeSlots_.pop_back();
    slotCells()[slot] = cell;
  } else {
    slot = static_cast<std::uint32_t>(slotCells().size());
    slotCells().push_back(cell);
    adjacency_.emplace_back();
    rescanStamp_.push_back(0);
  }
  cellCode(index(cell.x, cell.y)) = slot;
  return slot;
}

void RepairableSubgoalGraph::addDirected(std::uint32_t from, std::uint32_t to) {
  adjacency_[from].push_back(to);
  ++directedEdges_;
}

void RepairableSubgoalGraph::removeDirected(std::uint32_t from, std::uint32_t to) {
  auto& list = adjacency_[from];
  const auto it = std::find(list.begin(), list.end(), to);
  if (it == list.end()) return;
  *it = list.back();
  list.pop_back();
  --directedEdges_;
}

Result<RepairableSubgoalGraph> RepairableSubgoalGraph::build(const Grid& planningGrid) {
  if (planningGrid.width() > SubgoalClearance::kMaxSide || planningGrid.height() > SubgoalClearance::kMaxSide)
    return Error{"repairable subgoal graph: map of " + std::to_string(planningGrid.width()) + " x " +
                 std::to_string(planningGrid.height()) + " cells exceeds the limit of 65535 cells per side"};
  RepairableSubgoalGraph g;
  g.grid_ = planningGrid;
  // Slots start as the subgoal ids of a full build (row-major from the bottom-left).
  g.clearance_ = SubgoalClearance(planningGrid);
  const std::size_t slots = g.slotCells().size();
  g.adjacency_.resize(slots);
  g.rescanStamp_.assign(slots, 0);
  g.regionStamp_.assign(planningGrid.cellCount(), 0);
  g.walkStamp_.assign(planningGrid.cellCount() * 4, 0);
  for (std::uint32_t slot = 0; slot < slots; ++slot)
    g.clearance_.forEachDirectHReachable(g.slotCells()[slot],
                                         [&](std::uint32_t other, Cell) { g.addDirected(slot, other); });
  return g;
}

void RepairableSubgoalGraph::markRescan(std::uint32_t slot) {
  if (rescanStamp_[slot] == repairStamp_) return;
  rescanStamp_[slot] = repairStamp_;
  rescan_.push_back(slot);
}

// A scan along diagonal `direction` (4..7) that reads cell (x, y) + direction came
// through (x, y): walk back over free non-subgoal cells joined by allowed diagonal moves
// and mark the subgoal the scan started from.
void RepairableSubgoalGraph::walkBackDiagonal(int x, int y, int direction) {
  const int dx = kDirectionDx[direction], dy = kDirectionDy[direction];
  for (;;) {
    if (!grid_.inBounds(x, y)) return;
    std::uint32_t& seen = walkStamp_[index(x, y) * 4 + static_cast<std::size_t>(direction - 4)];
    if (seen == repairStamp_) return;  // the rest of this walk is done already
    seen = repairStamp_;
    const std::uint32_t here = code(x, y);
    if (here == kBlockedCell) return;
    if (here != kFreeCell) {
      markRescan(here);
      return;
    }
    const int px = x - dx, py = y - dy;  // the scan reaches (x, y) from (px, py) if the move is allowed
    if (!free(px, py) || !free(px + dx, py) || !free(px, py + dy)) return;
    x = px;
    y = py;
  }
}

void RepairableSubgoalGraph::setCells(CellRect rect, bool blocked) {
  stats_ = {};
  const int w = grid_.width(), h = grid_.height();
  rect = {std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, w), std::min(rect.y1, h)};
  if (rect.empty()) return;
  if (++repairStamp_ == 0) {  // wrapped: clear the stamps once
    std::fill(regionStamp_.begin(), regionStamp_.end(), 0);
    std::fill(walkStamp_.begin(), walkStamp_.end(), 0);
    std::fill(rescanStamp_.begin(), rescanStamp_.end(), 0);
    repairStamp_ = 1;
  }
  rescan_.clear();
  // Cells whose subgoal status may change: the rect grown by one (Definition 1 looks at
  // the 8 neighbours).
  const CellRect region{std::max(rect.x0 - 1, 0), std::max(rect.y0 - 1, 0), std::min(rect.x1 + 1, w),
                        std::min(rect.y1 + 1, h)};

  // Phase 1, old state: the cells whose clearances (or the cell their ray stops at) can
  // change are the region plus the row and column runs leading into it, up to and
  // including the first cell that is not free-non-subgoal. Their extents are the same
  // before and after the edit (cells outside the region keep their status).
  std::vector<int> left(static_cast<std::size_t>(region.y1 - region.y0)), right(left.size());
  std::vector<int> down(static_cast<std::size_t>(region.x1 - region.x0)), up(down.size());
  const auto collect = [&](int x, int y) {
    const std::size_t i = index(x, y);
    if (regionStamp_[i] == repairStamp_) return;
    regionStamp_[i] = repairStamp_;
    ++stats_.clearanceCells;
    const std::uint32_t here = cellCode(i);
    if (here < kBlockedCell) markRescan(here);  // its own rays or status change
    for (int d = 4; d < 8; ++d) walkBackDiagonal(x - kDirectionDx[d], y - kDirectionDy[d], d);
  };
  for (int y = region.y0; y < region.y1; ++y) {
    int x = region.x0 - 1;
    while (x >= 0 && passable(x, y)) collect(x--, y);
    if (x >= 0) collect(x, y);
    left[static_cast<std::size_t>(y - region.y0)] = std::max(x, 0);
    x = region.x1;
    while (x < w && passable(x, y)) collect(x++, y);
    if (x < w) collect(x, y);
    right[static_cast<std::size_t>(y - region.y0)] = std::min(x, w - 1);
  }
  for (int x = region.x0; x < region.x1; ++x) {
    int y = region.y0 - 1;
    while (y >= 0 && passable(x, y)) collect(x, y--);
    if (y >= 0) collect(x, y);
    down[static_cast<std::size_t>(x - region.x0)] = std::max(y, 0);
    y = region.y1;
    while (y < h && passable(x, y)) collect(x, y++);
    if (y < h) collect(x, y);
    up[static_cast<std::size_t>(x - region.x0)] = std::min(y, h - 1);
  }
  for (int y = region.y0; y < region.y1; ++y)
    for (int x = region.x0; x < region.x1; ++x) {
      collect(x, y);
      // Read as a corner cell of a diagonal move from (x, y) - c.
      for (int c = 0; c < 4; ++c) {
        const int ux = x - kDirectionDx[c], uy = y - kDirectionDy[c];
        walkBackDiagonal(ux, uy, 4 + c);            // diagonal c + next cardinal
        walkBackDiagonal(ux, uy, 4 + (c + 3) % 4);  // diagonal previous cardinal + c
      }
    }
  stats_.changedRegionCells = static_cast<std::size_t>(region.x1 - region.x0) * (region.y1 - region.y0);

  // Phase 2: drop the edges of every subgoal to rescan, edit, reclassify, recompute clearances.
  for (std::uint32_t slot : rescan_) {
    for (std::uint32_t other : adjacency_[slot])
      if (rescanStamp_[other] != repairStamp_) removeDirected(other, slot);
    directedEdges_ -= adjacency_[slot].size();
    adjacency_[slot].clear();
  }
  grid_.setBlocked(rect, blocked);
  for (int y = region.y0; y < region.y1; ++y)
    for (int x = region.x0; x < region.x1; ++x) {
      std::uint32_t& cell = cellCode(index(x, y));
      const std::uint32_t old = cell;
      const std::uint32_t status = classify(x, y);
      if (old < kBlockedCell && status != 0) {  // subgoal no more
        slotCells()[old] = {-1, -1};
        freeSlots_.push_back(old);
        cell = status;
      } else if (old >= kBlockedCell && status == 0) {
        markRescan(allocateSlot({x, y}));
      } else if (old >= kBlockedCell) {
        cell = status;
      }
    }
  for (int y = region.y0; y < region.y1; ++y) {
    const std::size_t r = static_cast<std::size_t>(y - region.y0);
    computeClearanceRow(y, left[r], right[r]);
  }
  for (int x = region.x0; x < region.x1; ++x) {
    const std::size_t c = static_cast<std::size_t>(x - region.x0);
    computeClearanceColumn(x, down[c], up[c]);
  }

  // Phase 3: rescan. The relation is symmetric, so an edge between two rescanned
  // subgoals is added from each side once, an edge to an untouched one from here both ways.
  for (std::uint32_t slot : rescan_) {
    const Cell cell = slotCells()[slot];
    if (cell.x < 0 || code(cell.x, cell.y) != slot) continue;  // removed
    ++stats_.rescannedSubgoals;
    clearance_.forEachDirectHReachable(cell, [&](std::uint32_t other, Cell) {
      addDirected(slot, other);
      if (rescanStamp_[other] != repairStamp_) addDirected(other, slot);
    });
  }
}

std::vector<Cell> RepairableSubgoalGraph::subgoalCells() const {
  std::vector<Cell> cells;
  for (int y = 0; y < grid_.height(); ++y)
    for (int x = 0; x < grid_.width(); ++x)
      if (code(x, y) < kBlockedCell) cells.push_back({x, y});
  return cells;
}

std::vector<std::pair<Cell, Cell>> RepairableSubgoalGraph::edgeCellPairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> keys;
  const auto& slots = slotCells();
  for (std::uint32_t slot = 0; slot < slots.size(); ++slot) {
    const Cell a = slots[slot];
    if (a.x < 0) continue;
    for (std::uint32_t other : adjacency_[slot]) {
      const Cell b = slots[other];
      if (index(a.x, a.y) < index(b.x, b.y)) keys.push_back({index(a.x, a.y), index(b.x, b.y)});
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<Cell, Cell>> pairs;
  pairs.reserve(keys.size());
  const auto cellOf = [&](std::size_t i) {
    return Cell{static_cast<int>(i % static_cast<std::size_t>(grid_.width())),
                static_cast<int>(i / static_cast<std::size_t>(grid_.width()))};
  };
  for (const auto& [a, b] : keys) pairs.push_back({cellOf(a), cellOf(b)});
  return pairs;
}

PathStatus RepairableSubgoalGraph::findPath(Cell start, Cell goal, RepairQueryWorkspace& workspace, GridPath& out,
                                            int snapRadius) const {
  const std::vector<std::uint32_t>* const adjacency = adjacency_.data();  // by value, as in SubgoalGraph
  const auto forEachNeighbour = [adjacency](std::uint32_t id, auto&& visit) SGRL_LAMBDA_FORCE_INLINE {
    for (std::uint32_t next : adjacency[id]) visit(next);
  };
  return detail::findSubgoalPath(grid_, clearance_, forEachNeighbour, start, goal, snapRadius,
                                 detail::stateOf(workspace.state_), out);
}

}  // namespace sgrl
