#include "sgrl/grid_astar.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "search/path_query.h"
#include "search/search_heap_order.h"
#include "search/workspace_state.h"
#include "sgrl/octile.h"

namespace sgrl {
namespace {

using HeapOrder = detail::SearchHeapOrder;

double moveCost(int direction) { return direction < 4 ? 1.0 : kSqrt2; }

}  // namespace

namespace detail {

/// What GridAStarWorkspace hides: per-cell records reset by a generation stamp, and the heap.
struct GridAStarState {
  struct Node {
    double g;
    std::uint32_t stamp;
    std::uint8_t parentMove;  // direction index 0..7 of the move that reached the cell
    std::uint8_t closed;
  };
  struct HeapEntry {
    double f;
    double g;
    std::uint32_t cell;
  };
  void prepare(std::size_t cellCount) {
    if (nodes.size() != cellCount) {
      nodes.assign(cellCount, Node{0.0, 0, 0, 0});
      stamp = 0;
    }
    if (++stamp == 0) {  // wrapped: old stamps could alias, clear them once
      for (Node& node : nodes) node.stamp = 0;
      stamp = 1;
    }
    heap.clear();
    expanded = 0;
  }
  std::vector<Node> nodes;
  std::vector<HeapEntry> heap;
  std::uint32_t stamp = 0;
  std::size_t expanded = 0;
};

}  // namespace detail

GridAStarWorkspace::GridAStarWorkspace() noexcept = default;
GridAStarWorkspace::~GridAStarWorkspace() = default;
GridAStarWorkspace::GridAStarWorkspace(GridAStarWorkspace&&) noexcept = default;
GridAStarWorkspace& GridAStarWorkspace::operator=(GridAStarWorkspace&&) noexcept = default;
std::size_t GridAStarWorkspace::expandedCount() const { return state_ ? state_->expanded : 0; }

PathStatus gridAStar(const Grid& grid, Cell start, Cell goal, GridAStarWorkspace& workspace, GridPath& out,
                     int snapRadius) {
  detail::GridAStarState& ws = detail::stateOf(workspace.state_);
  if (!beginPathQuery(grid, start, goal, snapRadius, out)) return out.status;
  start = out.start;
  goal = out.goal;

  const int width = grid.width(), height = grid.height();
  const std::uint8_t* blocked = grid.cells().data();
  ws.prepare(grid.cellCount());
  auto& nodes = ws.nodes;
  auto& heap = ws.heap;
  const std::uint32_t stamp = ws.stamp;
  const auto cellIndex = [width](int x, int y) { return static_cast<std::uint32_t>(y * width + x); };
  const auto isFree = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height && blocked[y * width + x] == 0;
  };
  const std::uint32_t goalIndex = cellIndex(goal.x, goal.y);

  const std::uint32_t startIndex = cellIndex(start.x, start.y);
  nodes[startIndex] = {0.0, stamp, 0, 0};
  heap.push_back({octileDistance(start, goal), 0.0, startIndex});
  bool reached = false;
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), HeapOrder{});
    const auto entry = heap.back();
    heap.pop_back();
    detail::GridAStarState::Node& node = nodes[entry.cell];
    if (node.closed || entry.g > node.g) continue;  // stale heap entry
    node.closed = 1;
    ++ws.expanded;
    if (entry.cell == goalIndex) {
      reached = true;
      break;
    }
    const int x = static_cast<int>(entry.cell % static_cast<std::uint32_t>(width));
    const int y = static_cast<int>(entry.cell / static_cast<std::uint32_t>(width));
    bool freeCardinal[4];
    for (int d = 0; d < 4; ++d) freeCardinal[d] = isFree(x + kDirectionDx[d], y + kDirectionDy[d]);
    for (int d = 0; d < 8; ++d) {
      if (d < 4) {
        if (!freeCardinal[d]) continue;
      } else if (!freeCardinal[d - 4] || !freeCardinal[(d - 3) % 4] ||
                 !isFree(x + kDirectionDx[d], y + kDirectionDy[d])) {
        continue;
      }
      const int nx = x + kDirectionDx[d], ny = y + kDirectionDy[d];
      const std::uint32_t next = cellIndex(nx, ny);
      const double g = entry.g + moveCost(d);
      detail::GridAStarState::Node& successor = nodes[next];
      if (successor.stamp == stamp && (successor.closed || g >= successor.g)) continue;
      successor = {g, stamp, static_cast<std::uint8_t>(d), 0};
      heap.push_back({g + octileDistance(nx - goal.x, ny - goal.y), g, next});
      std::push_heap(heap.begin(), heap.end(), HeapOrder{});
    }
  }
  if (!reached) return out.status = PathStatus::Unreachable;

  // Walk parents back from the goal, then reverse.
  Cell cell = goal;
  out.waypoints.push_back(cell);
  while (!(cell == start)) {
    const int d = nodes[cellIndex(cell.x, cell.y)].parentMove;
    cell.x -= kDirectionDx[d];
    cell.y -= kDirectionDy[d];
    out.waypoints.push_back(cell);
  }
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  out.length = waypointLength(out.waypoints);
  return out.status = PathStatus::Found;
}

}  // namespace sgrl
