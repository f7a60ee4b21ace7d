#pragma once
// CLI11 options of TrainingOptions, shared by `sgrl train` and `sgrl study`. Header only:
// include it from editor_tools/cli, which links CLI11.

#include <CLI/CLI.hpp>

#include "train/training_options.h"

namespace sgrl::tools {

inline void addTrainingOptions(CLI::App& sub, TrainingOptions& o, bool withMdp) {
  if (withMdp) sub.add_option("--mdp", o.mdp, "MDP to train: sa or oa")->capture_default_str();
  sub.add_option("--map", o.map, "Training map: office, random (50 x 50, 5 % random cells, seeded) or a map file")
      ->capture_default_str();
  sub.add_option("--reward", o.reward, "OA reward: concise or comparative (paper Table 2)")->capture_default_str();
  sub.add_flag("--penalty", o.penalty, "Add the action-change penalty to the OA reward");
  sub.add_option("--penalty-size", o.penaltySize, "Size of the action-change penalty (default 0.1; paper variant 0.2)");
  sub.add_option(
         "--variant", o.variant,
         "OA state: default (previous-action features, conventions 7.5) or paper (6 readings only, penalty 0.2)")
      ->capture_default_str();
  sub.add_option("--samples", o.samples, "Transitions to collect")->capture_default_str();
  sub.add_option("--lambda", o.lambda, "LSTDQ ridge (default 1.7e-3 x samples)");
  sub.add_option("--gamma", o.gamma, "Discount factor")->capture_default_str();
  sub.add_option("--epsilon", o.epsilon, "LSPI stops when the weight change is below this")->capture_default_str();
  sub.add_option("--max-iterations", o.maxIterations, "LSPI iteration limit")->capture_default_str();
  sub.add_option("--initial-policy", o.initialPolicy,
                 "Policy LSPI evaluates first: first (action 0 everywhere, as the reference LSPI code) or random "
                 "(a seeded uniform action per sample, like the sampling policy)")
      ->capture_default_str();
  sub.add_option("--decisions-per-action", o.decisionsPerAction, "Decisions a random sampling action is held")
      ->capture_default_str();
  sub.add_option("--random-maps", o.randomMaps,
                 "With --map random: random maps per training, episodes cycle through them")
      ->capture_default_str();
  sub.add_option("--office", o.office, "The office map file (default: the bundled samples/office/office.tmj)");
}

}  // namespace sgrl::tools
