// NavWorld crowd cost: one fixed step (0.1 s) of N agents with crossing goals on
// den520d (256 x 257 cells, the paper's regime: one cell is one world unit, robot radius
// 0.3, safety 0.9). Every agent decides every 5 fixed steps (sensors + policy) and moves
// with an overlap check every fixed step; an agent that arrives or is stuck gets a new
// goal. Counters: agents, new goals set during the run, time per agent and fixed step.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>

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

/// A free point of the planning grid (a cell centre), drawn from rng.
Vec2 randomFreePoint(const NavAsset& asset, std::mt19937_64& rng) {
  const Grid& planning = asset.planningGrid();
  std::uniform_int_distribution<int> x(0, planning.width() - 1), y(0, planning.height() - 1);
  for (;;) {
    const int cx = x(rng), cy = y(rng);
    if (!planning.blocked(cx, cy)) return planning.cellCenter(cx, cy);
  }
}

/// N agents at seeded free places, each with a reachable goal elsewhere.
std::unique_ptr<NavWorld> crowd(int agents) {
  std::shared_ptr<const NavAsset> asset = den520d();
  if (!asset) return nullptr;
  Result<NavWorld> made = NavWorld::create(asset);
  if (!made) return nullptr;
  auto world = std::make_unique<NavWorld>(std::move(*made));
  std::mt19937_64 rng(2026);
  while (static_cast<int>(world->agentCount()) < agents) {
    AgentDef def;
    const Vec2 start = randomFreePoint(*asset, rng);
    def.pose = {start.x, start.y, 0.0};
    Result<AgentId> agent = world->addAgent(def);
    if (!agent) continue;  // overlaps another agent: draw again
    Result<GoalPlan> plan = world->setGoal(*agent, randomFreePoint(*asset, rng));
    if (!plan || plan->status != AgentStatus::Moving) (void)world->removeAgent(*agent);
  }
  return world;
}

void BM_NavWorldCrowdFixedStep(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  std::unique_ptr<NavWorld> world = crowd(agents);
  if (!world) {
    state.SkipWithError("den520d is not available (../shared/maps or tests/data)");
    return;
  }
  const double fixed = world->def().fixedStepSeconds;
  std::mt19937_64 rng(7);
  std::size_t newGoals = 0;
  // The crowd never runs out of work: an agent that arrives or is stuck gets a new goal
  // (a game's work too; setGoal plans at once).
  const auto step = [&] {
    Result<NavStepInfo> info = world->step(fixed);
    benchmark::DoNotOptimize(info);
    for (const NavEvent& event : world->events())
      if (event.kind == NavEventKind::GoalReached || event.kind == NavEventKind::Stuck) {
        (void)world->setGoal(event.agent, randomFreePoint(world->asset(), rng));
        ++newGoals;
      }
  };
  for (int i = 0; i < 10; ++i) step();  // past the first decisions
  for (auto _ : state) step();
  state.counters["agents"] = static_cast<double>(world->agentCount());
  state.counters["new_goals"] = static_cast<double>(newGoals);
  state.counters["ns_per_agent"] = benchmark::Counter(
      static_cast<double>(agents), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NavWorldCrowdFixedStep)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
