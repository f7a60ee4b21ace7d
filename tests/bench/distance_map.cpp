// Distance map benchmarks on the 1165 x 945 Willow Garage map (conventions 3):
//  * full build, reported as time per cell;
//  * a 3x3 obstacle appearing then disappearing (setBlocked + setFree), next to a
//    full rebuild timed in the same run, reported as the speed-up ratio.
// Run: build-distance/bin/bench_distance_map
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "import/import_map.h"
#include "sgrl/distance_map.h"
#include "test_paths.h"

namespace {

// Rooms separated by walls with doors, same size and cell size as the Willow map.
sgrl::Grid syntheticWillowSizedMap() {
  sgrl::Grid grid(1165, 945, 0.05);
  std::mt19937_64 rng(2010);
  std::uniform_int_distribution<int> door(10, 70);
  for (int x = 0; x < grid.width(); x += 97)
    for (int y = 0; y < grid.height(); ++y)
      if (y % 120 > 30) grid.setBlocked(sgrl::CellRect{x, y, x + 3, y + 1});
  for (int y = 0; y < grid.height(); y += 120) {
    const int gap = door(rng);
    grid.setBlocked(sgrl::CellRect{0, y, grid.width(), y + 3});
    for (int x = gap; x < grid.width(); x += 150) grid.setBlocked(sgrl::CellRect{x, y, x + 20, y + 3}, false);
  }
  return grid;
}

// Process CPU time in seconds: the machine is shared, so wall time is noisy.
double cpuNow() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

const sgrl::Grid& benchmarkMap() {
  static const sgrl::Grid grid = [] {
    const std::string path = sgrl::test::mapPath("ros/willow-full-0.05.yaml");
    if (!path.empty()) {
      auto imported = sgrl::tools::importMap(path);
      if (imported) return imported->grid;
      std::fprintf(stderr, "bench_distance_map: %s; using a synthetic map\n", imported.error().message.c_str());
    } else {
      std::fprintf(stderr, "bench_distance_map: willow-full-0.05.yaml not found; using a synthetic map\n");
    }
    return syntheticWillowSizedMap();
  }();
  return grid;
}

void BM_FullBuild(benchmark::State& state) {
  const sgrl::Grid& grid = benchmarkMap();
  for (auto _ : state) {
    sgrl::DistanceMap map = sgrl::DistanceMap::build(grid).value();
    benchmark::DoNotOptimize(map.squaredCellDistances().data());
  }
  state.counters["cells"] = static_cast<double>(grid.cellCount());
  state.counters["time_per_cell"] =
      benchmark::Counter(static_cast<double>(grid.cellCount()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullBuild)->Unit(benchmark::kMillisecond);

// The same transform into an existing map's storage (no allocation, no page faults).
void BM_FullRebuildInPlace(benchmark::State& state) {
  const sgrl::Grid& grid = benchmarkMap();
  sgrl::DistanceMap map = sgrl::DistanceMap::build(grid).value();
  for (auto _ : state) {
    if (!map.rebuild(grid).ok()) state.SkipWithError("the benchmark map is too large for a distance map");
    benchmark::DoNotOptimize(map.squaredCellDistances().data());
  }
  state.counters["blocked_fraction"] = static_cast<double>(grid.blockedCount()) / static_cast<double>(grid.cellCount());
  state.counters["time_per_cell"] =
      benchmark::Counter(static_cast<double>(grid.cellCount()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullRebuildInPlace)->Unit(benchmark::kMillisecond);

// Where the 3x3 obstacle goes: the free cell of largest clearance (worst case in free
// space), a free cell of median clearance, and a cell two cells from a wall.
enum Placement { kLargestClearance = 0, kMedianClearance = 1, kNearWall = 2 };

sgrl::Cell placement(const sgrl::DistanceMap& map, Placement where) {
  std::vector<std::pair<std::int32_t, int>> freeCells;  // (squared clearance, index)
  for (int y = 2; y < map.height() - 2; ++y)
    for (int x = 2; x < map.width() - 2; ++x) {
      const std::int32_t squared = map.squaredCellDistance(x, y);
      // The 3x3 must fit in free space: clearance of at least two cells.
      if (squared >= 4) freeCells.push_back({squared, y * map.width() + x});
    }
  if (freeCells.empty()) return {map.width() / 2, map.height() / 2};
  std::sort(freeCells.begin(), freeCells.end());
  std::size_t pick = freeCells.size() - 1;
  if (where == kMedianClearance) pick = freeCells.size() / 2;
  if (where == kNearWall) pick = 0;  // smallest clearance >= 2: next to a wall
  const int index = freeCells[pick].second;
  return {index % map.width(), index / map.width()};
}

// Median CPU time of an in-place full rebuild (the cheaper of the two full builds).
double fullRebuildSeconds(const sgrl::Grid& grid) {
  std::vector<double> runs;
  sgrl::DistanceMap map = sgrl::DistanceMap::build(grid).value();
  for (int i = 0; i < 7; ++i) {
    const auto start = cpuNow();
    if (!map.rebuild(grid).ok()) return 0.0;  // cannot fail: build above took the same grid
    benchmark::DoNotOptimize(map.squaredCellDistances().data());
    runs.push_back(cpuNow() - start);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

void BM_Obstacle3x3AppearsAndDisappears(benchmark::State& state) {
  const sgrl::Grid& grid = benchmarkMap();
  sgrl::DistanceMap map = sgrl::DistanceMap::build(grid).value();
  const sgrl::Cell centre = placement(map, static_cast<Placement>(state.range(0)));
  const double clearance = std::sqrt(static_cast<double>(map.squaredCellDistance(centre.x, centre.y)));
  const sgrl::CellRect block{centre.x - 1, centre.y - 1, centre.x + 2, centre.y + 2};
  const double rebuild = fullRebuildSeconds(grid);
  map.setBlocked(block);  // warm-up: update scratch is allocated once
  map.setFree(block);
  std::size_t touched = 0, changed = 0;
  const double start = cpuNow();
  for (auto _ : state) {
    map.setBlocked(block);
    touched = map.lastUpdateStats().floodCells;
    changed = map.lastUpdateStats().changedCells;
    map.setFree(block);
    touched += map.lastUpdateStats().floodCells + map.lastUpdateStats().recomputedCells;
    benchmark::DoNotOptimize(map.squaredCellDistances().data());
  }
  const double update =
      (cpuNow() - start) / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["clearance_cells"] = clearance;
  state.counters["cells_touched"] = static_cast<double>(touched);
  state.counters["cells_changed"] = static_cast<double>(changed);
  state.counters["rebuild_ms"] = rebuild * 1e3;
  state.counters["speedup_vs_rebuild"] = rebuild / update;
}
BENCHMARK(BM_Obstacle3x3AppearsAndDisappears)
    ->ArgName("placement(0=largest,1=median_clearance,2=near_wall)")
    ->Arg(kLargestClearance)
    ->Arg(kMedianClearance)
    ->Arg(kNearWall)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
