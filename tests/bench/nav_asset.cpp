// Baked levels: building a level from its map file (import, distance map, alert areas,
// graph) against loading its .nav (file read included), on Boston_0_512 and the 1 M-cell
// random map, for each graph kind. Timings are reported, never asserted; the issue's
// figures compare the two in one run (docs/asset-format.md, "Load times").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "bake/bake.h"
#include "bench_scenarios.h"
#include "sgrl/nav_asset.h"

namespace {

using namespace sgrl;

constexpr NavGraphKind kKinds[] = {NavGraphKind::Simple, NavGraphKind::TwoLevel, NavGraphKind::Hierarchy};

// Alert settings that leave the benchmark maps' free cells plannable (threshold 0.5 < 1
// cell), so the graphs are the ones of the MovingAI figures.
constexpr double kRobotRadius = 0.3, kSafety = 0.2;

std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() / "sgrl_bench_nav_asset";
    std::filesystem::create_directories(path);
    return path;
  }();
  return dir;
}

// The MovingAI map file of map 0 (Boston_0_512) or 1 (the 1 M-cell random map, written once).
std::string mapFile(int map) {
  if (map == 0) return test::mapPath("movingai/Boston_0_512.map");
  const std::filesystem::path path = scratch() / "random1m.map";
  if (!std::filesystem::exists(path)) {
    const Grid grid = bench::randomMillionCellMap();
    std::ofstream out(path);
    out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
    for (int y = grid.height() - 1; y >= 0; --y) {  // MovingAI rows run top-down
      std::string row(static_cast<std::size_t>(grid.width()), '.');
      for (int x = 0; x < grid.width(); ++x)
        if (grid.blocked(x, y)) row[static_cast<std::size_t>(x)] = '@';
      out << row << '\n';
    }
  }
  return path.string();
}

const char* mapName(int map) { return map == 0 ? "Boston_0_512" : "random 1000x1000 20%"; }

tools::BakeOptions bakeOptions(int map, NavGraphKind kind) {
  tools::BakeOptions options;
  options.mapPath = mapFile(map);
  options.robotRadius = kRobotRadius;
  options.safetyDistance = kSafety;
  options.graph = kind;
  return options;
}

// The baked .nav of (map, kind), made once per process.
std::string navFile(int map, NavGraphKind kind) {
  static std::map<std::pair<int, int>, std::string> files;
  std::string& file = files[{map, static_cast<int>(kind)}];
  if (file.empty()) {
    Result<tools::BakeOutput> baked = tools::bakeLevel(bakeOptions(map, kind));
    if (!baked) return {};
    file = (scratch() / (std::string("level") + std::to_string(map) + navGraphKindName(kind) + ".nav")).string();
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(baked->bytes.data()), static_cast<std::streamsize>(baked->bytes.size()));
  }
  return file;
}

// What a game without a baked asset would do at start-up: read the map file and build.
void BM_BuildLevelFromMap(benchmark::State& state) {
  const int map = static_cast<int>(state.range(0));
  const NavGraphKind kind = kKinds[state.range(1)];
  if (mapFile(map).empty()) return state.SkipWithError("shared maps not present");
  const tools::BakeOptions options = bakeOptions(map, kind);
  Result<NavPolicy> sa = tools::bundledNavPolicy(MdpKind::SubgoalApproaching);
  Result<NavPolicy> oa = tools::bundledNavPolicy(MdpKind::ObstacleAvoiding);
  std::size_t subgoals = 0;
  for (auto _ : state) {
    Result<tools::ImportedMap> imported = tools::importMap(options.mapPath);
    NavAssetInput input;
    input.grid = std::move(imported->grid);
    input.alert = {kRobotRadius, kSafety};
    input.graphKind = kind;
    input.sa = *sa;
    input.oa = *oa;
    Result<NavAsset> asset = NavAsset::build(std::move(input));
    subgoals = asset->subgoalCount();
    benchmark::DoNotOptimize(asset->edgeCount());
  }
  state.SetLabel(std::string(mapName(map)) + " " + navGraphKindName(kind) + " subgoals=" + std::to_string(subgoals));
}

// What a game with the baked asset does: NavAsset::loadFile (read + every check).
void BM_LoadLevelNav(benchmark::State& state) {
  const int map = static_cast<int>(state.range(0));
  const NavGraphKind kind = kKinds[state.range(1)];
  if (mapFile(map).empty()) return state.SkipWithError("shared maps not present");
  const std::string file = navFile(map, kind);
  if (file.empty()) return state.SkipWithError("bake failed");
  std::string description;
  for (auto _ : state) {
    Result<NavAsset> asset = NavAsset::loadFile(file);
    if (!asset) return state.SkipWithError(asset.message().c_str());
    benchmark::DoNotOptimize(asset->edgeCount());
    if (description.empty()) description = asset->graphDescription();
  }
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  state.SetLabel(std::string(mapName(map)) + " " + description);
}

void mapsAndKinds(benchmark::internal::Benchmark* b) {
  for (int map = 0; map < 2; ++map)
    for (int kind = 0; kind < 3; ++kind) b->Args({map, kind});
}
BENCHMARK(BM_BuildLevelFromMap)->Apply(mapsAndKinds)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadLevelNav)->Apply(mapsAndKinds)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
