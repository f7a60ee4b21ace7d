#include "train/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

namespace sgrl::tools {

Result<Policy> trainDefaultSaPolicy(std::uint64_t seed) {
  TrainingSettings settings;
  settings.mdp = MdpKind::SubgoalApproaching;
  const TrainingMapChoice choice;  // random
  Result<Grid> map = makeTrainingMap(choice, seed);
  if (!map) return Error{map.message()};
  Result<TrainingOutcome> outcome = trainPolicy(*map, choice.describe(), settings, seed);
  if (!outcome) return Error{"SA policy: " + outcome.message()};
  return std::move(outcome->policy);
}

Result<StudyResult> runStudy(const Course& course, const StudySettings& settings, const Policy* sa,
                             const StudyProgress& progress) {
  if (settings.trainings < 1) return Error{"study: trainings must be >= 1"};
  if (settings.jobs < 1) return Error{"study: jobs must be >= 1"};
  if (settings.oaTraining.mdp != MdpKind::ObstacleAvoiding) return Error{"study: the trained MDP must be OA"};
  const auto start = std::chrono::steady_clock::now();

  std::optional<Policy> ownSa;
  if (sa == nullptr) {
    Result<Policy> trained = trainDefaultSaPolicy(settings.saSeed);
    if (!trained) return Error{trained.message()};
    ownSa = std::move(*trained);
    sa = &*ownSa;
  }

  StudyResult result;
  result.trainings = settings.trainings;
  Result<CourseRun> saOnly = course.run(*sa, nullptr);
  if (!saOnly) return Error{saOnly.message()};
  result.saOnly = std::move(*saOnly);
  result.saOnlySuccess = result.saOnly.success;

  const auto n = static_cast<std::size_t>(settings.trainings);
  result.details.resize(n);
  std::vector<std::string> errors(n);
  std::atomic<std::size_t> next{0};
  std::mutex progressMutex;
  int done = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      const auto trainingStart = std::chrono::steady_clock::now();
      StudyTraining& out = result.details[i];
      out.seed = i;
      Result<std::vector<Grid>> map = makeTrainingMaps(settings.oaMap, i);
      if (!map) {
        errors[i] = map.message();
        continue;
      }
      Result<TrainingOutcome> trained = trainPolicy(*map, settings.oaMap.describe(), settings.oaTraining, i);
      if (!trained) {
        errors[i] = trained.message();
        continue;
      }
      out.iterations = trained->lspi.iterations;
      out.converged = trained->lspi.converged;
      out.finalWeightChange = trained->lspi.finalWeightChange;
      out.trainingSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - trainingStart).count();
      Result<CourseRun> run = course.run(*sa, &trained->policy);
      if (!run) {
        errors[i] = run.message();
        continue;
      }
      out.run = std::move(*run);
      if (progress) {
        const std::lock_guard lock(progressMutex);
        progress(++done, settings.trainings);
      }
    }
  };
  const int threads = std::min<int>(settings.jobs, settings.trainings);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  for (std::size_t i = 0; i < n; ++i)
    if (!errors[i].empty()) return Error{"study training seed " + std::to_string(i) + ": " + errors[i]};

  std::size_t successes = 0, lowSwitching = 0;
  double iterations = 0.0;
  for (const StudyTraining& t : result.details) {
    successes += t.run.success ? 1 : 0;
    lowSwitching += t.run.success && t.run.switchingFrequency() < settings.lowSwitchingThreshold ? 1 : 0;
    iterations += t.iterations;
  }
  result.successRatio = static_cast<double>(successes) / static_cast<double>(n);
  result.lowSwitchingRatio = static_cast<double>(lowSwitching) / static_cast<double>(n);
  result.meanIterations = iterations / static_cast<double>(n);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sgrl::tools
