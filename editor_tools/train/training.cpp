#include "train/training.h"

#include <chrono>

#include "import/import_map.h"

namespace sgrl::tools {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string TrainingMapChoice::describe() const {
  switch (kind) {
    case TrainingMapKind::Office: return "office";
    case TrainingMapKind::Random: return "random";
    case TrainingMapKind::File: break;
  }
  return path;
}

TrainingMapChoice trainingMapChoice(const std::string& name, const std::string& officePath) {
  TrainingMapChoice choice;
  if (name == "office") {
    choice.kind = TrainingMapKind::Office;
    choice.path = officePath;
  } else if (name == "random") {
    choice.kind = TrainingMapKind::Random;
  } else {
    choice.kind = TrainingMapKind::File;
    choice.path = name;
  }
  return choice;
}

Result<Grid> makeTrainingMap(const TrainingMapChoice& choice, std::uint64_t seed) {
  if (choice.kind == TrainingMapKind::Random) return randomObstacleMap(choice.random, deriveSeed(seed, 1));
  Result<ImportedMap> imported = importMap(choice.path, choice.import);
  if (!imported) return Error{imported.message()};
  return std::move(imported->grid);
}

Result<std::vector<Grid>> makeTrainingMaps(const TrainingMapChoice& choice, std::uint64_t seed) {
  Result<Grid> first = makeTrainingMap(choice, seed);
  if (!first) return Error{first.message()};
  std::vector<Grid> maps{std::move(*first)};
  if (choice.kind != TrainingMapKind::Random) return maps;
  if (choice.randomMapCount < 1) return Error{"random maps per training must be >= 1"};
  for (int i = 1; i < choice.randomMapCount; ++i) {
    Result<Grid> map = randomObstacleMap(choice.random, deriveSeed(seed, 100 + static_cast<std::uint64_t>(i)));
    if (!map) return Error{map.message()};
    maps.push_back(std::move(*map));
  }
  return maps;
}

std::string oaRewardDescription(const OaSettings& oa) {
  std::string name = oaRewardKindName(oa.reward);
  if (oa.actionChangePenalty) name += "+penalty";
  return name;
}

Result<TrainingOutcome> trainPolicy(std::span<const Grid> maps, const std::string& mapDescription,
                                    const TrainingSettings& settings, std::uint64_t seed,
                                    const TrainingProgress& progress) {
  if (!(settings.ridgePerSample >= 0.0) || (settings.ridge && !(*settings.ridge >= 0.0)))
    return Error{"training: lambda must be >= 0"};
  const bool oa = settings.mdp == MdpKind::ObstacleAvoiding;
  const SamplingSettings& sampling = settings.sampling;
  const BasisSpec spec = oa ? oaBasisSpec(sampling.sensors, sampling.oa) : saBasisSpec(sampling.sa);
  Result<Basis> basis = Basis::create(spec);
  if (!basis) return Error{basis.message()};

  TrainingOutcome outcome;
  const auto samplingStart = std::chrono::steady_clock::now();
  const std::uint64_t samplerSeed = deriveSeed(seed, 2);
  std::optional<Result<SampleSet>> set;
  if (oa) {
    Result<OaSamples> samples = sampleOa(maps, settings.sampling, samplerSeed, progress.sampling);
    if (!samples) return Error{samples.message()};
    outcome.sampling = samples->stats;
    outcome.samplingSeconds = secondsSince(samplingStart);
    set.emplace(toSampleSet(*basis, samples->transitions));
  } else {
    Result<SaSamples> samples = sampleSa(maps, settings.sampling, samplerSeed, progress.sampling);
    if (!samples) return Error{samples.message()};
    outcome.sampling = samples->stats;
    outcome.samplingSeconds = secondsSince(samplingStart);
    set.emplace(toSampleSet(*basis, samples->transitions));
  }
  if (!*set) return Error{set->message()};
  const SampleSet& sampleSet = set->value();

  const auto lspiStart = std::chrono::steady_clock::now();
  LspiSettings lspi;
  lspi.gamma = settings.gamma;
  lspi.epsilon = settings.epsilon;
  lspi.maxIterations = settings.maxIterations;
  lspi.ridge = settings.lambda(sampleSet.size());
  lspi.initialPolicy = settings.initialPolicy;
  lspi.initialPolicySeed = deriveSeed(seed, 3);
  lspi.onIteration = progress.iteration;
  Result<LspiResult> solved = runLspi(sampleSet, lspi);
  if (!solved) return Error{solved.message()};
  outcome.lspiSeconds = secondsSince(lspiStart);
  outcome.lspi = std::move(*solved);

  Result<Policy> policy = Policy::create(settings.mdp, spec, kActionCount, outcome.lspi.weights);
  if (!policy) return Error{policy.message()};
  outcome.policy = std::move(*policy);

  TrainingInfo& info = outcome.info;
  info.seed = seed;
  info.samples = sampleSet.size();
  info.iterations = outcome.lspi.iterations;
  info.maxIterations = settings.maxIterations;
  info.converged = outcome.lspi.converged;
  info.finalWeightChange = outcome.lspi.finalWeightChange;
  info.lambda = lspi.ridge;
  info.gamma = settings.gamma;
  info.epsilon = settings.epsilon;
  info.reward = oa ? oaRewardDescription(settings.sampling.oa) : "sa";
  info.map = mapDescription;
  info.details["variant"] = settings.variant;
  info.details["initial_policy"] = initialPolicyName(settings.initialPolicy);
  info.details["maps"] = maps.size();
  info.details["decisions_per_action"] = settings.sampling.decisionsPerAction;
  info.details["episodes"] = outcome.sampling.episodes;
  info.details["collisions"] = outcome.sampling.collisions;
  info.details["left_map"] = outcome.sampling.leftMap;
  if (oa) {
    info.details["penalty"] = settings.sampling.oa.actionChangePenalty ? settings.sampling.oa.penalty : 0.0;
    info.details["previous_action_features"] = settings.sampling.oa.previousActionFeatures;
  } else {
    info.details["subgoals_reached"] = outcome.sampling.subgoalsReached;
  }
  return outcome;
}

}  // namespace sgrl::tools
