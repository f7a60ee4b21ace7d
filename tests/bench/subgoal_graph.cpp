// Simple Subgoal Graph: construction time (shared maps and a 1000 x 1000 random map)
// and H-time of FindPath (connect + search) and FindPath + refinement over the
// queries of each map's .scen file. Timings are reported, never asserted.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_scenarios.h"
#include "sgrl/subgoal_graph.h"

namespace {

using namespace sgrl;

struct Graphs {
  SubgoalGraph graph;
};
using Scenario = bench::Scenario<Graphs>;

const Scenario* scenario(const std::string& name) {
  return bench::loadScenario<Graphs>(name, [](Scenario& s) { s.graph = std::move(*SubgoalGraph::build(s.grid)); });
}

const auto& kMaps = bench::kScenarioMaps;

void BM_SubgoalGraphBuild(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  for (auto _ : state) benchmark::DoNotOptimize(SubgoalGraph::build(s->grid));
  state.SetLabel(std::string(kMaps[state.range(0)]) + " subgoals=" + std::to_string(s->graph.subgoalCount()) +
                 " edges=" + std::to_string(s->graph.edgeCount()));
}
BENCHMARK(BM_SubgoalGraphBuild)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_SubgoalGraphBuildRandom1M(benchmark::State& state) {
  const Grid grid = bench::randomMillionCellMap();
  std::size_t subgoals = 0, edges = 0;
  for (auto _ : state) {
    auto graph = SubgoalGraph::build(grid);
    subgoals = graph->subgoalCount();
    edges = graph->edgeCount();
  }
  state.SetLabel("1000x1000 20% random, subgoals=" + std::to_string(subgoals) + " edges=" + std::to_string(edges));
}
BENCHMARK(BM_SubgoalGraphBuildRandom1M)->Unit(benchmark::kMillisecond);

// One iteration = one query, cycling through the scenario's queries.
void BM_SubgoalFindPath(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  SubgoalQueryWorkspace ws;
  GridPath path;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [start, goal] = s->queries[i];
    s->graph.findPath(start, goal, ws, path, 0);
    benchmark::DoNotOptimize(path.length);
    if (++i == s->queries.size()) i = 0;
  }
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_SubgoalFindPath)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

void BM_SubgoalFindPathRefined(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  SubgoalQueryWorkspace ws;
  GridPath path;
  std::vector<Cell> cells;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [start, goal] = s->queries[i];
    s->graph.findPath(start, goal, ws, path, 0);
    cells.clear();
    if (path.found()) {
      cells.push_back(path.waypoints.front());
      for (std::size_t k = 1; k < path.waypoints.size(); ++k)
        appendDiagonalFirstSegment(path.waypoints[k - 1], path.waypoints[k], cells);
    }
    benchmark::DoNotOptimize(cells.data());
    if (++i == s->queries.size()) i = 0;
  }
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_SubgoalFindPathRefined)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
