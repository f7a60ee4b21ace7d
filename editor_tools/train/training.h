#pragma once
// One training: training map -> random-policy samples -> LSPI -> Policy (paper 3.4,
// docs/conventions.md section 8). Used by `sgrl train` and `sgrl study`.
//
// Seeds: one training seed drives everything. The random training map and the sampler
// get their own streams derived from it (deriveSeed), so the same seed gives the same
// map, samples, weights and policy file, bit for bit.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "sgrl/grid.h"
#include "sgrl/mdp.h"
#include "sgrl/policy.h"
#include "sgrl/result.h"
#include "train/lspi.h"
#include "train/policy_json.h"
#include "train/random_map.h"
#include "train/sampler.h"

namespace sgrl::tools {

/// Independent 64-bit seed for stream `stream` of training seed `seed` (splitmix64).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

enum class TrainingMapKind { Office, Random, File };

/// Which map samples are collected on.
struct TrainingMapChoice {
  TrainingMapKind kind = TrainingMapKind::Random;
  std::string path;          ///< Office: the office map file; File: the map file
  RandomMapSettings random;  ///< Random: 50 x 50, 5 %
  int randomMapCount = 1;    ///< Random: maps per training (episodes cycle through them), >= 1
  ImportOptions import;      ///< Office / File: how the file is imported (Tiled collision flags)
  /// "office", "random" or the file path (written into policy files).
  std::string describe() const;
};

/// "office" (uses officePath), "random" or a map file path.
TrainingMapChoice trainingMapChoice(const std::string& name, const std::string& officePath);

/// The grid of the choice. Random maps are drawn from deriveSeed(seed, 1); files are
/// imported with importMap (errors name the file).
Result<Grid> makeTrainingMap(const TrainingMapChoice& choice, std::uint64_t seed);
/// All maps of the choice: randomMapCount random maps (the first one is makeTrainingMap's,
/// map i > 0 is drawn from deriveSeed(seed, 100 + i)), else the one map.
Result<std::vector<Grid>> makeTrainingMaps(const TrainingMapChoice& choice, std::uint64_t seed);

struct TrainingSettings {
  MdpKind mdp = MdpKind::ObstacleAvoiding;
  SamplingSettings sampling;        ///< includes the SA and OA MDP settings
  double gamma = 0.9;               ///< in [0, 1)
  double epsilon = 1e-4;            ///< > 0
  int maxIterations = 20;           ///< >= 1
  double ridgePerSample = 1.7e-3;   ///< lambda = this x N (conventions 8.3) unless ridge is set
  std::optional<double> ridge;      ///< absolute lambda, >= 0
  std::string variant = "default";  ///< "default" or "paper" (policy file only)
  /// pi_0 of LSPI; UniformRandom draws from deriveSeed(seed, 3)
  InitialPolicy initialPolicy = InitialPolicy::FirstAction;
  double lambda(std::size_t samples) const { return ridge ? *ridge : ridgePerSample * static_cast<double>(samples); }
};

struct TrainingProgress {
  SamplingProgress sampling;                                          ///< (done, total)
  std::function<void(int iteration, double weightChange)> iteration;  ///< live, after each LSPI iteration
};

struct TrainingOutcome {
  Policy policy;
  LspiResult lspi;
  SamplingStats sampling;
  TrainingInfo info;             ///< the policy file's "training" object
  double samplingSeconds = 0.0;  ///< wall time of sample collection
  double lspiSeconds = 0.0;      ///< wall time of feature evaluation + LSPI
};

/// Reward name of an OA setting: "concise", "comparative", "+penalty" appended.
std::string oaRewardDescription(const OaSettings& oa);

/// Collects settings.sampling.sampleCount samples on map with deriveSeed(seed, 2) and
/// runs LSPI. mapDescription goes into the policy file.
Result<TrainingOutcome> trainPolicy(std::span<const Grid> maps, const std::string& mapDescription,
                                    const TrainingSettings& settings, std::uint64_t seed,
                                    const TrainingProgress& progress = {});
inline Result<TrainingOutcome> trainPolicy(const Grid& map, const std::string& mapDescription,
                                           const TrainingSettings& settings, std::uint64_t seed,
                                           const TrainingProgress& progress = {}) {
  return trainPolicy(std::span<const Grid>(&map, 1), mapDescription, settings, seed, progress);
}

}  // namespace sgrl::tools
