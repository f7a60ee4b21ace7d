#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "sgrl/basis.h"
#include "sgrl/mdp.h"
#include "sgrl/sensors.h"

namespace sgrl {
namespace {

BasisSpec unitSpec(int inputs, int order) {
  BasisSpec spec;
  spec.order = order;
  for (int i = 0; i < inputs; ++i) spec.inputs.push_back({"x" + std::to_string(i), 1.0, -1.0, 1.0});
  return spec;
}

// Every exponent tuple with total degree <= order, by brute-force enumeration.
std::set<std::vector<int>> allExponents(int n, int order) {
  std::set<std::vector<int>> out;
  std::vector<int> e(static_cast<std::size_t>(n), 0);
  while (true) {
    int sum = 0;
    for (int v : e) sum += v;
    if (sum <= order) out.insert(e);
    std::size_t i = 0;
    while (i < e.size() && ++e[i] > order) e[i++] = 0;
    if (i == e.size()) break;
  }
  return out;
}

TEST(Basis, TermCountsMatchThePaperSetups) {
  EXPECT_EQ(monomialCount(2, 4), 15u);
  EXPECT_EQ(monomialCount(6, 3), 84u);
  EXPECT_EQ(Basis::create(saBasisSpec())->stateFeatureCount(), 15u);
  EXPECT_EQ(Basis::create(oaBasisSpec(SensorSettings{}))->stateFeatureCount(), 86u);
  EXPECT_EQ(Basis::create(oaBasisSpec(SensorSettings{}))->monomialTermCount(), 84u);
  EXPECT_EQ(Basis::create(oaBasisSpec(SensorSettings{}, OaSettings::paper()))->stateFeatureCount(), 84u);
}

TEST(Basis, EnumeratesEveryMonomialExactlyOnce) {
  for (int n = 1; n <= 6; ++n) {
    for (int order = 0; order <= 4; ++order) {
      const Result<Basis> basis = Basis::create(unitSpec(n, order));
      ASSERT_TRUE(basis.ok()) << basis.message();
      const std::set<std::vector<int>> expected = allExponents(n, order);
      ASSERT_EQ(basis->monomialTermCount(), expected.size()) << "n " << n << " order " << order;
      ASSERT_EQ(monomialCount(n, order), expected.size());
      std::set<std::vector<int>> seen;
      for (std::size_t t = 0; t < basis->monomialTermCount(); ++t) {
        const std::span<const int> e = basis->exponents(t);
        seen.insert(std::vector<int>(e.begin(), e.end()));
      }
      EXPECT_EQ(seen, expected);
    }
  }
}

TEST(Basis, OrderIsGradedThenDescendingLexicographic) {
  const Result<Basis> small = Basis::create(unitSpec(2, 2));
  const std::vector<std::vector<int>> documented = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
  ASSERT_EQ(small->monomialTermCount(), documented.size());
  for (std::size_t t = 0; t < documented.size(); ++t) {
    const std::span<const int> e = small->exponents(t);
    EXPECT_EQ(std::vector<int>(e.begin(), e.end()), documented[t]) << "term " << t;
  }
  const Result<Basis> oa = Basis::create(unitSpec(6, 3));
  for (std::size_t t = 1; t < oa->monomialTermCount(); ++t) {
    const std::span<const int> a = oa->exponents(t - 1);
    const std::span<const int> b = oa->exponents(t);
    const std::vector<int> va(a.begin(), a.end()), vb(b.begin(), b.end());
    int da = 0, db = 0;
    for (int v : va) da += v;
    for (int v : vb) db += v;
    EXPECT_TRUE(da < db || (da == db && va > vb)) << "terms " << t - 1 << " and " << t;
  }
}

TEST(Basis, MonomialValuesMatchBruteForce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& [n, order] : {std::pair{2, 4}, std::pair{6, 3}, std::pair{3, 5}}) {
    const Result<Basis> basis = Basis::create(unitSpec(n, order));
    std::vector<double> x(static_cast<std::size_t>(n));
    std::vector<double> phi(basis->stateFeatureCount());
    for (int trial = 0; trial < 50; ++trial) {
      for (double& v : x) v = u(rng);
      basis->evaluate(x, std::nullopt, phi);
      for (std::size_t t = 0; t < basis->monomialTermCount(); ++t) {
        double expected = 1.0;
        const std::span<const int> e = basis->exponents(t);
        for (std::size_t j = 0; j < x.size(); ++j) expected *= std::pow(x[j], e[j]);
        EXPECT_NEAR(phi[t], expected, 1e-14) << "term " << t;
      }
    }
  }
}

TEST(Basis, NormalisesAndClampsEachInput) {
  BasisSpec spec;
  spec.order = 1;
  spec.inputs = {{"d", 10.0, 0.0, 1.0}, {"a", 2.0, -1.0, 1.0}};
  const Result<Basis> basis = Basis::create(spec);
  std::vector<double> phi(3);
  const double inside[] = {4.0, -1.0};
  basis->evaluate(inside, std::nullopt, phi);
  EXPECT_DOUBLE_EQ(phi[1], 0.4);
  EXPECT_DOUBLE_EQ(phi[2], -0.5);
  const double outside[] = {25.0, -7.0};
  basis->evaluate(outside, std::nullopt, phi);
  EXPECT_DOUBLE_EQ(phi[1], 1.0);
  EXPECT_DOUBLE_EQ(phi[2], -1.0);
}

TEST(Basis, StateActionFeaturesSitInTheActionBlockOnly) {
  const Result<Basis> basis = Basis::create(oaBasisSpec(SensorSettings{}));
  const std::size_t k = basis->stateFeatureCount();
  const double readings[] = {0.7, 1.9, 5.0, 3.3, 0.4, 2.5};
  std::vector<double> phiS(k);
  basis->evaluate(readings, Action::Left, phiS);
  for (int a = 0; a < 3; ++a) {
    std::vector<double> phi(3 * k, -99.0);
    basis->evaluateStateAction(readings, Action::Left, a, 3, phi);
    for (int b = 0; b < 3; ++b) {
      for (std::size_t j = 0; j < k; ++j) {
        const double expected = b == a ? phiS[j] : 0.0;
        EXPECT_EQ(phi[static_cast<std::size_t>(b) * k + j], expected) << "action " << a << " block " << b << " j " << j;
      }
    }
  }
}

TEST(Basis, PreviousActionIndicatorsFollowTheMonomials) {
  const Result<Basis> basis = Basis::create(oaBasisSpec(SensorSettings{}));
  const double readings[] = {1, 2, 3, 4, 5, 1};
  std::vector<double> phi(86);
  const struct {
    std::optional<Action> previous;
    double left, right;
  } cases[] = {{Action::Left, 1, 0}, {Action::Right, 0, 1}, {Action::Forward, 0, 0}, {std::nullopt, 0, 0}};
  for (const auto& c : cases) {
    basis->evaluate(readings, c.previous, phi);
    const int previous = c.previous ? actionIndex(*c.previous) : -1;
    EXPECT_EQ(phi[84], c.left) << "previous " << previous;
    EXPECT_EQ(phi[85], c.right) << "previous " << previous;
  }
}

TEST(Basis, RejectsInvalidSpecs) {
  BasisSpec noInputs;
  EXPECT_FALSE(Basis::create(noInputs).ok());
  BasisSpec badScale = unitSpec(2, 2);
  badScale.inputs[1].scale = 0.0;
  const Result<Basis> scale = Basis::create(badScale);
  ASSERT_FALSE(scale.ok());
  EXPECT_NE(scale.message().find("scale"), std::string::npos);
  BasisSpec badRange = unitSpec(2, 2);
  badRange.inputs[0].min = 1.0;
  EXPECT_FALSE(Basis::create(badRange).ok());
  EXPECT_FALSE(Basis::create(unitSpec(2, Basis::kMaxOrder + 1)).ok());
  EXPECT_FALSE(Basis::create(unitSpec(16, 6)).ok());  // far more than kMaxStateFeatures
  BasisSpec twice = unitSpec(6, 1);
  twice.extras = {ExtraFeature::PreviousActionLeft, ExtraFeature::PreviousActionLeft};
  EXPECT_FALSE(Basis::create(twice).ok());
}

TEST(Basis, NamesRoundTrip) {
  const Result<BasisKind> kind = parseBasisKind(basisKindName(BasisKind::Polynomial));
  ASSERT_TRUE(kind.ok());
  EXPECT_EQ(*kind, BasisKind::Polynomial);
  const Result<BasisKind> unknown = parseBasisKind("rbf");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.code(), ErrorCode::BadArgument);
  EXPECT_EQ(unknown.message(), "unknown basis kind \"rbf\"; expected \"polynomial\"");
  for (ExtraFeature f : {ExtraFeature::PreviousActionLeft, ExtraFeature::PreviousActionRight}) {
    const Result<ExtraFeature> parsed = parseExtraFeature(extraFeatureName(f));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, f);
  }
  EXPECT_EQ(
      parseExtraFeature("previous_action").message(),
      "unknown extra feature \"previous_action\"; expected \"previous_action_left\" or \"previous_action_right\"");
}

}  // namespace
}  // namespace sgrl
