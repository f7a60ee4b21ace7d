#include "sgrl/policy.h"

#include <array>
#include <cassert>
#include <cmath>
#include <string>

namespace sgrl {
namespace {

double dot(const double* a, const double* b, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

Result<Policy> Policy::create(MdpKind mdp, BasisSpec spec, int actionCount, std::vector<double> weights) {
  const int wantedInputs = mdp == MdpKind::SubgoalApproaching ? kSaInputCount : kOaInputCount;
  if (static_cast<int>(spec.inputs.size()) != wantedInputs) {
    return Error{std::string("a ") + mdpKindName(mdp) + " policy needs " + std::to_string(wantedInputs) +
                 " basis inputs, got " + std::to_string(spec.inputs.size())};
  }
  if (actionCount < 1 || actionCount > kMaxActions) {
    return Error{"policy action count must be 1.." + std::to_string(kMaxActions) + ", got " +
                 std::to_string(actionCount)};
  }
  Result<Basis> basis = Basis::create(std::move(spec));
  if (!basis) return basis.error();
  const std::size_t expected = basis->stateFeatureCount() * static_cast<std::size_t>(actionCount);
  if (weights.size() != expected) {
    return Error{"policy needs " + std::to_string(expected) + " weights (" + std::to_string(actionCount) +
                 " actions x " + std::to_string(basis->stateFeatureCount()) + " state features), got " +
                 std::to_string(weights.size())};
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i])) return Error{"policy weight " + std::to_string(i) + " is not finite"};
  }
  Policy policy;
  policy.mdp_ = mdp;
  policy.basis_ = std::move(basis.value());
  policy.actionCount_ = actionCount;
  policy.weights_ = std::move(weights);
  return policy;
}

Span<const double> Policy::actionWeights(int action) const {
  assert(action >= 0 && action < actionCount_);
  const std::size_t k = stateFeatureCount();
  return Span<const double>(weights_).subspan(static_cast<std::size_t>(action) * k, k);
}

void Policy::qValues(Span<const double> raw, int previousAction, Span<double> out) const {
  assert(out.size() == static_cast<std::size_t>(actionCount_));
  const std::size_t k = stateFeatureCount();
  if (raw.size() != basis_.inputCount()) {
    for (double& q : out) q = 0.0;
    return;
  }
  std::array<double, Basis::kMaxStateFeatures> phi;
  basis_.evaluate(raw, previousAction, Span<double>(phi.data(), k));
  for (int a = 0; a < actionCount_; ++a) {
    out[static_cast<std::size_t>(a)] = dot(weights_.data() + static_cast<std::size_t>(a) * k, phi.data(), k);
  }
}

int Policy::greedyAction(Span<const double> raw, int previousAction) const {
  if (actionCount_ == 0 || raw.size() != basis_.inputCount()) return 0;
  std::array<double, kMaxActions> q;
  qValues(raw, previousAction, Span<double>(q.data(), static_cast<std::size_t>(actionCount_)));
  int best = 0;
  for (int a = 1; a < actionCount_; ++a) {
    if (q[static_cast<std::size_t>(a)] > q[static_cast<std::size_t>(best)]) best = a;  // strict: ties keep the lower index
  }
  return best;
}

}  // namespace sgrl
