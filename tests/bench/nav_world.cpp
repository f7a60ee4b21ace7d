// NavWorld crowd cost on den520d (256 x 257 cells, the paper's regime: one cell is one
// world unit, robot radius 0.3, safety 0.9): N agents at seeded free places with goals
// across the map (so that their routes cross); an agent that arrives or is stuck gets a
// new goal, so the crowd never runs out of work (setGoal plans at once).
//
//   BM_NavWorldCrowdFixedStep/N: one fixed step (0.1 s): every moving agent's move and
//     overlap check, plus the sensors and policies of the agents deciding in it (all of
//     them every 5th step without staggering).
//   BM_NavWorldCrowdFrames/N/workers/stagger: the game loop at 60 Hz for 60 simulated
//     seconds (3600 frames of 1/60 s; 20 s for 10,000 agents, to keep the run short).
//     Every 6th frame carries a fixed step. Counters: per frame, wall time mean_ms, p99_ms
//     and worst_ms, and the calling thread's CPU time cpu_mean_ms and cpu_p99_ms (immune
//     to other processes taking the core; with workers it leaves out their share).
//     step_mean_ms: the mean of the frames that carried a fixed step. One iteration.
//   BM_NavWorldCrowdMemory/N: heap bytes per agent, measured with glibc's mallinfo2 (all
//     heap blocks in use, Box2D's included) before and after adding the N agents and
//     setting their goals, divided by N; world_bytes: the empty world.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <memory>
#include <random>
#include <vector>

#include "bake/bake.h"
#include "sgrl/nav_world.h"
#include "test_paths.h"

namespace {

using namespace sgrl;

std::shared_ptr<const NavAsset> den520d() {
  static const std::shared_ptr<const NavAsset> asset = []() -> std::shared_ptr<const NavAsset> {
    const std::string path = test::mapPath("movingai/den520d.map");
    if (path.empty()) return nullptr;
    tools::BakeOptions options;
    options.mapPath = path;
    Result<tools::BakeOutput> baked = tools::bakeLevel(options);
    if (!baked) return nullptr;
    return std::make_shared<const NavAsset>(std::move(baked->asset));
  }();
  return asset;
}

NavWorldDef crowdDef(int workers, bool stagger) {
  NavWorldDef def;
  def.decisionWorkers = workers;
  def.staggerDecisions = stagger;
  return def;
}

/// A free point of the planning grid (a cell centre), drawn from rng.
Vec2 randomFreePoint(const NavAsset& asset, std::mt19937_64& rng) {
  const Grid& planning = asset.planningGrid();
  std::uniform_int_distribution<int> x(0, planning.width() - 1), y(0, planning.height() - 1);
  for (;;) {
    const int cx = x(rng), cy = y(rng);
    if (!planning.blocked(cx, cy)) return planning.cellCenter(cx, cy);
  }
}

/// Adds agents at seeded free places to world, each with a reachable goal elsewhere.
void populate(NavWorld& world, int agents) {
  std::mt19937_64 rng(2026);
  while (static_cast<int>(world.agentCount()) < agents) {
    AgentDef def;
    const Vec2 start = randomFreePoint(world.asset(), rng);
    def.pose = {start.x, start.y, 0.0};
    Result<AgentId> agent = world.addAgent(def);
    if (!agent) continue;  // overlaps another agent: draw again
    Result<GoalPlan> plan = world.setGoal(*agent, randomFreePoint(world.asset(), rng));
    if (!plan || plan->status != AgentStatus::Moving) (void)world.removeAgent(*agent);
  }
}

std::unique_ptr<NavWorld> crowd(int agents, const NavWorldDef& def) {
  std::shared_ptr<const NavAsset> asset = den520d();
  if (!asset) return nullptr;
  Result<NavWorld> made = NavWorld::create(asset, def);
  if (!made) return nullptr;
  auto world = std::make_unique<NavWorld>(std::move(*made));
  populate(*world, agents);
  return world;
}

/// Steps the crowd by frameSeconds; arrived or stuck agents get new goals (not timed).
class CrowdDriver {
 public:
  explicit CrowdDriver(NavWorld& world) : world_(world) {}
  int step(double frameSeconds) {
    Result<NavStepInfo> info = world_.step(frameSeconds);
    benchmark::DoNotOptimize(info);
    return info ? info->fixedSteps : 0;
  }
  void giveNewGoals() {
    for (const NavEvent& event : world_.events())
      if (event.kind == NavEventKind::GoalReached || event.kind == NavEventKind::Stuck) {
        (void)world_.setGoal(event.agent, randomFreePoint(world_.asset(), rng_));
        ++newGoals_;
      }
  }
  std::size_t newGoals() const { return newGoals_; }

