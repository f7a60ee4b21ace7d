#include "lstdq.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <string>

namespace sgrl::tools {
namespace {

// Rows gathered per matrix product: large enough for GEMM efficiency, small enough
// that the two double buffers stay a few MB.
constexpr std::size_t kChunkRows = 4096;
// LU results are accepted when finite, with a small relative residual and no pivot
// below kSingularity x the largest; otherwise rank-revealing QR decides.
constexpr double kResidualTolerance = 1e-8;
constexpr double kSingularity = 1e-12;

}  // namespace

// ----------------------------------------------------------------------- SampleSet

SampleSet::SampleSet(std::size_t stateFeatureCount, int actionCount)
    : k_(stateFeatureCount), actionCount_(actionCount) {
  assert(stateFeatureCount >= 1 && actionCount >= 1);
}

void SampleSet::reserve(std::size_t sampleCount) {
  state_.reserve(sampleCount * k_);
  next_.reserve(sampleCount * k_);
  actions_.reserve(sampleCount);
  rewards_.reserve(sampleCount);
  terminal_.reserve(sampleCount);
}

Status SampleSet::add(std::span<const double> stateFeatures, int action, double reward,
                      std::span<const double> nextFeatures, bool terminal) {
  if (k_ == 0) return Error{"sample set has no features: construct it with SampleSet(k, actionCount)"};
  if (stateFeatures.size() != k_ || (!terminal && nextFeatures.size() != k_)) {
    return Error{"sample needs " + std::to_string(k_) + " state features (got " + std::to_string(stateFeatures.size()) +
                 " and " + std::to_string(nextFeatures.size()) + ")"};
  }
  if (action < 0 || action >= actionCount_) {
    return Error{"sample action " + std::to_string(action) + " is outside [0, " + std::to_string(actionCount_) + ")"};
  }
  if (!std::isfinite(reward)) return Error{"sample reward is not finite"};
  for (double v : stateFeatures) state_.push_back(static_cast<float>(v));
  for (std::size_t j = 0; j < k_; ++j) next_.push_back(terminal ? 0.0f : static_cast<float>(nextFeatures[j]));
  actions_.push_back(action);
  rewards_.push_back(reward);
  terminal_.push_back(terminal ? 1 : 0);
  return {};
}

Status SampleSet::addRaw(const Basis& basis, std::span<const double> state, std::optional<Action> statePreviousAction,
                         int action, double reward, std::span<const double> nextState,
                         std::optional<Action> nextPreviousAction, bool terminal) {
  if (basis.stateFeatureCount() != k_) {
    return Error{"basis has " + std::to_string(basis.stateFeatureCount()) + " state features, the sample set " +
                 std::to_string(k_)};
  }
  if (state.size() != basis.inputCount() || nextState.size() != basis.inputCount()) {
    return Error{"raw states need " + std::to_string(basis.inputCount()) + " inputs"};
  }
  std::array<double, Basis::kMaxStateFeatures> phi;
  std::array<double, Basis::kMaxStateFeatures> phiNext;
  basis.evaluate(state, statePreviousAction, std::span<double>(phi.data(), k_));
  basis.evaluate(nextState, nextPreviousAction, std::span<double>(phiNext.data(), k_));
  return add(std::span<const double>(phi.data(), k_), action, reward, std::span<const double>(phiNext.data(), k_),
             terminal);
}

std::vector<std::size_t> SampleSet::actionCounts() const {
  std::vector<std::size_t> counts(static_cast<std::size_t>(actionCount_), 0);
  for (int a : actions_) ++counts[static_cast<std::size_t>(a)];
  return counts;
}

std::vector<int> greedyNextActions(const SampleSet& samples, std::span<const double> weights) {
  const std::size_t k = samples.stateFeatureCount();
  const int actions = samples.actionCount();
  assert(weights.size() == k * static_cast<std::size_t>(actions));
  std::vector<int> next(samples.size(), -1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples.terminal(i)) continue;
    const std::span<const float> phi = samples.nextFeatures(i);
    int best = 0;
    double bestQ = 0.0;
    for (int a = 0; a < actions; ++a) {
      const double* w = weights.data() + static_cast<std::size_t>(a) * k;
      double q = 0.0;
      for (std::size_t j = 0; j < k; ++j) q += w[j] * static_cast<double>(phi[j]);
      if (a == 0 || q > bestQ) {  // strict: ties keep the lower index
        best = a;
        bestQ = q;
      }
    }
    next[i] = best;
  }
  return next;
}

