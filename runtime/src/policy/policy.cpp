#include "sgrl/policy.h"

#include <array>
#include <cmath>
#include <string>

#include "sgrl/detail/assert.h"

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
  if (actionCount != kActionCount) {
    return Error{"policy action count must be " + std::to_string(kActionCount) + " (forward, left, right), got " +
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

Span<const double> Policy::actionWeights(Action action) const {
  SGRL_ASSERT(actionCount_ == kActionCount);
  const std::size_t k = stateFeatureCount();
  return Span<const double>(weights_).subspan(static_cast<std::size_t>(actionIndex(action)) * k, k);
}

Status Policy::checkInput(Span<const double> raw) const {
  if (actionCount_ == 0)
    return Error{
        "policy: the policy is empty (default-constructed); build it with Policy::create or take it from a "
        "policy file or a NavAsset"};
  if (raw.size() != basis_.inputCount())
    return Error{std::string(mdpKindName(mdp_)) + " policy: got " + std::to_string(raw.size()) +
                 " raw inputs, its basis reads " + std::to_string(basis_.inputCount()) +
                 "; pass one value per input (sa: d_g, a_g; oa: S1..S6)"};
  return {};
}

void Policy::computeQ(Span<const double> raw, std::optional<Action> previousAction,
                      std::array<double, kActionCount>& q) const {
  const std::size_t k = stateFeatureCount();
  std::array<double, Basis::kMaxStateFeatures> phi;
  basis_.evaluate(raw, previousAction, Span<double>(phi.data(), k));
  for (std::size_t a = 0; a < q.size(); ++a) q[a] = dot(weights_.data() + a * k, phi.data(), k);
}

Status Policy::qValues(Span<const double> raw, std::optional<Action> previousAction, Span<double> out) const {
  if (Status s = checkInput(raw); !s) return s;
  if (out.size() != static_cast<std::size_t>(actionCount_))
    return Error{"policy qValues: out holds " + std::to_string(out.size()) + " values; give one per action (" +
                 std::to_string(kActionCount) + ")"};
  std::array<double, kActionCount> q;
  computeQ(raw, previousAction, q);
  for (std::size_t a = 0; a < q.size(); ++a) out[a] = q[a];
  return {};
}

Result<Action> Policy::greedyAction(Span<const double> raw, std::optional<Action> previousAction) const {
  if (Status s = checkInput(raw); !s) return s.error();
  std::array<double, kActionCount> q;
  computeQ(raw, previousAction, q);
  std::size_t best = 0;
  for (std::size_t a = 1; a < q.size(); ++a) {
    if (q[a] > q[best]) best = a;  // strict: ties keep the lower index
  }
  return actionFromIndex(static_cast<int>(best));
}

}  // namespace sgrl
