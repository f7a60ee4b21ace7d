// Cost of one OA training (target of docs/training-study.md: sampling + LSPI of 60,000
// samples within 2 s on the 2-core machine) and of one course run. Timings are reported,
// never asserted.
#include <benchmark/benchmark.h>

#include "import/import_map.h"
#include "test_paths.h"
#include "train/course.h"
#include "train/study.h"
#include "train/training.h"

namespace {

using namespace sgrl;
using namespace sgrl::tools;

Grid randomMap() { return *randomObstacleMap({50, 50, 0.05}, deriveSeed(0, 1)); }

void BM_OaSampling(benchmark::State& state) {
  const Grid map = randomMap();
  SamplingSettings settings;
  settings.sampleCount = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    Result<OaSamples> samples = sampleOa(map, settings, 1);
    benchmark::DoNotOptimize(samples.ok());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_OaSampling)->Arg(60000)->Unit(benchmark::kMillisecond);

void BM_OaTraining(benchmark::State& state) {
  const Grid map = randomMap();
  TrainingSettings settings;
  settings.sampling.sampleCount = static_cast<std::size_t>(state.range(0));
  settings.sampling.oa = OaSettings::defaults(OaRewardKind::Concise);
  int iterations = 0;
  double samplingSeconds = 0.0, lspiSeconds = 0.0;
  for (auto _ : state) {
    Result<TrainingOutcome> outcome = trainPolicy(map, "random", settings, 0);
    iterations = outcome->lspi.iterations;
    samplingSeconds = outcome->samplingSeconds;
    lspiSeconds = outcome->lspiSeconds;
  }
  state.counters["lspi_iterations"] = iterations;
  state.counters["sampling_s"] = samplingSeconds;
  state.counters["lspi_s"] = lspiSeconds;
}
BENCHMARK(BM_OaTraining)->Arg(60000)->Unit(benchmark::kMillisecond);

void BM_SaTraining(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(trainDefaultSaPolicy(0).ok());
}
BENCHMARK(BM_SaTraining)->Unit(benchmark::kMillisecond);

void BM_CourseRun(benchmark::State& state) {
  Result<ImportedMap> office = importMap(test::sourcePath("samples/office/office.tmj"));
  if (!office) {
    state.SkipWithError(office.message().c_str());
    return;
  }
  const Result<Course> course = Course::build(office->grid);
  const Result<Policy> sa = trainDefaultSaPolicy(0);
  TrainingSettings settings;
  const Result<TrainingOutcome> oa = trainPolicy(randomMap(), "random", settings, 0);
  std::size_t decisions = 0;
  for (auto _ : state) {
    const CourseRun run = course->run(*sa, &oa->policy).value();
    decisions = run.decisions;
  }
  state.counters["decisions"] = static_cast<double>(decisions);
}
BENCHMARK(BM_CourseRun)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
