#include "lspi.h"

#include <cmath>
#include <random>
#include <string>

namespace sgrl::tools {

const char* initialPolicyName(InitialPolicy policy) {
  return policy == InitialPolicy::UniformRandom ? "random" : "first";
}

Result<InitialPolicy> parseInitialPolicy(const std::string& name) {
  for (InitialPolicy policy : {InitialPolicy::FirstAction, InitialPolicy::UniformRandom})
    if (name == initialPolicyName(policy)) return policy;
  return Error{"unknown initial policy \"" + name + "\"; expected \"" + initialPolicyName(InitialPolicy::FirstAction) +
               "\" or \"" + initialPolicyName(InitialPolicy::UniformRandom) + "\""};
}

namespace {

/// One uniform random action per sample: the random first policy.
std::vector<int> uniformRandomActions(const SampleSet& samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> draw(0, samples.actionCount() - 1);
  std::vector<int> actions(samples.size());
  for (int& action : actions) action = draw(rng);
  return actions;
}

}  // namespace

Result<LspiResult> runLspi(const SampleSet& samples, const LspiSettings& settings) {
  if (!(settings.gamma >= 0.0 && settings.gamma < 1.0)) return Error{"LSPI gamma must be in [0, 1)"};
  if (!(settings.ridge >= 0.0) || !std::isfinite(settings.ridge))
    return Error{"LSPI ridge lambda must be finite and >= 0"};
  if (!(settings.epsilon > 0.0)) return Error{"LSPI epsilon must be > 0"};
  if (settings.maxIterations < 1) return Error{"LSPI max_iterations must be >= 1"};
  if (samples.size() == 0) return Error{"LSPI needs at least one sample"};
  const std::size_t n = samples.stateFeatureCount() * static_cast<std::size_t>(samples.actionCount());
  if (!settings.initialWeights.empty() && settings.initialWeights.size() != n) {
    return Error{"LSPI initial weights need " + std::to_string(n) + " entries, got " +
                 std::to_string(settings.initialWeights.size())};
  }

  LstdqSolver solver(samples, LstdqSettings{settings.gamma, settings.ridge});
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  if (!settings.initialWeights.empty()) {
    w = Eigen::Map<const Eigen::VectorXd>(settings.initialWeights.data(), static_cast<Eigen::Index>(n));
  }
  LspiResult result;
  std::vector<int> previousNext;
  for (int iteration = 1; iteration <= settings.maxIterations; ++iteration) {
    const bool randomFirst =
        iteration == 1 && settings.initialWeights.empty() && settings.initialPolicy == InitialPolicy::UniformRandom;
    const std::vector<int> next = randomFirst ? uniformRandomActions(samples, settings.initialPolicySeed)
                                              : greedyNextActions(samples, std::span<const double>(w.data(), n));
    LspiIteration info;
    if (previousNext.empty()) {
      info.policyChanges = samples.size();
    } else {
      for (std::size_t i = 0; i < next.size(); ++i) info.policyChanges += next[i] != previousNext[i] ? 1 : 0;
    }
    Result<Eigen::VectorXd> solved = solver.solve(next);
    if (!solved) return Error{"LSPI iteration " + std::to_string(iteration) + ": " + solved.message()};
    info.weightChange = (solved.value() - w).norm();
    info.productRows = solver.lastProductRows();
    w = std::move(solved.value());
    result.history.push_back(info);
    result.iterations = iteration;
    result.finalWeightChange = info.weightChange;
    previousNext = next;
    if (settings.onIteration) settings.onIteration(iteration, info.weightChange);
    if (info.weightChange < settings.epsilon) {
      result.converged = true;
      break;
    }
  }
  result.weights.assign(w.data(), w.data() + w.size());
  return result;
}

}  // namespace sgrl::tools
