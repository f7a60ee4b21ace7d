#pragma once
// A trained LSPI policy: a state basis, one weight block per action, and a fast
// greedy action from a raw state (paper 3.4, docs/conventions.md section 8).
//
//   Q(s, a) = phi_s . w_a,   phi_s = basis features of the raw state (sgrl/basis.h),
//   w_a = weights()[a*k, (a+1)*k),  k = basis().stateFeatureCount().
//   greedyAction(s) = argmax_a Q(s, a), ties -> lowest action index.
//
// Raw state: SA (d_g, a_g); OA (S1..S6) (sgrl/mdp.h). The policy normalises the raw
// inputs itself with the basis spec, so the caller passes plain distances, angles and
// readings. previousAction feeds the OA previous-action indicators (action_index::kNone
// at the first decision); bases without extras ignore it.
//
// Policies are produced by `sgrl train` (editor_tools/train) and stored as JSON
// (editor_tools/train/policy_json.h, docs/lspi-and-mdps.md).
//
// Cost: one basis evaluation (15 or 86 multiplies) and actionCount dot products per
// call, no heap allocation. Thread safety: immutable after create(); all queries are
// const and may run concurrently.

#include <cstddef>
#include <vector>

#include "sgrl/basis.h"
#include "sgrl/mdp.h"
#include "sgrl/result.h"
#include "sgrl/span.h"

namespace sgrl {

class Policy {
 public:
  /// Version of the policy description (basis layout + weight layout). Bump it when
  /// the monomial order, the block layout or the meaning of a field changes.
  static constexpr int kVersion = 1;
  static constexpr int kMaxActions = 16;

  Policy() = default;  ///< empty (actionCount() == 0); use create()
  /// weights.size() must be actionCount * k; all weights finite; 1 <= actionCount <= kMaxActions.
  /// The raw input count must match the MDP (SA 2, OA 6).
  static Result<Policy> create(MdpKind mdp, BasisSpec basis, int actionCount, std::vector<double> weights);

  MdpKind mdp() const { return mdp_; }
  const Basis& basis() const { return basis_; }
  const BasisSpec& basisSpec() const { return basis_.spec(); }
  int actionCount() const { return actionCount_; }
  std::size_t stateFeatureCount() const { return basis_.stateFeatureCount(); }
  /// All weights, action blocks back to back.
  Span<const double> weights() const { return weights_; }
  /// The weight block of one action (k entries).
  Span<const double> actionWeights(int action) const;

  /// argmax_a Q(raw, a), lowest index on ties. raw.size() must equal basis().inputCount()
  /// (returns 0 if it does not). Non-finite inputs give unspecified (but valid) actions.
  int greedyAction(Span<const double> raw, int previousAction = action_index::kNone) const;
  /// Q(raw, a) for every action into out (out.size() == actionCount()).
  void qValues(Span<const double> raw, int previousAction, Span<double> out) const;

 private:
  MdpKind mdp_ = MdpKind::SubgoalApproaching;
  Basis basis_;
  int actionCount_ = 0;
  std::vector<double> weights_;
};

}  // namespace sgrl
