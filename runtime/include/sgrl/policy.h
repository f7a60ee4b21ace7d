#pragma once
// A trained LSPI policy: a state basis, one weight block per action, and a fast
// greedy action from a raw state (paper 3.4, docs/conventions.md section 8).
//
//   Q(s, a) = phi_s . w_a,   phi_s = basis features of the raw state (sgrl/basis.h),
//   w_a = weights()[a*k, (a+1)*k),  k = basis().stateFeatureCount().
//   greedyAction(s) = argmax_a Q(s, a), ties -> lowest action index (sgrl/action.h).
//
// Raw state: SA (d_g, a_g); OA (S1..S6) (sgrl/mdp.h). The policy normalises the raw
// inputs itself with the basis spec, so the caller passes plain distances, angles and
// readings. previousAction feeds the OA previous-action indicators (std::nullopt at the
// first decision); bases without extras ignore it.
//
// Policies are produced by `sgrl train` (editor_tools/train) and stored as JSON
// (editor_tools/train/policy_json.h, docs/lspi-and-mdps.md).
//
// Cost: one basis evaluation (15 or 86 multiplies) and three dot products per call, no
// heap allocation (an error, which allocates its message, only on bad input).
// Thread safety: immutable after create(); all queries are const and may run concurrently.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "sgrl/action.h"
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

  Policy() = default;  ///< empty (actionCount() == 0, every query fails); use create()
  /// actionCount must be kActionCount (forward, left, right: the robot's actions);
  /// weights.size() must be actionCount * k, all finite. The raw input count must match
  /// the MDP (SA 2, OA 6). Errors are BadArgument and name the field.
  static Result<Policy> create(MdpKind mdp, BasisSpec basis, int actionCount, std::vector<double> weights);

  MdpKind mdp() const { return mdp_; }
  const Basis& basis() const { return basis_; }
  const BasisSpec& basisSpec() const { return basis_.spec(); }
  int actionCount() const { return actionCount_; }
  std::size_t stateFeatureCount() const { return basis_.stateFeatureCount(); }
  /// All weights, action blocks back to back.
  Span<const double> weights() const { return weights_; }
  /// The weight block of one action (k entries); the policy must not be empty.
  Span<const double> actionWeights(Action action) const;

  /// argmax_a Q(raw, a), lowest index on ties. raw: one value per basis input
  /// (basis().inputCount(): SA (d_g, a_g), OA S1..S6), units as in sgrl/mdp.h.
  /// Non-finite inputs give an unspecified (but real) action.
  /// Errors (BadArgument): the policy is empty, or raw has the wrong length.
  Result<Action> greedyAction(Span<const double> raw, std::optional<Action> previousAction = std::nullopt) const;
  /// Q(raw, a) for every action into out, in action index order (out.size() == actionCount()).
  /// Errors (BadArgument) as greedyAction's, and out of the wrong length; out is then untouched.
  Status qValues(Span<const double> raw, std::optional<Action> previousAction, Span<double> out) const;

 private:
  Status checkInput(Span<const double> raw) const;
  // Q into q; raw has been checked.
  void computeQ(Span<const double> raw, std::optional<Action> previousAction,
                std::array<double, kActionCount>& q) const;

  MdpKind mdp_ = MdpKind::SubgoalApproaching;
  Basis basis_;
  int actionCount_ = 0;
  std::vector<double> weights_;
};

}  // namespace sgrl
