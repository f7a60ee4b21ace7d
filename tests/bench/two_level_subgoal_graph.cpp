// Two-level subgoal graph and the subgoal hierarchy next to the simple graph:
// construction time (shared maps and a 1000 x 1000 random map) and the H-time of
// FindPath, and FindPath + refinement into the full cell path, over each map's .scen
// queries. All graphs are timed in the same process so that their ratios survive a
// noisy machine. Timings are never asserted.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_scenarios.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace {

using namespace sgrl;

struct Graphs {
  SubgoalGraph simple;
  TwoLevelSubgoalGraph twoLevel;
  SubgoalHierarchy hierarchy;
};
using Scenario = bench::Scenario<Graphs>;

const Scenario* scenario(const std::string& name) {
  return bench::loadScenario<Graphs>(name, [](Scenario& s) {
    s.simple = std::move(*SubgoalGraph::build(s.grid));
    s.twoLevel = std::move(*TwoLevelSubgoalGraph::build(s.grid));
    s.hierarchy = std::move(*SubgoalHierarchy::build(s.grid));
  });
}

const auto& kMaps = bench::kScenarioMaps;

std::string label(const Scenario& s, const char* map) {
  return std::string(map) + " subgoals=" + std::to_string(s.twoLevel.subgoalCount()) +
         " global=" + std::to_string(s.twoLevel.globalSubgoalCount()) +
         " edges=" + std::to_string(s.twoLevel.edgeCount()) +
         " global_edges=" + std::to_string(s.twoLevel.globalEdgeCount());
}

void BM_TwoLevelBuild(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  for (auto _ : state) benchmark::DoNotOptimize(TwoLevelSubgoalGraph::build(s->grid));
  state.SetLabel(label(*s, kMaps[state.range(0)]));
}
BENCHMARK(BM_TwoLevelBuild)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_TwoLevelBuildRandom1M(benchmark::State& state) {
  const Grid grid = bench::randomMillionCellMap();
  std::size_t subgoals = 0, global = 0;
  for (auto _ : state) {
    auto graph = TwoLevelSubgoalGraph::build(grid);
    subgoals = graph->subgoalCount();
    global = graph->globalSubgoalCount();
  }
  state.SetLabel("1000x1000 20% random, subgoals=" + std::to_string(subgoals) + " global=" + std::to_string(global));
}
BENCHMARK(BM_TwoLevelBuildRandom1M)->Unit(benchmark::kMillisecond);

// One iteration = one query, cycling through the scenario's queries.
template <class Graph, class Workspace>
void findPathLoop(benchmark::State& state, const Graph& graph, const Scenario& s, bool refine) {
  Workspace ws;
  GridPath path;
  std::vector<Cell> cells;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [start, goal] = s.queries[i];
    graph.findPath(start, goal, ws, path, 0);
    if (refine && path.found()) {
      cells.clear();
      cells.push_back(path.waypoints.front());
      for (std::size_t k = 1; k < path.waypoints.size(); ++k)
        appendDiagonalFirstSegment(path.waypoints[k - 1], path.waypoints[k], cells);
      benchmark::DoNotOptimize(cells.data());
    }
    benchmark::DoNotOptimize(path.length);
    if (++i == s.queries.size()) i = 0;
  }
}

void BM_TwoLevelFindPath(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  findPathLoop<TwoLevelSubgoalGraph, TwoLevelQueryWorkspace>(state, s->twoLevel, *s, false);
  state.SetLabel(label(*s, kMaps[state.range(0)]));
}
BENCHMARK(BM_TwoLevelFindPath)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

void BM_TwoLevelFindPathRefined(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  findPathLoop<TwoLevelSubgoalGraph, TwoLevelQueryWorkspace>(state, s->twoLevel, *s, true);
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_TwoLevelFindPathRefined)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

void BM_HierarchyFindPathRefined(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  findPathLoop<SubgoalHierarchy, SubgoalHierarchyWorkspace>(state, s->hierarchy, *s, true);
  state.SetLabel(std::string(kMaps[state.range(0)]) + " (" + hierarchySearchName(s->hierarchy.search()) + ")");
}
BENCHMARK(BM_HierarchyFindPathRefined)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

void BM_HierarchyBuild(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  for (auto _ : state) benchmark::DoNotOptimize(SubgoalHierarchy::build(s->grid));
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_HierarchyBuild)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_SimpleFindPathRefined(benchmark::State& state) {
  const Scenario* s = scenario(kMaps[state.range(0)]);
  if (!s) return state.SkipWithError("shared maps not present");
  findPathLoop<SubgoalGraph, SubgoalQueryWorkspace>(state, s->simple, *s, true);
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_SimpleFindPathRefined)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
