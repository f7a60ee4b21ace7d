#pragma once
// Writing MovingAI scenario files (.map.scen) for maps we generate: random start/goal
// pairs whose optimal lengths come from a plain grid Dijkstra written here from
// conventions 2 (it shares no code with the library's searches, so a scenario checks
// them independently).

#include <cstdint>
#include <string>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::tools {

/// Single-source shortest path lengths in cells under conventions 2 (8 moves, no corner
/// cutting); +inf where blocked or unreachable. Index y * width + x (grid cells, row 0 at
/// the bottom).
std::vector<double> gridDijkstra(const Grid& grid, Cell source);

struct RandomScenSettings {
  int starts = 250;       ///< Dijkstra runs (one per random free start), 1..100000
  int goalsPerStart = 4;  ///< queries per start, each to a random cell reachable from it, 1..1000
  std::string mapName;    ///< the .map file name written on every line (no folders)
};

/// Scenario text ("version 1", then one line per query, bucket = floor(length / 4),
/// lengths with 8 decimals) for starts and goals drawn with std::mt19937_64(seed) by
/// plain modular arithmetic (the same file on every machine). Starts with no other
/// reachable cell are drawn again (at most 100 x starts draws). Errors: settings out
/// of range, or no two free cells connected.
Result<std::string> randomScenText(const Grid& grid, const RandomScenSettings& settings, std::uint64_t seed);

}  // namespace sgrl::tools
