#pragma once
// The shared MovingAI scenarios and the 1 M-cell random map of the subgoal-graph
// benchmarks: each map is loaded once per process with its .scen queries converted to
// grid cells (conventions 1), plus whatever graphs a benchmark builds from it.
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "import/import_map.h"
#include "import/scen.h"
#include "sgrl/grid.h"
#include "test_paths.h"

namespace sgrl::bench {

/// The seven shared maps of the figures, in the order of its table.
inline constexpr const char* kScenarioMaps[] = {"den520d.map",    "AR0011SR.map",  "Boston_0_512.map",
                                                "brc202d.map",    "8room_000.map", "random512-10-0.map",
                                                "maze512-1-0.map"};

/// A map, its scenario's (start, goal) cells, and the graphs of one benchmark (Graphs).
template <class Graphs>
struct Scenario : Graphs {
  Grid grid;
  std::vector<std::pair<Cell, Cell>> queries;
};

/// Loaded once per map name and kept for the process; build(scenario) fills the graphs
/// after grid and queries are set. nullptr when the shared maps are absent.
template <class Graphs, class Build>
const Scenario<Graphs>* loadScenario(const std::string& name, Build&& build) {
  static std::map<std::string, std::unique_ptr<Scenario<Graphs>>> cache;
  auto& slot = cache[name];
  if (!slot) {
    const std::string path = test::mapPath("movingai/" + name);
    if (path.empty()) return nullptr;
    auto map = tools::importMap(path);
    auto scen = tools::loadScen(path + ".scen");
    if (!map || !scen) return nullptr;
    auto s = std::make_unique<Scenario<Graphs>>();
    s->grid = map->grid;
    for (const auto& q : scen->queries)
      s->queries.push_back(
          {tools::scenToGridCell(q.start, s->grid.height()), tools::scenToGridCell(q.goal, s->grid.height())});
    build(*s);
    slot = std::move(s);
  }
  return slot.get();
}

/// 1000 x 1000 cells, each blocked with probability 0.2 (seed 7): the 1 M-cell map of
/// the construction budgets.
inline Grid randomMillionCellMap() {
  Grid grid(1000, 1000);
  std::mt19937_64 rng(7);
  std::bernoulli_distribution blocked(0.2);
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x)
      if (blocked(rng)) grid.setBlocked(x, y);
  return grid;
}

}  // namespace sgrl::bench
