#pragma once
// The training options `sgrl train` and `sgrl study` share, as plain values, and their
// validation into TrainingSettings (every error names the option and the fix).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "sgrl/result.h"
#include "train/training.h"

namespace sgrl::tools {

struct TrainingOptions {
  std::string mdp = "oa";             ///< "sa" | "oa"
  std::string map = "random";         ///< "office" | "random" | a map file
  std::string reward = "concise";     ///< "concise" | "comparative" (OA)
  bool penalty = false;               ///< add the action-change penalty (OA)
  std::optional<double> penaltySize;  ///< default: 0.1 (variant default) / 0.2 (paper)
  std::string variant = "default";    ///< "default" (previous-action features) | "paper"
  std::size_t samples = 60000;
  std::optional<double> lambda;  ///< default 1.7e-3 x samples
  double gamma = 0.9;
  double epsilon = 1e-4;
  int maxIterations = 20;
  int decisionsPerAction = 2;
  int randomMaps = 1;                   ///< random maps per training
  std::string initialPolicy = "first";  ///< LSPI pi_0: "first" (action 0) | "random" (seeded)
  std::string office;                   ///< office map path; empty = findOfficeMap()
};

struct ResolvedTraining {
  TrainingSettings settings;
  TrainingMapChoice map;
};

/// Checks the values and builds the settings. Errors name the option (e.g. "--reward").
Result<ResolvedTraining> resolveTrainingOptions(const TrainingOptions& options);

}  // namespace sgrl::tools
