#include "sgrl/basis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "sgrl/detail/assert.h"

namespace sgrl {
namespace {

// Appends every exponent tuple of total degree `remaining` over variables [var, n),
// larger exponents of earlier variables first (descending lexicographic order).
void appendDegree(int n, int var, int remaining, std::vector<int>& prefix, std::vector<std::vector<int>>& out) {
  if (var == n - 1) {
    prefix[var] = remaining;
    out.push_back(prefix);
    return;
  }
  for (int e = remaining; e >= 0; --e) {
    prefix[var] = e;
    appendDegree(n, var + 1, remaining - e, prefix, out);
  }
  prefix[var] = 0;
}

std::vector<std::vector<int>> gradedMonomials(int n, int order) {
  std::vector<std::vector<int>> out;
  std::vector<int> prefix(static_cast<std::size_t>(n), 0);
  for (int degree = 0; degree <= order; ++degree) appendDegree(n, 0, degree, prefix, out);
  return out;
}

}  // namespace

const char* basisKindName(BasisKind kind) {
  switch (kind) {
    case BasisKind::Polynomial: return "polynomial";
  }
  return "unknown";
}

const char* extraFeatureName(ExtraFeature feature) {
  switch (feature) {
    case ExtraFeature::PreviousActionLeft: return "previous_action_left";
    case ExtraFeature::PreviousActionRight: return "previous_action_right";
  }
  return "unknown";
}

Result<BasisKind> parseBasisKind(const std::string& name) {
  if (name == basisKindName(BasisKind::Polynomial)) return BasisKind::Polynomial;
  return Error{"unknown basis kind \"" + name + "\"; expected \"" + basisKindName(BasisKind::Polynomial) + "\"",
               ErrorCode::BadArgument};
}

Result<ExtraFeature> parseExtraFeature(const std::string& name) {
  for (ExtraFeature feature : {ExtraFeature::PreviousActionLeft, ExtraFeature::PreviousActionRight})
    if (name == extraFeatureName(feature)) return feature;
  return Error{"unknown extra feature \"" + name + "\"; expected \"" +
                   extraFeatureName(ExtraFeature::PreviousActionLeft) + "\" or \"" +
                   extraFeatureName(ExtraFeature::PreviousActionRight) + "\"",
               ErrorCode::BadArgument};
}

std::size_t monomialCount(int inputCount, int order) {
  if (inputCount < 0 || order < 0) return 0;
  // C(n + order, order), computed so every intermediate value is an exact integer.
  std::size_t c = 1;
  for (int i = 1; i <= order; ++i) {
    c = c * static_cast<std::size_t>(inputCount + i) / static_cast<std::size_t>(i);
  }
  return c;
}

Result<Basis> Basis::create(BasisSpec spec) {
  const int n = static_cast<int>(spec.inputs.size());
  if (spec.kind != BasisKind::Polynomial) return Error{"basis kind is not supported; use \"polynomial\""};
  if (n < 1 || n > kMaxInputs) {
    return Error{"basis needs 1.." + std::to_string(kMaxInputs) + " inputs, got " + std::to_string(n)};
  }
  if (spec.order < 0 || spec.order > kMaxOrder) {
    return Error{"basis order must be 0.." + std::to_string(kMaxOrder) + ", got " + std::to_string(spec.order)};
  }
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const InputNormalisation& in = spec.inputs[i];
    const std::string where = "basis input " + std::to_string(i) + " ('" + in.name + "')";
    if (!std::isfinite(in.scale) || !(in.scale > 0.0)) {
      return Error{where + ": scale must be finite and > 0"};
    }
    if (!std::isfinite(in.min) || !std::isfinite(in.max) || !(in.min < in.max)) {
      return Error{where + ": min and max must be finite with min < max"};
    }
  }
  for (std::size_t i = 0; i < spec.extras.size(); ++i) {
    if (std::find(spec.extras.begin(), spec.extras.begin() + static_cast<std::ptrdiff_t>(i), spec.extras[i]) !=
        spec.extras.begin() + static_cast<std::ptrdiff_t>(i)) {
      return Error{std::string("basis extra feature '") + extraFeatureName(spec.extras[i]) +
                   "' is listed twice; list each extra at most once"};
    }
  }
  const std::size_t terms = monomialCount(n, spec.order);
  if (terms + spec.extras.size() > kMaxStateFeatures) {
    return Error{"basis has " + std::to_string(terms + spec.extras.size()) + " state features, more than the limit " +
                 std::to_string(kMaxStateFeatures) + "; lower the order or the number of inputs"};
  }

