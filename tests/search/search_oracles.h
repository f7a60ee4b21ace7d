#pragma once
// Independent truth for path tests: random maps and a plain Dijkstra written from
// conventions 2 alone (it shares no code with the library's searches).
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "sgrl/grid.h"

namespace sgrl::test {

/// Random map: each cell blocked with probability density; some maps also get
/// random rectangles so that corridors, rooms and long walls occur.
inline Grid randomMap(int width, int height, double density, std::uint64_t seed, int rectangles = 0) {
  Grid grid(width, height);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (unit(rng) < density) grid.setBlocked(x, y);
  std::uniform_int_distribution<int> px(0, std::max(width - 1, 0)), py(0, std::max(height - 1, 0));
  for (int r = 0; r < rectangles; ++r) {
    const int x0 = px(rng), y0 = py(rng);
    const int w = 1 + px(rng) / 4, h = 1 + py(rng) / 4;
    grid.setBlocked(CellRect{x0, y0, x0 + w, y0 + h});
  }
  return grid;
}

/// Single-source shortest path lengths (cells) on grid under conventions 2; +inf where
/// unreachable or blocked. Written from the rules, not from the library.
inline std::vector<double> dijkstraFrom(const Grid& grid, Cell source) {
  const int w = grid.width(), h = grid.height();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(w) * h, inf);
  const auto open = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && grid.cells()[static_cast<std::size_t>(y) * w + x] == 0;
  };
  if (!open(source.x, source.y)) return dist;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[static_cast<std::size_t>(source.y) * w + source.x] = 0.0;
  queue.push({0.0, source.y * w + source.x});
  while (!queue.empty()) {
    const auto [d, index] = queue.top();
    queue.pop();
    if (d > dist[index]) continue;
    const int x = index % w, y = index / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        if (!open(x + dx, y + dy)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!open(x + dx, y) || !open(x, y + dy))) continue;  // no corner cutting
        const double nd = d + (diagonal ? std::sqrt(2.0) : 1.0);
        const int next = (y + dy) * w + (x + dx);
        if (nd < dist[next]) {
          dist[next] = nd;
          queue.push({nd, next});
        }
      }
  }
  return dist;
}

/// Up to count random free cells (deterministic for a seed); empty if none free.
inline std::vector<Cell> randomFreeCells(const Grid& grid, int count, std::uint64_t seed) {
  std::vector<Cell> free;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.free(x, y)) free.push_back({x, y});
  std::vector<Cell> picked;
  if (free.empty()) return picked;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
  for (int i = 0; i < count; ++i) picked.push_back(free[pick(rng)]);
  return picked;
}

}  // namespace sgrl::test
