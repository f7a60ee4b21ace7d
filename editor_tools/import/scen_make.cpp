#include "import/scen_make.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <queue>
#include <random>

#include "import/scen.h"

namespace sgrl::tools {

std::vector<double> gridDijkstra(const Grid& grid, Cell source) {
  const int w = grid.width(), h = grid.height();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), inf);
  if (!grid.free(source.x, source.y)) return dist;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; };
  dist[index(source.x, source.y)] = 0.0;
  queue.push({0.0, index(source.x, source.y)});
  const double diagonalCost = std::sqrt(2.0);
  while (!queue.empty()) {
    const auto [d, at] = queue.top();
    queue.pop();
    if (d > dist[at]) continue;
    const int x = static_cast<int>(at % static_cast<std::size_t>(w)),
              y = static_cast<int>(at / static_cast<std::size_t>(w));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !grid.free(x + dx, y + dy)) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && (!grid.free(x + dx, y) || !grid.free(x, y + dy))) continue;  // no corner cutting
        const double next = d + (diagonal ? diagonalCost : 1.0);
        const std::size_t to = index(x + dx, y + dy);
        if (next < dist[to]) {
          dist[to] = next;
          queue.push({next, to});
        }
      }
  }
  return dist;
}

Result<std::string> randomScenText(const Grid& grid, const RandomScenSettings& settings, std::uint64_t seed) {
  if (settings.starts < 1 || settings.starts > 100000)
    return Error{"RandomScenSettings::starts = " + std::to_string(settings.starts) + " is out of range 1..100000"};
  if (settings.goalsPerStart < 1 || settings.goalsPerStart > 1000)
    return Error{"RandomScenSettings::goalsPerStart = " + std::to_string(settings.goalsPerStart) +
                 " is out of range 1..1000"};
  std::vector<Cell> freeCells;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.free(x, y)) freeCells.push_back({x, y});
  if (freeCells.size() < 2) return Error{"the map has fewer than two free cells: no scenario can be made"};
  std::mt19937_64 random(seed);
  const auto pick = [&](const std::vector<Cell>& cells) { return cells[random() % cells.size()]; };
  std::string text = "version 1\n";
  std::vector<Cell> reachable;
  int written = 0;
  for (long draws = 0; written < settings.starts && draws < 100L * settings.starts; ++draws) {
    const Cell start = pick(freeCells);
    const std::vector<double> dist = gridDijkstra(grid, start);
    reachable.clear();
    for (const Cell& c : freeCells)
      if (!(c == start) && std::isfinite(dist[static_cast<std::size_t>(c.y) * grid.width() + c.x]))
        reachable.push_back(c);
    if (reachable.empty()) continue;
    ++written;
    for (int k = 0; k < settings.goalsPerStart; ++k) {
      const Cell goal = pick(reachable);
      const double length = dist[static_cast<std::size_t>(goal.y) * grid.width() + goal.x];
      const Cell s = gridToScenCell(start, grid.height()), g = gridToScenCell(goal, grid.height());
      char line[512];
      std::snprintf(line, sizeof line, "%d\t%s\t%d\t%d\t%d\t%d\t%d\t%d\t%.8f\n", static_cast<int>(length / 4.0),
                    settings.mapName.c_str(), grid.width(), grid.height(), s.x, s.y, g.x, g.y, length);
      text += line;
    }
  }
  if (written == 0) return Error{"no free cell of the map reaches another one: no scenario can be made"};
  return text;
}

}  // namespace sgrl::tools
