// LSPI cost on OA-sized problems (conventions 8: 60,000 samples, 86 x 3 = 258 features, up
// to 20 iterations) and the cost of one greedy policy decision.
//
// The samples are synthetic but OA-shaped: six readings in (0, 5], an action-dependent
// drift of the readings, collisions (terminal) when a reading drops below the robot
// radius, concise reward plus action-change penalty. Timing is what matters here; the
// learned policy is not evaluated.
//
//   build-<name>/bin/bench_lspi --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <optional>
#include <random>

#include "sgrl/mdp.h"
#include "sgrl/policy.h"
#include "sgrl/sensors.h"
#include "train/lspi.h"

namespace {

using sgrl::tools::SampleSet;

SampleSet syntheticOaSamples(const sgrl::OaSettings& oa, std::size_t count, std::uint64_t seed) {
  const sgrl::Result<sgrl::Basis> basis = sgrl::Basis::create(sgrl::oaBasisSpec(sgrl::SensorSettings{}, oa));
  std::mt19937_64 rng(seed);
  const double maxRange = sgrl::SensorSettings{}.range;
  std::uniform_real_distribution<double> reading(0.35, maxRange);
  std::uniform_int_distribution<int> actionDist(0, 2);
  std::normal_distribution<double> noise(0.0, 0.05);
  SampleSet samples(basis->stateFeatureCount(), sgrl::kActionCount);
  samples.reserve(count);
  std::array<double, 6> s{};
  std::generate(s.begin(), s.end(), [&] { return reading(rng); });
  std::optional<sgrl::Action> previous;
  sgrl::Action action = sgrl::actionFromIndex(actionDist(rng));
  for (std::size_t i = 0; i < count; ++i) {
    if (i % 2 == 0) action = sgrl::actionFromIndex(actionDist(rng));  // a new random action every two decisions
    std::array<double, 6> next = s;
    for (std::size_t j = 0; j < 6; ++j) {
      // Forward closes in on the front sensors; turning rotates the view towards one side.
      const double front = (j == 2 || j == 3) ? -0.25 : -0.1;
      const double turn = action == sgrl::Action::Left    ? (j < 3 ? -0.15 : 0.15)
                          : action == sgrl::Action::Right ? (j < 3 ? 0.15 : -0.15)
                                                          : 0.0;
      next[j] = std::clamp(s[j] + front + turn + noise(rng), 0.05, maxRange);
    }
    const bool collided = *std::min_element(next.begin(), next.end()) < 0.3;
    const double r = sgrl::oaReward(next, collided, action, previous, oa);
    const sgrl::Status added =
        samples.addRaw(*basis, s, previous, sgrl::actionIndex(action), r, next, action, collided);
    benchmark::DoNotOptimize(added.ok());
    previous = action;
    s = next;
    if (collided) {
      std::generate(s.begin(), s.end(), [&] { return reading(rng); });
      previous = std::nullopt;
    }
  }
  return samples;
}

void runLspiBenchmark(benchmark::State& state, const sgrl::OaSettings& oa, double epsilon) {
  const SampleSet samples = syntheticOaSamples(oa, static_cast<std::size_t>(state.range(0)), 42);
  sgrl::tools::LspiSettings settings;
  settings.ridge = sgrl::tools::navigationRidge(samples.size());
  settings.epsilon = epsilon;
  int iterations = 0;
  double rows = 0;
  for (auto _ : state) {
    const auto result = sgrl::tools::runLspi(samples, settings);
    if (!result.ok()) {
      state.SkipWithError(result.message().c_str());
      return;
    }
    iterations = result->iterations;
    rows = 0;
    for (const auto& it : result->history) rows += static_cast<double>(it.productRows);
    benchmark::DoNotOptimize(result->weights.data());
  }
  state.counters["lspi_iterations"] = iterations;
  state.counters["features"] = static_cast<double>(samples.stateFeatureCount() * 3);
  state.counters["regrouped_rows"] = rows;
}

void BM_LspiOaDefault(benchmark::State& state) { runLspiBenchmark(state, sgrl::OaSettings::defaults(), 1e-4); }
// Forces all 20 iterations (epsilon ~ 0): the upper bound of one training.
void BM_LspiOaDefault20Iterations(benchmark::State& state) {
  runLspiBenchmark(state, sgrl::OaSettings::defaults(), 1e-300);
}
void BM_LspiOaPaper(benchmark::State& state) { runLspiBenchmark(state, sgrl::OaSettings::paper(), 1e-4); }

void BM_LstdqSetup(benchmark::State& state) {
  const SampleSet samples =
      syntheticOaSamples(sgrl::OaSettings::defaults(), static_cast<std::size_t>(state.range(0)), 42);
  for (auto _ : state) {
    sgrl::tools::LstdqSolver solver(samples, {0.9, 100.0});
    benchmark::DoNotOptimize(solver.vectorB().data());
  }
}

// Worst case per iteration: every solve follows an unrelated random policy, so most
// samples change group (an LSPI run costs at most setup + iterations x this).
void BM_LstdqSolveUnrelatedPolicies(benchmark::State& state) {
  const SampleSet samples =
      syntheticOaSamples(sgrl::OaSettings::defaults(), static_cast<std::size_t>(state.range(0)), 42);
  sgrl::tools::LstdqSolver solver(samples, {0.9, 100.0});
  std::mt19937_64 rng(3);
  std::normal_distribution<double> weight(0.0, 1.0);
  std::vector<double> w(samples.stateFeatureCount() * 3);
  double rows = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (double& x : w) x = weight(rng);
    state.ResumeTiming();
    const std::vector<int> next = sgrl::tools::greedyNextActions(samples, w);
    const auto solved = solver.solve(next);
    benchmark::DoNotOptimize(solved.ok());
    rows = static_cast<double>(solver.lastProductRows());
  }
  state.counters["regrouped_rows"] = rows;
}