// -------------------------------------------------------------------- LstdqSolver

LstdqSolver::LstdqSolver(const SampleSet& samples, LstdqSettings settings)
    : samples_(samples),
      settings_(settings),
      k_(samples.stateFeatureCount()),
      actions_(samples.actionCount()),
      n_(samples.stateFeatureCount() * static_cast<std::size_t>(samples.actionCount())) {
  const auto K = static_cast<std::size_t>(actions_);
  std::vector<std::vector<std::size_t>> allRows(K);
  bootstrapRows_.assign(K, {});
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto a = static_cast<std::size_t>(samples.action(i));
    allRows[a].push_back(i);
    if (!samples.terminal(i)) bootstrapRows_[a].push_back(i);
  }
  left_.resize(static_cast<Eigen::Index>(kChunkRows), static_cast<Eigen::Index>(k_));
  right_.resize(static_cast<Eigen::Index>(kChunkRows), static_cast<Eigen::Index>(k_));
  const auto kk = static_cast<Eigen::Index>(k_);
  b_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
  for (std::size_t a = 0; a < K; ++a) {
    // Phi_a^T Phi_a: symmetric, so only the lower triangle is accumulated.
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(kk, kk);
    const std::vector<std::size_t>& rows = allRows[a];
    for (std::size_t start = 0; start < rows.size(); start += kChunkRows) {
      const std::size_t m = std::min(kChunkRows, rows.size() - start);
      for (std::size_t r = 0; r < m; ++r) {
        const std::span<const float> phi = samples.stateFeatures(rows[start + r]);
        for (std::size_t j = 0; j < k_; ++j) left_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = phi[j];
      }
      d.selfadjointView<Eigen::Lower>().rankUpdate(left_.topRows(static_cast<Eigen::Index>(m)).transpose());
    }
    Eigen::MatrixXd full = d.selfadjointView<Eigen::Lower>();
    diagonal_.push_back(std::move(full));
    for (std::size_t i : rows) {
      const std::span<const float> phi = samples.stateFeatures(i);
      const double r = samples.reward(i);
      for (std::size_t j = 0; j < k_; ++j) b_(static_cast<Eigen::Index>(a * k_ + j)) += static_cast<double>(phi[j]) * r;
    }
    Eigen::MatrixXd total = Eigen::MatrixXd::Zero(kk, kk);
    accumulateCross(bootstrapRows_[a], {}, total);
    crossTotal_.push_back(std::move(total));
  }
  cross_.assign(K * K, Eigen::MatrixXd::Zero(kk, kk));
  groupOf_.assign(samples.size(), -1);
}

void LstdqSolver::accumulateCross(std::span<const std::size_t> rows, std::span<const double> signs,
                                  Eigen::MatrixXd& out) {
  lastProductRows_ += rows.size();
  for (std::size_t start = 0; start < rows.size(); start += kChunkRows) {
    const std::size_t m = std::min(kChunkRows, rows.size() - start);
    for (std::size_t r = 0; r < m; ++r) {
      const std::size_t i = rows[start + r];
      const double sign = signs.empty() ? 1.0 : signs[start + r];
      const std::span<const float> phi = samples_.stateFeatures(i);
      const std::span<const float> phiNext = samples_.nextFeatures(i);
      const auto row = static_cast<Eigen::Index>(r);
      for (std::size_t j = 0; j < k_; ++j) {
        left_(row, static_cast<Eigen::Index>(j)) = sign * static_cast<double>(phi[j]);
        right_(row, static_cast<Eigen::Index>(j)) = phiNext[j];
      }
    }
    const auto mm = static_cast<Eigen::Index>(m);
    out.noalias() += left_.topRows(mm).transpose() * right_.topRows(mm);
  }
}

