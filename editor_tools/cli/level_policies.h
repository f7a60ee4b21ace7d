#pragma once
// `sgrl bake --train-policies` (issue 16): OA policies trained on the level's own map at
// the agent's size, each evaluated on seeded routes of that level with boxes dropped on
// the plans (where OA acts), and the best one kept. The policy the bake would otherwise
// use (the bundled one, or --policies) is candidate 0, so by this measure training never
// makes a level worse. SA is not trained: its state (distance and angle to the subgoal)
// does not see the level.
//
// Score, best first: more routes arrived, then fewer blocked moves, then lower mean
// action-switching frequency, then the lower candidate number. Deterministic: trainings
// use seeds 1..seeds, routes and boxes seed 1, so the same inputs give the same asset.
#include <cstddef>
#include <string>
#include <vector>

#include "bake/bake.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"
#include "train/terminal_progress.h"

namespace sgrl::cli {

struct LevelTrainingSettings {
  int seeds = 4;                ///< policies trained (seeds 1..seeds), 1 to 64
  std::size_t samples = 20000;  ///< samples per training, 100 to 10,000,000
  int routes = 10;              ///< evaluation routes per candidate, 1 to 1000
  int obstacles = 2;            ///< boxes (one agent diameter square) dropped on each route's plan, 0 to 20
  bool tightAgent = true;       ///< drive the routes with tightSpacesAgentDef(); false: the paper's AgentDef{}
  /// Ok, or an error naming the --flag, its value and the limits.
  Status validate() const;
};

struct PolicyCandidate {
  std::string source;  ///< "bake" (the policy the bake used) or "level seed K"
  std::size_t arrived = 0;
  std::size_t blockedMoves = 0;
  double meanSwitching = 0.0;  ///< over all routes
};

struct LevelPolicyChoice {
  NavPolicy oa;  ///< the chosen policy
  std::vector<PolicyCandidate> candidates;
  std::size_t chosen = 0;  ///< index into candidates
  /// The provenance entry "policy_training" (JSON text): settings, every candidate's
  /// score, the chosen one.
  std::string record;
};

/// Trains and evaluates the candidates for the level `baked` (made by bakeLevel(bake)).
/// Progress on the terminal line. Errors name the stage and the fix.
Result<LevelPolicyChoice> chooseLevelPolicy(const tools::BakeOptions& bake, const NavAsset& baked,
                                            const LevelTrainingSettings& settings, tools::TerminalProgress& progress);

}  // namespace sgrl::cli
