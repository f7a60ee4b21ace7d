#pragma once
// Samples and LSTDQ (Lagoudakis and Parr 2003; paper 3.4, eq. 3-5; docs/conventions.md section 8).
//
// A SampleSet stores transitions (s, a, r, s', terminal) as two N x k feature
// matrices (phi_s of s and of s', k state features, basis of sgrl/basis.h), the
// actions, the rewards and the terminal flags. State features are computed ONCE,
// when a sample is added; policy iteration only changes the greedy next actions.
// Features are stored in single precision (half the memory: 60,000 OA samples take
// 41 MB); every product below accumulates in double.
//
// LSTDQ for a policy pi with per-action blocks (K actions, n = K*k unknowns):
//   A = sum_i phi(s_i,a_i) (phi(s_i,a_i) - gamma * phi(s'_i, pi(s'_i)))^T + lambda I
//   b = sum_i phi(s_i,a_i) r_i
// with phi(s', .) = 0 for terminal samples (they do not bootstrap). In blocks:
//   A(a, a)  += Phi_a^T Phi_a                       (policy independent, computed once)
//   A(a, a') -= gamma * Phi_{a,a'}^T Phi'_{a,a'}    (samples with action a whose greedy
//                                                     next action is a')
//   b(a)      = Phi_a^T r_a                          (computed once)
// Per action a, M_a = Phi_a^T Phi'_a (all non-terminal samples) is computed once; each
// solve computes the products of all groups but the largest (directly, or as a
// correction of the previous solve's product when fewer samples changed group than
// the group holds), and gets the largest as M_a minus the others. Products are
// batched matrix products (Eigen GEMM), never per-sample rank-one updates.
//
// Solver: LU with partial pivoting (1.5 ms at n = 258). It is accepted when the result
// is finite, the relative residual ||A w - b|| / ||b|| is below 1e-8 and no pivot is
// below 1e-12 x the largest; otherwise column-pivoting Householder QR (rank threshold
// 1e-12, about 3x slower) decides: a rank-deficient A gives an error naming the rank
// and the fix (sample every action, drop duplicated features, raise the ridge).
//
// Determinism: the same samples and the same sequence of solve() calls give the same
// weights bit for bit (single-threaded Eigen, fixed summation order).

#include <Eigen/Dense>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sgrl/action.h"
#include "sgrl/basis.h"
#include "sgrl/result.h"

namespace sgrl::tools {

class SampleSet {
 public:
  SampleSet() = default;
  /// stateFeatureCount k >= 1, actionCount K >= 1.
  SampleSet(std::size_t stateFeatureCount, int actionCount);

  void reserve(std::size_t sampleCount);
  /// Adds one transition from its state features (each of length k). action in [0, K),
  /// reward finite. nextFeatures is ignored (stored as zeros) when terminal.
  Status add(std::span<const double> stateFeatures, int action, double reward, std::span<const double> nextFeatures,
             bool terminal);
  /// Adds one transition from raw states, evaluating basis (k must equal
  /// basis.stateFeatureCount()). The previous actions feed the basis' previous-action
  /// features (std::nullopt: none); for the OA basis, the previous action of s' is a.
  Status addRaw(const Basis& basis, std::span<const double> state, std::optional<Action> statePreviousAction,
                int action, double reward, std::span<const double> nextState, std::optional<Action> nextPreviousAction,
                bool terminal);

  std::size_t size() const { return actions_.size(); }
  std::size_t stateFeatureCount() const { return k_; }
  int actionCount() const { return actionCount_; }
  std::span<const float> stateFeatures(std::size_t i) const { return {state_.data() + i * k_, k_}; }
  std::span<const float> nextFeatures(std::size_t i) const { return {next_.data() + i * k_, k_}; }
  int action(std::size_t i) const { return actions_[i]; }
  double reward(std::size_t i) const { return rewards_[i]; }
  bool terminal(std::size_t i) const { return terminal_[i] != 0; }
  /// Number of samples per action (an unsampled action leaves A singular without a ridge).
  std::vector<std::size_t> actionCounts() const;

 private:
  std::size_t k_ = 0;
  int actionCount_ = 0;
  std::vector<float> state_;  // N x k, row-major
  std::vector<float> next_;   // N x k, row-major
  std::vector<int> actions_;
  std::vector<double> rewards_;
  std::vector<std::uint8_t> terminal_;
};

struct LstdqSettings {
  double gamma = 0.9;  ///< discount factor, in [0, 1)
  double ridge = 0.0;  ///< lambda added to the diagonal of A, >= 0 (navigation: 1.7e-3 x N)
};

/// Greedy next action of every sample under weights (K*k, block layout), lowest index on
/// ties; -1 for terminal samples (they have no next action).
std::vector<int> greedyNextActions(const SampleSet& samples, std::span<const double> weights);

/// LSTDQ for a fixed sample set. Holds a reference to samples: keep them alive and
/// unchanged while the solver lives. Construction does the policy-independent work.
class LstdqSolver {
 public:
  LstdqSolver(const SampleSet& samples, LstdqSettings settings);

  std::size_t unknowns() const { return n_; }
  /// A for the given next actions (from greedyNextActions), ridge included.
  Eigen::MatrixXd matrixA(std::span<const int> nextActions);
  const Eigen::VectorXd& vectorB() const { return b_; }
  /// Weights w solving A w = b for the policy whose greedy next actions are given.
  Result<Eigen::VectorXd> solve(std::span<const int> nextActions);

  /// Samples multiplied in group products by the last matrixA/solve (for reports, benchmarks).
  std::size_t lastProductRows() const { return lastProductRows_; }

 private:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // out += sum over rows of sign * phi_s^T phi_s' for the given samples (k x k).
  void accumulateCross(std::span<const std::size_t> rows, std::span<const double> signs, Eigen::MatrixXd& out);
  void updateGroups(std::span<const int> nextActions);

  const SampleSet& samples_;
  LstdqSettings settings_;
  std::size_t k_ = 0;
  int actions_ = 0;
  std::size_t n_ = 0;
  std::vector<std::vector<std::size_t>> bootstrapRows_;  // per action: non-terminal samples
  std::vector<Eigen::MatrixXd> diagonal_;                // per action: Phi_a^T Phi_a
  std::vector<Eigen::MatrixXd> crossTotal_;              // per action: M_a
  std::vector<Eigen::MatrixXd> cross_;                   // [a * K + a']: group products
  std::vector<int> groupOf_;                             // per sample: group of the last call
  bool groupsValid_ = false;
  Eigen::VectorXd b_;
  RowMatrix left_, right_;  // gather buffers
  std::size_t lastProductRows_ = 0;
};

}  // namespace sgrl::tools
