#pragma once
// Least-Squares Policy Iteration (paper Algorithm 2; Lagoudakis and Parr 2003;
// docs/conventions.md section 8) on a fixed SampleSet (lstdq.h).
//
//   w <- initialWeights (zeros by default: every action ties)
//   repeat (iteration = one LSTDQ solve, at most maxIterations):
//     pi(s') = argmax_a phi_s' . w_a   (ties -> lowest action index)
//              in the first iteration from zero weights, initialPolicy decides:
//              FirstAction: action 0 everywhere (the tie rule; Lagoudakis and
//              Parr's reference code), UniformRandom: a seeded uniform draw per
//              sample (the policy that collected the samples, when they were drawn
//              at random)
//     w' = LSTDQ(samples, pi)          (A + lambda I) w' = b
//     change = ||w' - w||_2;  w <- w'
//   until change < epsilon
//
// The result carries the weights of the LAST solve, the iteration count, the final
// weight change and whether it converged (change < epsilon) or hit maxIterations.
// Defaults: gamma 0.9, epsilon 1e-4, 20 iterations. The ridge has no universal
// default: navigation uses navigationRidge(N) = 1.7e-3 x N, the chain walk <= 1e-6
// (conventions 8.3 explains why).
//
// Cost: one O(N k^2) pass over the samples at the start, then per iteration O(N k K)
// for the greedy actions plus O(changed k^2) for the regrouped samples and one dense
// solve of size K*k. Single-threaded and deterministic.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lstdq.h"
#include "sgrl/result.h"

namespace sgrl::tools {

/// Navigation ridge (conventions 8.3): 1.7e-3 x sampleCount (about 100 for 60,000 samples).
inline double navigationRidge(std::size_t sampleCount) { return 1.7e-3 * static_cast<double>(sampleCount); }

/// The policy the first iteration evaluates when LSPI starts from zero weights (the
/// paper's Algorithm 2 takes pi_0 as an input and does not say which).
enum class InitialPolicy {
  FirstAction,    ///< action 0 for every next state (the tie rule at w = 0)
  UniformRandom,  ///< a uniform random action per sample, drawn from initialPolicySeed
};
const char* initialPolicyName(InitialPolicy policy);  ///< "first" or "random"
/// Inverse of initialPolicyName; an unknown name fails with a message listing the accepted ones.
Result<InitialPolicy> parseInitialPolicy(const std::string& name);

struct LspiSettings {
  double gamma = 0.9;                  ///< discount factor, in [0, 1)
  double ridge = 0.0;                  ///< lambda >= 0; see navigationRidge()
  double epsilon = 1e-4;               ///< stop when ||w - w'||_2 < epsilon; > 0
  int maxIterations = 20;              ///< >= 1
  std::vector<double> initialWeights;  ///< empty: zeros; else K*k weights (block layout)
  /// Used only when initialWeights is empty (with initial weights, their greedy policy
  /// is the first one).
  InitialPolicy initialPolicy = InitialPolicy::FirstAction;
  std::uint64_t initialPolicySeed = 0;  ///< UniformRandom: seed of its std::mt19937_64
  /// Called after every LSTDQ solve with the 1-based iteration and its weight change
  /// (for live progress on a terminal); may be empty.
  std::function<void(int iteration, double weightChange)> onIteration;
};

struct LspiIteration {
  double weightChange = 0.0;      ///< ||w' - w||_2 of this iteration
  std::size_t policyChanges = 0;  ///< samples whose greedy next action differs from the previous iteration
  std::size_t productRows = 0;    ///< samples multiplied in this iteration's group products
};

struct LspiResult {
  std::vector<double> weights;     ///< K*k, block layout (sgrl/basis.h)
  int iterations = 0;              ///< LSTDQ solves performed
  double finalWeightChange = 0.0;  ///< change of the last iteration
  bool converged = false;          ///< finalWeightChange < epsilon
  std::vector<LspiIteration> history;
};

/// Runs LSPI. Errors: invalid settings, an empty sample set, or a singular LSTDQ matrix
/// (the message names the iteration and the fix).
Result<LspiResult> runLspi(const SampleSet& samples, const LspiSettings& settings);

}  // namespace sgrl::tools
