#pragma once
// Maps for the physics, robot and sensor tests and benchmarks: a minimal MovingAI reader
// (kept here so these tests do not depend on the importer under test elsewhere), a
// seeded random map and a procedural office floor.
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "sgrl/grid.h"

namespace sgrl::test {

/// Reads a MovingAI .map (rows top-down in the file, row 0 at the bottom in the Grid).
/// Returns an empty grid if the file is missing or malformed.
inline Grid readMovingAiMap(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  int width = -1, height = -1;
  while (in >> word && word != "map") {
    if (word == "width") in >> width;
    if (word == "height") in >> height;
  }
  if (width <= 0 || height <= 0) return {};
  Grid grid(width, height);
  for (int row = 0; row < height; ++row) {
    std::string line;
    if (!(in >> line) || static_cast<int>(line.size()) < width) return {};
    for (int x = 0; x < width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      const bool passable = c == '.' || c == 'G' || c == 'S';
      grid.setBlocked(x, height - 1 - row, !passable);
    }
  }
  return grid;
}

/// Each cell blocked with probability `fraction` (std::mt19937_64 with `seed`).
inline Grid randomGrid(int width, int height, double fraction, std::uint64_t seed, double cellSize = 1.0,
                       Vec2 origin = {}) {
  Grid grid(width, height, cellSize, origin);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) grid.setBlocked(x, y, unit(rng) < fraction);
  return grid;
}

/// An office floor: outer wall, a horizontal corridor, rooms of 8 x 8 cells on both
/// sides with 2-cell doors onto the corridor, and a few desks (2 x 1 blocks) per room.
inline Grid officeGrid(int roomsPerSide = 6, std::uint64_t seed = 7) {
  const int room = 8, wall = 1, corridor = 4;
  const int width = roomsPerSide * (room + wall) + wall;
  const int height = 2 * (room + wall) + corridor + wall;
  Grid grid(width, height);
  std::mt19937_64 rng(seed);
  auto hline = [&](int y, int x0, int x1) { grid.setBlocked(CellRect{x0, y, x1, y + 1}); };
  auto vline = [&](int x, int y0, int y1) { grid.setBlocked(CellRect{x, y0, x + 1, y1}); };
  hline(0, 0, width);
  hline(height - 1, 0, width);
  vline(0, 0, height);
  vline(width - 1, 0, height);
  const int lowerTop = wall + room;                 // wall row between lower rooms and corridor
  const int upperBottom = lowerTop + 1 + corridor;  // wall row between corridor and upper rooms
  hline(lowerTop, 0, width);
  hline(upperBottom, 0, width);
  for (int r = 0; r < roomsPerSide; ++r) {
    const int x0 = wall + r * (room + wall);
    if (r > 0) {
      vline(x0 - 1, 0, lowerTop);
      vline(x0 - 1, upperBottom, height);
    }
    const int door = x0 + 3;
    grid.setBlocked(CellRect{door, lowerTop, door + 2, lowerTop + 1}, false);
    grid.setBlocked(CellRect{door, upperBottom, door + 2, upperBottom + 1}, false);
    for (int base : {wall, upperBottom + 1}) {
      for (int desk = 0; desk < 2; ++desk) {
        const int dx = x0 + 1 + static_cast<int>(rng() % 5);
        const int dy = base + 1 + static_cast<int>(rng() % 6);
        grid.setBlocked(CellRect{dx, dy, dx + 2, dy + 1});
      }
    }
  }
  return grid;
}

}  // namespace sgrl::test
