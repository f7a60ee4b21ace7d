// Grid A* (the H-time baseline): one iteration = one query of a map's .scen file,
// cycling through them. Timings are reported, never asserted.
#include <benchmark/benchmark.h>

#include <string>

#include "import/import_map.h"
#include "import/scen.h"
#include "sgrl/grid_astar.h"
#include "test_paths.h"

namespace {

using namespace sgrl;

const char* const kMaps[] = {"den520d.map",   "AR0011SR.map",       "Boston_0_512.map", "brc202d.map",
                             "8room_000.map", "random512-10-0.map", "maze512-1-0.map"};

void BM_GridAStar(benchmark::State& state) {
  const std::string path = test::mapPath(std::string("movingai/") + kMaps[state.range(0)]);
  if (path.empty()) return state.SkipWithError("shared maps not present");
  const auto map = tools::importMap(path);
  const auto scen = tools::loadScen(path + ".scen");
  if (!map || !scen) return state.SkipWithError("cannot load the map or its scenario");
  std::vector<std::pair<Cell, Cell>> queries;
  for (const auto& q : scen->queries)
    queries.push_back(
        {tools::scenToGridCell(q.start, map->grid.height()), tools::scenToGridCell(q.goal, map->grid.height())});
  GridAStarWorkspace ws;
  GridPath result;
  std::size_t i = 0;
  for (auto _ : state) {
    gridAStar(map->grid, queries[i].first, queries[i].second, ws, result, 0);
    benchmark::DoNotOptimize(result.length);
    if (++i == queries.size()) i = 0;
  }
  state.SetLabel(kMaps[state.range(0)]);
}
BENCHMARK(BM_GridAStar)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