sgrl::Policy randomPolicy(sgrl::MdpKind mdp, const sgrl::BasisSpec& spec) {
  const sgrl::Result<sgrl::Basis> basis = sgrl::Basis::create(spec);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> weight(0.0, 1.0);
  std::vector<double> w(basis->stateFeatureCount() * 3);
  for (double& x : w) x = weight(rng);
  return sgrl::Policy::create(mdp, spec, 3, w).value();
}

void BM_PolicyGreedyOa(benchmark::State& state) {
  const sgrl::Policy policy = randomPolicy(sgrl::MdpKind::ObstacleAvoiding, sgrl::oaBasisSpec(sgrl::SensorSettings{}));
  std::array<double, 6> readings{1.2, 3.4, 5.0, 0.8, 2.2, 4.1};
  std::optional<sgrl::Action> previous = sgrl::Action::Forward;
  for (auto _ : state) {
    readings[0] = readings[0] > 4.9 ? 0.4 : readings[0] + 0.01;  // vary the input
    previous = policy.greedyAction(readings, previous).value();
    benchmark::DoNotOptimize(previous);
  }
}

void BM_PolicyGreedySa(benchmark::State& state) {
  const sgrl::Policy policy = randomPolicy(sgrl::MdpKind::SubgoalApproaching, sgrl::saBasisSpec());
  std::array<double, 2> s{3.0, 0.5};
  for (auto _ : state) {
    s[1] = s[1] > 3.0 ? -3.0 : s[1] + 0.01;
    benchmark::DoNotOptimize(policy.greedyAction(s));
  }
}

}  // namespace

BENCHMARK(BM_LspiOaDefault)->Arg(60000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LspiOaDefault20Iterations)->Arg(60000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LspiOaPaper)->Arg(60000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LstdqSetup)->Arg(60000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LstdqSolveUnrelatedPolicies)->Arg(60000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolicyGreedyOa);
BENCHMARK(BM_PolicyGreedySa);
BENCHMARK_MAIN();