 private:
  NavWorld& world_;
  std::mt19937_64 rng_{7};
  std::size_t newGoals_ = 0;
};

void BM_NavWorldCrowdFixedStep(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  std::unique_ptr<NavWorld> world = crowd(agents, crowdDef(1, false));
  if (!world) {
    state.SkipWithError("den520d is not available (../shared/maps or tests/data)");
    return;
  }
  const double fixed = world->def().fixedStepSeconds;
  CrowdDriver driver(*world);
  for (int i = 0; i < 10; ++i) {  // past the first decisions
    driver.step(fixed);
    driver.giveNewGoals();
  }
  for (auto _ : state) {
    driver.step(fixed);
    driver.giveNewGoals();
  }
  state.counters["agents"] = static_cast<double>(world->agentCount());
  state.counters["new_goals"] = static_cast<double>(driver.newGoals());
  state.counters["ns_per_agent"] = benchmark::Counter(
      static_cast<double>(agents), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NavWorldCrowdFixedStep)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

/// mean, p99 and worst of times (seconds), in milliseconds.
struct FrameFigures {
  double mean = 0.0, p99 = 0.0, worst = 0.0;
};
FrameFigures figures(std::vector<double> times) {
  FrameFigures f;
  if (times.empty()) return f;
  std::sort(times.begin(), times.end());
  double sum = 0.0;
  for (double t : times) sum += t;
  f.mean = sum / static_cast<double>(times.size()) * 1e3;
  const std::size_t rank = (times.size() * 99 + 99) / 100;  // ceil(0.99 n), 1-based
  f.p99 = times[std::min(rank, times.size()) - 1] * 1e3;
  f.worst = times.back() * 1e3;
  return f;
}

void BM_NavWorldCrowdFrames(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const int workers = static_cast<int>(state.range(1));
  const bool stagger = state.range(2) != 0;
  std::unique_ptr<NavWorld> world = crowd(agents, crowdDef(workers, stagger));
  if (!world) {
    state.SkipWithError("den520d is not available (../shared/maps or tests/data)");
    return;
  }
  const int frames = agents > 1000 ? 1200 : 3600;  // 20 s or 60 s at 60 Hz
  const double frame = 1.0 / 60.0;
  CrowdDriver driver(*world);
  std::vector<double> wall, cpu, stepFrames;
  wall.reserve(static_cast<std::size_t>(frames));
  cpu.reserve(static_cast<std::size_t>(frames));
  for (auto _ : state) {
    for (int i = 0; i < frames; ++i) {
      const double cpu0 = threadCpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      const int steps = driver.step(frame);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      cpu.push_back(threadCpuSeconds() - cpu0);
      wall.push_back(seconds);
      if (steps > 0) stepFrames.push_back(seconds);
      driver.giveNewGoals();  // the game's own work, not the world's step
    }
  }
  const FrameFigures w = figures(wall), c = figures(cpu), s = figures(stepFrames);
  state.counters["agents"] = static_cast<double>(world->agentCount());
  state.counters["workers"] = workers;
  state.counters["stagger"] = stagger ? 1 : 0;
  state.counters["sim_s"] = world->simulatedSeconds();
  state.counters["mean_ms"] = w.mean;
  state.counters["p99_ms"] = w.p99;
  state.counters["worst_ms"] = w.worst;
  state.counters["cpu_mean_ms"] = c.mean;
  state.counters["cpu_p99_ms"] = c.p99;
  state.counters["step_mean_ms"] = s.mean;
  state.counters["new_goals"] = static_cast<double>(driver.newGoals());
}
BENCHMARK(BM_NavWorldCrowdFrames)
    ->ArgNames({"agents", "workers", "stagger"})
    ->ArgsProduct({{100, 1000, 10000}, {1, 2}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

std::size_t heapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

void BM_NavWorldCrowdMemory(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  std::shared_ptr<const NavAsset> asset = den520d();
  if (!asset) {
    state.SkipWithError("den520d is not available (../shared/maps or tests/data)");
    return;
  }
  double perAgent = 0.0, worldBytes = 0.0;
  for (auto _ : state) {
    const std::size_t before = heapInUse();
    Result<NavWorld> made = NavWorld::create(asset);
    if (!made) {
      state.SkipWithError(made.message().c_str());
      return;
    }
    const std::size_t empty = heapInUse();
    populate(*made, agents);
    const std::size_t full = heapInUse();
    worldBytes = static_cast<double>(empty - before);
    perAgent = static_cast<double>(full - empty) / agents;
  }
  state.counters["bytes_per_agent"] = perAgent;
  state.counters["world_bytes"] = worldBytes;
}
BENCHMARK(BM_NavWorldCrowdMemory)->Arg(1000)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