  Basis basis;
  const std::vector<std::vector<int>> monomials = gradedMonomials(n, spec.order);
  SGRL_ASSERT(monomials.size() == terms);
  std::map<std::vector<int>, int> indexOf;
  basis.parent_.resize(terms, -1);
  basis.variable_.resize(terms, -1);
  basis.exponents_.reserve(terms * static_cast<std::size_t>(n));
  for (std::size_t t = 0; t < terms; ++t) {
    const std::vector<int>& e = monomials[t];
    indexOf.emplace(e, static_cast<int>(t));
    basis.exponents_.insert(basis.exponents_.end(), e.begin(), e.end());
    if (t == 0) continue;  // the constant term
    // Parent: drop one power of the first variable present; it has lower degree, so
    // it was enumerated earlier and evaluation can run front to back.
    const int v = static_cast<int>(std::find_if(e.begin(), e.end(), [](int x) { return x > 0; }) - e.begin());
    std::vector<int> p = e;
    --p[static_cast<std::size_t>(v)];
    const auto parent = indexOf.find(p);
    SGRL_ASSERT(parent != indexOf.end());  // graded order: the lower-degree parent came first
    basis.parent_[t] = parent->second;
    basis.variable_[t] = v;
  }
  basis.spec_ = std::move(spec);
  return basis;
}

Span<const int> Basis::exponents(std::size_t t) const {
  SGRL_ASSERT(t < monomialTermCount());
  return Span<const int>(exponents_).subspan(t * inputCount(), inputCount());
}

void Basis::normalise(Span<const double> raw, Span<double> out) const {
  SGRL_ASSERT(raw.size() == inputCount() && out.size() == inputCount());
  for (std::size_t i = 0; i < spec_.inputs.size(); ++i) out[i] = spec_.inputs[i].apply(raw[i]);
}

void Basis::evaluateNormalised(Span<const double> x, std::optional<Action> previousAction, Span<double> out) const {
  SGRL_ASSERT(x.size() == inputCount() && out.size() == stateFeatureCount());
  const std::size_t terms = parent_.size();
  if (terms == 0) return;
  out[0] = 1.0;
  for (std::size_t t = 1; t < terms; ++t) {
    out[t] = out[static_cast<std::size_t>(parent_[t])] * x[static_cast<std::size_t>(variable_[t])];
  }
  for (std::size_t j = 0; j < spec_.extras.size(); ++j) {
    const Action wanted = spec_.extras[j] == ExtraFeature::PreviousActionLeft ? Action::Left : Action::Right;
    out[terms + j] = previousAction == wanted ? 1.0 : 0.0;
  }
}

void Basis::evaluate(Span<const double> raw, std::optional<Action> previousAction, Span<double> out) const {
  std::array<double, kMaxInputs> x;
  const Span<double> normalised(x.data(), inputCount());
  normalise(raw, normalised);
  evaluateNormalised(normalised, previousAction, out);
}

void Basis::evaluateStateAction(Span<const double> raw, std::optional<Action> previousAction, int action,
                                int actionCount, Span<double> out) const {
  const std::size_t k = stateFeatureCount();
  SGRL_ASSERT(action >= 0 && action < actionCount && out.size() == k * static_cast<std::size_t>(actionCount));
  std::fill(out.begin(), out.end(), 0.0);
  if (action < 0 || action >= actionCount) return;
  evaluate(raw, previousAction, out.subspan(static_cast<std::size_t>(action) * k, k));
}

}  // namespace sgrl
