// Known result: the 20-state chain walk of Lagoudakis and Parr (2003). LSPI with an
// order-4 polynomial per action must find the optimal policy, which the test
// computes independently by value iteration on the known model.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sgrl/basis.h"
#include "train/lspi.h"

namespace sgrl::tools {
namespace {

constexpr int kStates = 20;
constexpr int kLeft = 0;
constexpr int kRight = 1;
constexpr double kSuccess = 0.9;
constexpr double kGamma = 0.9;

int move(int state, int direction) { return std::clamp(state + direction, 1, kStates); }
// Reward on arriving in an end state (the LSPI reference simulator's convention).
double reward(int nextState) { return nextState == 1 || nextState == kStates ? 1.0 : 0.0; }

BasisSpec chainBasis() {
  BasisSpec spec;
  spec.order = 4;
  spec.inputs = {{"state", static_cast<double>(kStates), 0.0, 1.0}};  // x = s / 20
  return spec;
}

// Optimal action per state (index 1..20) by value iteration on the exact model.
std::array<int, kStates + 1> optimalPolicy() {
  std::array<double, kStates + 1> v{};
  const auto q = [&](int s, int a) {
    const int intended = move(s, a == kLeft ? -1 : 1);
    const int slipped = move(s, a == kLeft ? 1 : -1);
    return kSuccess * (reward(intended) + kGamma * v[intended]) +
           (1.0 - kSuccess) * (reward(slipped) + kGamma * v[slipped]);
  };
  for (int sweep = 0; sweep < 2000; ++sweep) {
    std::array<double, kStates + 1> next{};
    for (int s = 1; s <= kStates; ++s) next[s] = std::max(q(s, kLeft), q(s, kRight));
    v = next;
  }
  std::array<int, kStates + 1> policy{};
  for (int s = 1; s <= kStates; ++s) {
    EXPECT_GT(std::abs(q(s, kLeft) - q(s, kRight)), 1e-6) << "no unique optimum in state " << s;
    policy[s] = q(s, kLeft) > q(s, kRight) ? kLeft : kRight;
  }
  return policy;
}

// 10 episodes x 500 steps of the uniform random policy from uniform random starts.
SampleSet chainSamples(const Basis& basis, std::uint64_t seed, bool onlyLeft = false) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> startDist(1, kStates);
  std::uniform_int_distribution<int> actionDist(kLeft, kRight);
  std::bernoulli_distribution success(kSuccess);
  SampleSet samples(basis.stateFeatureCount(), 2);
  samples.reserve(5000);
  for (int episode = 0; episode < 10; ++episode) {
    int s = startDist(rng);
    for (int step = 0; step < 500; ++step) {
      const int a = onlyLeft ? kLeft : actionDist(rng);
      const int direction = (a == kLeft ? -1 : 1) * (success(rng) ? 1 : -1);
      const int next = move(s, direction);
      const double raw[] = {static_cast<double>(s)};
      const double rawNext[] = {static_cast<double>(next)};
      EXPECT_TRUE(samples.addRaw(basis, raw, std::nullopt, a, reward(next), rawNext, std::nullopt, false).ok());
      s = next;
    }
  }
  return samples;
}

int greedy(const Basis& basis, const std::vector<double>& w, int state) {
  std::vector<double> phi(basis.stateFeatureCount());
  const double raw[] = {static_cast<double>(state)};
  basis.evaluate(raw, std::nullopt, phi);
  double q[2] = {0.0, 0.0};
  for (int a = 0; a < 2; ++a) {
    for (std::size_t j = 0; j < phi.size(); ++j) q[a] += w[static_cast<std::size_t>(a) * phi.size() + j] * phi[j];
  }
  return q[kRight] > q[kLeft] ? kRight : kLeft;
}

TEST(LspiChainWalk, ValueIterationGivesTheKnownOptimum) {
  const std::array<int, kStates + 1> policy = optimalPolicy();
  for (int s = 1; s <= kStates; ++s) EXPECT_EQ(policy[s], s <= 10 ? kLeft : kRight) << "state " << s;
}

class LspiChainWalkFrom : public ::testing::TestWithParam<InitialPolicy> {};

// Both first policies (action 0 everywhere, or a uniform random action per sample).
TEST_P(LspiChainWalkFrom, FindsTheOptimalPolicyForEverySeed) {
  const Result<Basis> basis = Basis::create(chainBasis());
  ASSERT_TRUE(basis.ok()) << basis.message();
  ASSERT_EQ(basis->stateFeatureCount(), 5u);
  const std::array<int, kStates + 1> optimal = optimalPolicy();
  LspiSettings settings;
  settings.gamma = kGamma;
  settings.ridge = 1e-6;
  settings.maxIterations = 20;
  settings.initialPolicy = GetParam();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    settings.initialPolicySeed = 1000 + seed;
    const SampleSet samples = chainSamples(*basis, seed);
    ASSERT_EQ(samples.size(), 5000u);
    const Result<LspiResult> result = runLspi(samples, settings);
    ASSERT_TRUE(result.ok()) << "seed " << seed << ": " << result.message();
    EXPECT_LE(result->iterations, 20) << "seed " << seed;
    EXPECT_TRUE(result->converged) << "seed " << seed << ": last change " << result->finalWeightChange;
    for (int s = 1; s <= kStates; ++s) {
      EXPECT_EQ(greedy(*basis, result->weights, s), optimal[s]) << "seed " << seed << ", state " << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(InitialPolicies, LspiChainWalkFrom,
                         ::testing::Values(InitialPolicy::FirstAction, InitialPolicy::UniformRandom),
                         [](const ::testing::TestParamInfo<InitialPolicy>& info) {
                           return std::string(initialPolicyName(info.param));
                         });

// The random first policy is drawn from its seed alone: the same seed gives the same
// first solve bit for bit, another seed (or the first-action policy) a different one.
TEST(LspiChainWalk, RandomFirstPolicyIsSeeded) {
  const Result<Basis> basis = Basis::create(chainBasis());
  ASSERT_TRUE(basis.ok());
  const SampleSet samples = chainSamples(*basis, 3);
  LspiSettings settings;
  settings.gamma = kGamma;
  settings.ridge = 1e-6;
  const auto firstSolve = [&](InitialPolicy policy, std::uint64_t seed) {
    LspiSettings one = settings;
    one.initialPolicy = policy;
    one.initialPolicySeed = seed;
    one.maxIterations = 1;
    const Result<LspiResult> result = runLspi(samples, one);
    EXPECT_TRUE(result.ok()) << result.message();
    return result.ok() ? result->weights : std::vector<double>{};
  };
  const std::vector<double> a = firstSolve(InitialPolicy::UniformRandom, 5);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, firstSolve(InitialPolicy::UniformRandom, 5));
  EXPECT_NE(a, firstSolve(InitialPolicy::UniformRandom, 6));
  EXPECT_NE(a, firstSolve(InitialPolicy::FirstAction, 5));
  // The seed does not matter for the first-action policy.
  EXPECT_EQ(firstSolve(InitialPolicy::FirstAction, 5), firstSolve(InitialPolicy::FirstAction, 6));

  const Result<InitialPolicy> random = parseInitialPolicy("random");
  ASSERT_TRUE(random.ok());
  EXPECT_EQ(*random, InitialPolicy::UniformRandom);
  const Result<InitialPolicy> first = parseInitialPolicy("first");
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(*first, InitialPolicy::FirstAction);
  const Result<InitialPolicy> upperCase = parseInitialPolicy("Random");
  ASSERT_FALSE(upperCase.ok());
  EXPECT_NE(upperCase.message().find("expected \"first\" or \"random\""), std::string::npos) << upperCase.message();
}

TEST(LspiChainWalk, UnsampledActionIsSingularWithoutRidgeAndSolvableWithIt) {
  const Result<Basis> basis = Basis::create(chainBasis());
  ASSERT_TRUE(basis.ok());
  const SampleSet samples = chainSamples(*basis, 7, /*onlyLeft=*/true);
  ASSERT_EQ(samples.actionCounts()[kRight], 0u);

  LspiSettings settings;
  settings.ridge = 0.0;
  const Result<LspiResult> singular = runLspi(samples, settings);
  ASSERT_FALSE(singular.ok());
  EXPECT_NE(singular.message().find("singular"), std::string::npos) << singular.message();
  EXPECT_NE(singular.message().find("ridge"), std::string::npos) << singular.message();

  settings.ridge = 1e-3;
  const Result<LspiResult> ridged = runLspi(samples, settings);
  ASSERT_TRUE(ridged.ok()) << ridged.message();
  // The rows of the unsampled block reduce to lambda * w_R = 0.
  for (std::size_t j = 5; j < 10; ++j) EXPECT_NEAR(ridged->weights[j], 0.0, 1e-12);
  for (double w : ridged->weights) EXPECT_TRUE(std::isfinite(w));
}

}  // namespace
}  // namespace sgrl::tools
