#include "train/training_options.h"

#include <cmath>

#include "train/office_map.h"

namespace sgrl::tools {

Result<ResolvedTraining> resolveTrainingOptions(const TrainingOptions& options) {
  ResolvedTraining out;
  TrainingSettings& s = out.settings;
  const Result<MdpKind> mdp = parseMdpKind(options.mdp);
  if (!mdp) return Error{"--mdp '" + options.mdp + "' is not valid: " + mdp.message()};
  s.mdp = *mdp;
  const Result<OaRewardKind> parsedReward = parseOaRewardKind(options.reward);
  if (!parsedReward) return Error{"--reward '" + options.reward + "' is not valid: " + parsedReward.message()};
  const OaRewardKind reward = *parsedReward;
  if (options.variant == "default") {
    s.sampling.oa = OaSettings::defaults(reward);
  } else if (options.variant == "paper") {
    s.sampling.oa = OaSettings::paper(reward);
  } else {
    return Error{"--variant '" + options.variant + "' is not valid; expected default or paper"};
  }
  s.variant = options.variant;
  s.sampling.oa.actionChangePenalty = options.penalty;
  if (options.penaltySize) {
    if (!(*options.penaltySize >= 0.0) || !std::isfinite(*options.penaltySize))
      return Error{"--penalty-size must be a finite number >= 0"};
    s.sampling.oa.penalty = *options.penaltySize;
  }
  if (options.samples < 1 || options.samples > 10000000)
    return Error{"--samples " + std::to_string(options.samples) + " is not valid; expected 1 to 10000000"};
  s.sampling.sampleCount = options.samples;
  if (options.decisionsPerAction < 1 || options.decisionsPerAction > 1000)
    return Error{"--decisions-per-action must be 1 to 1000"};
  s.sampling.decisionsPerAction = options.decisionsPerAction;
  if (options.lambda) {
    if (!(*options.lambda >= 0.0) || !std::isfinite(*options.lambda))
      return Error{"--lambda must be a finite number >= 0"};
    s.ridge = options.lambda;
  }
  if (!(options.gamma >= 0.0 && options.gamma < 1.0)) return Error{"--gamma must be in [0, 1)"};
  s.gamma = options.gamma;
  if (!(options.epsilon > 0.0) || !std::isfinite(options.epsilon)) return Error{"--epsilon must be > 0"};
  s.epsilon = options.epsilon;
  if (options.maxIterations < 1 || options.maxIterations > 1000) return Error{"--max-iterations must be 1 to 1000"};
  s.maxIterations = options.maxIterations;
  const Result<InitialPolicy> initialPolicy = parseInitialPolicy(options.initialPolicy);
  if (!initialPolicy)
    return Error{"--initial-policy '" + options.initialPolicy + "' is not valid: " + initialPolicy.message()};
  s.initialPolicy = *initialPolicy;
  out.map = trainingMapChoice(options.map, options.office.empty() ? findOfficeMap() : options.office);
  if (options.randomMaps < 1 || options.randomMaps > 10000) return Error{"--random-maps must be 1 to 10000"};
  out.map.randomMapCount = options.randomMaps;
  return out;
}

}  // namespace sgrl::tools