void LstdqSolver::updateGroups(std::span<const int> nextActions) {
  assert(nextActions.size() == samples_.size());
  lastProductRows_ = 0;
  const auto K = static_cast<std::size_t>(actions_);
  std::vector<std::size_t> rows;
  std::vector<double> signs;
  for (std::size_t a = 0; a < K; ++a) {
    const std::vector<std::size_t>& boot = bootstrapRows_[a];
    std::vector<std::size_t> sizes(K, 0);
    for (std::size_t i : boot) ++sizes[static_cast<std::size_t>(std::clamp(nextActions[i], 0, actions_ - 1))];
    const auto largest = static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    for (std::size_t g = 0; g < K; ++g) {
      if (g == largest) continue;
      Eigen::MatrixXd& product = cross_[a * K + g];
      const int group = static_cast<int>(g);
      std::size_t changed = 0;
      if (groupsValid_) {
        for (std::size_t i : boot) changed += (nextActions[i] == group) != (groupOf_[i] == group) ? 1 : 0;
      }
      rows.clear();
      signs.clear();
      if (groupsValid_ && changed < sizes[g]) {
        // Correct the previous product: add the samples that joined, subtract those that left.
        for (std::size_t i : boot) {
          const bool now = nextActions[i] == group;
          const bool before = groupOf_[i] == group;
          if (now == before) continue;
          rows.push_back(i);
          signs.push_back(now ? 1.0 : -1.0);
        }
      } else {
        product.setZero();
        for (std::size_t i : boot) {
          if (nextActions[i] == group) rows.push_back(i);
        }
      }
      accumulateCross(rows, signs, product);
    }
    Eigen::MatrixXd& rest = cross_[a * K + largest];
    rest = crossTotal_[a];
    for (std::size_t g = 0; g < K; ++g) {
      if (g != largest) rest -= cross_[a * K + g];
    }
  }
  for (std::size_t i = 0; i < samples_.size(); ++i) groupOf_[i] = samples_.terminal(i) ? -1 : nextActions[i];
  groupsValid_ = true;
}

Eigen::MatrixXd LstdqSolver::matrixA(std::span<const int> nextActions) {
  updateGroups(nextActions);
  const auto K = static_cast<std::size_t>(actions_);
  const auto n = static_cast<Eigen::Index>(n_);
  const auto kk = static_cast<Eigen::Index>(k_);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t a = 0; a < K; ++a) {
    const auto row = static_cast<Eigen::Index>(a) * kk;
    A.block(row, row, kk, kk) = diagonal_[a];
    for (std::size_t g = 0; g < K; ++g) {
      A.block(row, static_cast<Eigen::Index>(g) * kk, kk, kk) -= settings_.gamma * cross_[a * K + g];
    }
  }
  A.diagonal().array() += settings_.ridge;
  return A;
}

Result<Eigen::VectorXd> LstdqSolver::solve(std::span<const int> nextActions) {
  if (nextActions.size() != samples_.size()) {
    return Error{"LSTDQ needs one next action per sample (" + std::to_string(samples_.size()) + "), got " +
                 std::to_string(nextActions.size())};
  }
  for (std::size_t i = 0; i < nextActions.size(); ++i) {
    if (!samples_.terminal(i) && (nextActions[i] < 0 || nextActions[i] >= actions_)) {
      return Error{"LSTDQ next action of sample " + std::to_string(i) + " is outside [0, " + std::to_string(actions_) +
                   ")"};
    }
  }
  const Eigen::MatrixXd A = matrixA(nextActions);
  const double bNorm = std::max(b_.norm(), 1e-300);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  Eigen::VectorXd w = lu.solve(b_);
  // Partial pivoting puts a (near-)zero pivot where a column depends on earlier ones;
  // Eigen's LU neither reports that nor fails, so check the pivots explicitly.
  const Eigen::ArrayXd pivots = lu.matrixLU().diagonal().cwiseAbs().array();
  const bool pivotsOk = pivots.minCoeff() > kSingularity * pivots.maxCoeff();
  if (pivotsOk && w.allFinite() && (A * w - b_).norm() <= kResidualTolerance * bNorm) return w;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(kSingularity);
  if (qr.rank() < A.rows()) {
    return Error{"LSTDQ matrix A is singular (rank " + std::to_string(qr.rank()) + " of " + std::to_string(A.rows()) +
                 "): sample every action, remove duplicated or unused "
                 "features, or raise the ridge lambda (navigation default 1.7e-3 x samples)"};
  }
  w = qr.solve(b_);
  if (!w.allFinite()) {
    return Error{"LSTDQ solution is not finite: raise the ridge lambda (navigation default 1.7e-3 x samples)"};
  }
  return w;
}

}  // namespace sgrl::tools
