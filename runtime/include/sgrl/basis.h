#pragma once
// Basis functions for the LSPI policies (paper 3.4, docs/conventions.md section 8).
//
// A state basis maps a raw state to a vector of state features:
//   raw inputs  --normalise-->  x in [min, max]^n  --monomials-->  phi_s (plus extras)
// Q(s, a) = phi(s, a) . w uses the per-action block layout: phi(s, a) is phi_s
// placed in block a (entries [a*k, (a+1)*k) with k = stateFeatureCount()), zeros in
// every other block. So w is actionCount blocks of k weights, and
// Q(s, a) = phi_s . w[a*k .. (a+1)*k).
//
// Polynomial basis: all monomials x1^e1 * ... * xn^en of total degree <= order,
// C(n + order, order) terms (SA: n = 2, order 4 -> 15; OA: n = 6, order 3 -> 84).
// Ordering (deterministic, part of the policy file format): graded, then
// descending lexicographic on the exponent tuple (e1, ..., en). For n = 2, order 2:
//   1, x1, x2, x1^2, x1*x2, x2^2.
// Extra features follow the monomials, in the order listed in the spec. The only
// extras so far are the previous-action indicators of the OA MDP (conventions 7.5): 1.0 when
// the previous action was left (resp. right), else 0.0.
//
// Other bases (e.g. radial basis functions) get a new BasisKind; the spec, the
// block layout and the Policy stay the same.
//
// Thread safety: a Basis is immutable after create(); evaluation is const and
// allocation-free, safe from any number of threads.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sgrl/action.h"
#include "sgrl/result.h"
#include "sgrl/span.h"

namespace sgrl {

/// Maps one raw input to the basis domain: clamp(raw / scale, min, max).
struct InputNormalisation {
  std::string name;    ///< e.g. "distance_to_goal"; documentation only, shown in policy files
  double scale = 1.0;  ///< raw units per normalised unit; finite and > 0
  double min = -1.0;   ///< lower clamp of the normalised value; finite, min < max
  double max = 1.0;    ///< upper clamp of the normalised value; finite
  double apply(double raw) const {
    const double x = raw / scale;
    return x < min ? min : (x > max ? max : x);
  }
  friend bool operator==(const InputNormalisation& a, const InputNormalisation& b) {
    return a.name == b.name && a.scale == b.scale && a.min == b.min && a.max == b.max;
  }
  friend bool operator!=(const InputNormalisation& a, const InputNormalisation& b) { return !(a == b); }
};

enum class BasisKind {
  Polynomial,  ///< all monomials up to BasisSpec::order
};

/// Features appended after the monomials. They read the previous action, not the inputs.
enum class ExtraFeature {
  PreviousActionLeft,   ///< 1 if the previous action was Action::Left, else 0 (also with none)
  PreviousActionRight,  ///< 1 if the previous action was Action::Right, else 0 (also with none)
};

/// Stable names used in policy files: "polynomial"; "previous_action_left", "previous_action_right".
const char* basisKindName(BasisKind kind);
const char* extraFeatureName(ExtraFeature feature);
/// Inverse of the names above; an unknown name fails (BadArgument) with a message that
/// lists the accepted ones (callers prefix the file and field it came from).
Result<BasisKind> parseBasisKind(const std::string& name);
Result<ExtraFeature> parseExtraFeature(const std::string& name);

/// Everything needed to rebuild a state basis (stored in policy files).
struct BasisSpec {
  BasisKind kind = BasisKind::Polynomial;
  int order = 1;                           ///< max total degree, 0..kMaxOrder
  std::vector<InputNormalisation> inputs;  ///< one per raw input, 1..kMaxInputs
  std::vector<ExtraFeature> extras;        ///< appended after the monomials, each at most once
  friend bool operator==(const BasisSpec& a, const BasisSpec& b) {
    return a.kind == b.kind && a.order == b.order && a.inputs == b.inputs && a.extras == b.extras;
  }
  friend bool operator!=(const BasisSpec& a, const BasisSpec& b) { return !(a == b); }
};

/// Number of monomials of total degree <= order in n variables: C(n + order, order).
std::size_t monomialCount(int inputCount, int order);

class Basis {
 public:
  static constexpr int kMaxInputs = 16;
  static constexpr int kMaxOrder = 10;
  /// Upper limit on stateFeatureCount(): evaluation uses a stack buffer of this size.
  static constexpr std::size_t kMaxStateFeatures = 1024;

  Basis() = default;  ///< empty basis (0 features); use create()
  /// Validates spec (limits above, finite scales > 0, min < max, no repeated extras).
  static Result<Basis> create(BasisSpec spec);

  const BasisSpec& spec() const { return spec_; }
  std::size_t inputCount() const { return spec_.inputs.size(); }
  std::size_t monomialTermCount() const { return parent_.size(); }
  /// k: monomials plus extras.
  std::size_t stateFeatureCount() const { return parent_.size() + spec_.extras.size(); }
  /// Exponent tuple of monomial t (t < monomialTermCount()), length inputCount().
  Span<const int> exponents(std::size_t t) const;

  /// Normalises raw (length inputCount()) into out (same length).
  void normalise(Span<const double> raw, Span<double> out) const;
  /// phi_s from normalised inputs x. out.size() must equal stateFeatureCount().
  /// previousAction: the action before this state, std::nullopt for none (the first
  /// decision); only the extras read it.
  void evaluateNormalised(Span<const double> x, std::optional<Action> previousAction, Span<double> out) const;
  /// phi_s from raw inputs (normalise, then evaluateNormalised). No heap allocation.
  void evaluate(Span<const double> raw, std::optional<Action> previousAction, Span<double> out) const;
  /// phi(s, a) in the block layout: out.size() == actionCount * k, block index a in
  /// [0, actionCount) (actionIndex() of an Action for the navigation policies; the LSPI
  /// tools also fit other action sets).
  void evaluateStateAction(Span<const double> raw, std::optional<Action> previousAction, int action, int actionCount,
                           Span<double> out) const;

 private:
  BasisSpec spec_;
  // Monomial t (t >= 1) = monomial parent_[t] * x[variable_[t]]; monomial 0 is 1.
  std::vector<int> parent_;
  std::vector<int> variable_;
  std::vector<int> exponents_;  // monomialTermCount() x inputCount(), row-major
};

}  // namespace sgrl
