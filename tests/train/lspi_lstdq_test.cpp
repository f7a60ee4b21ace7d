// LSTDQ's batched block products against the textbook per-sample accumulation
// (paper eq. 4-5), terminal handling, singular systems and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sgrl/mdp.h"
#include "sgrl/sensors.h"
#include "train/lspi.h"

namespace sgrl::tools {
namespace {

// Random features in [-1, 1], random actions, ~10 % terminal samples.
SampleSet randomSamples(std::size_t k, int actions, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> action(0, actions - 1);
  std::bernoulli_distribution terminal(0.1);
  SampleSet samples(k, actions);
  std::vector<double> phi(k), next(k);
  for (std::size_t i = 0; i < n; ++i) {
    for (double& v : phi) v = u(rng);
    for (double& v : next) v = u(rng);
    EXPECT_TRUE(samples.add(phi, action(rng), u(rng), next, terminal(rng)).ok());
  }
  return samples;
}

// A and b by one rank-one update per sample, with the full block-layout vectors.
void naiveLstdq(const SampleSet& s, std::span<const int> next, double gamma, double ridge, Eigen::MatrixXd& A,
                Eigen::VectorXd& b) {
  const std::size_t k = s.stateFeatureCount();
  const auto n = static_cast<Eigen::Index>(k * static_cast<std::size_t>(s.actionCount()));
  A = Eigen::MatrixXd::Zero(n, n);
  b = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < s.size(); ++i) {
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd phiNext = Eigen::VectorXd::Zero(n);
    for (std::size_t j = 0; j < k; ++j) {
      phi(static_cast<Eigen::Index>(static_cast<std::size_t>(s.action(i)) * k + j)) = s.stateFeatures(i)[j];
      if (!s.terminal(i)) {
        phiNext(static_cast<Eigen::Index>(static_cast<std::size_t>(next[i]) * k + j)) = s.nextFeatures(i)[j];
      }
    }
    A += phi * (phi - gamma * phiNext).transpose();
    b += phi * s.reward(i);
  }
  A.diagonal().array() += ridge;
}

TEST(LspiLstdq, BlockProductsEqualPerSampleAccumulation) {
  const SampleSet samples = randomSamples(7, 3, 1500, 11);
  LstdqSolver solver(samples, {0.9, 0.5});
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> w(21);
  for (double& x : w) x = g(rng);
  // A sequence of policies: unrelated ones (direct products) and small perturbations
  // (few samples change group: the correction path).
  std::size_t correctedSolves = 0;
  for (int round = 0; round < 8; ++round) {
    if (round % 3 == 0) {
      for (double& x : w) x = g(rng);
    } else {
      w[static_cast<std::size_t>(round)] += 0.05;
    }
    const std::vector<int> next = greedyNextActions(samples, w);
    Eigen::MatrixXd expectedA;
    Eigen::VectorXd expectedB;
    naiveLstdq(samples, next, 0.9, 0.5, expectedA, expectedB);
    const Eigen::MatrixXd A = solver.matrixA(next);
    EXPECT_LE((A - expectedA).cwiseAbs().maxCoeff(), 1e-10 * expectedA.cwiseAbs().maxCoeff()) << "round " << round;
    EXPECT_LE((solver.vectorB() - expectedB).cwiseAbs().maxCoeff(), 1e-10 * expectedB.cwiseAbs().maxCoeff());
    if (solver.lastProductRows() < samples.size() / 4) ++correctedSolves;
  }
  EXPECT_GT(correctedSolves, 0u);  // the cheap correction path was exercised
}

TEST(LspiLstdq, SolveSatisfiesTheLinearSystem) {
  const SampleSet samples = randomSamples(5, 3, 2000, 21);
  LstdqSolver solver(samples, {0.9, 1e-3});
  const std::vector<double> w(15, 0.1);
  const std::vector<int> next = greedyNextActions(samples, w);
  const Result<Eigen::VectorXd> solved = solver.solve(next);
  ASSERT_TRUE(solved.ok()) << solved.message();
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  naiveLstdq(samples, next, 0.9, 1e-3, A, b);
  EXPECT_LE((A * solved.value() - b).norm(), 1e-9 * b.norm());
}

TEST(LspiLstdq, TerminalSamplesDoNotBootstrap) {
  // One constant feature, one action, reward 1 every step.
  SampleSet selfLoop(1, 1);
  SampleSet terminal(1, 1);
  const double one[] = {1.0};
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(selfLoop.add(one, 0, 1.0, one, false).ok());
    ASSERT_TRUE(terminal.add(one, 0, 1.0, one, true).ok());
  }
  LspiSettings settings;
  settings.gamma = 0.9;
  const Result<LspiResult> loop = runLspi(selfLoop, settings);
  const Result<LspiResult> end = runLspi(terminal, settings);
  ASSERT_TRUE(loop.ok() && end.ok());
  EXPECT_NEAR(loop->weights[0], 1.0 / (1.0 - 0.9), 1e-12);  // bootstraps: sum of gamma^t
  EXPECT_NEAR(end->weights[0], 1.0, 1e-12);                 // Q = r only
}

TEST(LspiLstdq, DuplicatedFeatureIsSingularWithoutRidge) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SampleSet samples(3, 2);
  for (int i = 0; i < 500; ++i) {
    const double x = u(rng), y = u(rng), xn = u(rng), yn = u(rng);
    const double phi[] = {x, y, x};  // feature 2 duplicates feature 0
    const double next[] = {xn, yn, xn};
    ASSERT_TRUE(samples.add(phi, i % 2, u(rng), next, false).ok());
  }
  LspiSettings settings;
  const Result<LspiResult> singular = runLspi(samples, settings);
  ASSERT_FALSE(singular.ok());
  EXPECT_NE(singular.message().find("singular"), std::string::npos) << singular.message();
  EXPECT_NE(singular.message().find("iteration 1"), std::string::npos) << singular.message();
  settings.ridge = 1e-3;
  const Result<LspiResult> ridged = runLspi(samples, settings);
  ASSERT_TRUE(ridged.ok()) << ridged.message();
  // The ridge picks the minimum-norm split: the duplicated weights come out equal.
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(ridged->weights[static_cast<std::size_t>(a) * 3], ridged->weights[static_cast<std::size_t>(a) * 3 + 2],
                1e-9);
  }
}

TEST(LspiLstdq, GreedyNextActionsBreakTiesLow) {
  SampleSet samples(2, 3);
  const double phi[] = {1.0, 0.0};
  const double next[] = {1.0, 1.0};
  ASSERT_TRUE(samples.add(phi, 0, 0.0, next, false).ok());
  ASSERT_TRUE(samples.add(phi, 1, 0.0, next, true).ok());
  const std::vector<double> tied = {0.0, 0.0, 1.0, 0.0, 0.5, 0.5};  // Q = 0, 1, 1
  const std::vector<int> actions = greedyNextActions(samples, tied);
  EXPECT_EQ(actions[0], 1);
  EXPECT_EQ(actions[1], -1);  // terminal: no next action
}

TEST(LspiLstdq, SampleSetRejectsBadSamples) {
  SampleSet samples(2, 3);
  const double two[] = {1.0, 2.0};
  const double one[] = {1.0};
  EXPECT_FALSE(samples.add(one, 0, 0.0, two, false).ok());
  EXPECT_FALSE(samples.add(two, 3, 0.0, two, false).ok());
  EXPECT_FALSE(samples.add(two, -1, 0.0, two, false).ok());
  EXPECT_FALSE(samples.add(two, 0, std::nan(""), two, false).ok());
  EXPECT_TRUE(samples.add(two, 0, 0.0, {}, true).ok());  // terminal: next features unused
  EXPECT_EQ(samples.size(), 1u);
}

TEST(LspiLstdq, RejectsBadSettings) {
  const SampleSet samples = randomSamples(3, 2, 50, 1);
  LspiSettings s;
  s.gamma = 1.0;
  EXPECT_FALSE(runLspi(samples, s).ok());
  s = {};
  s.ridge = -1.0;
  EXPECT_FALSE(runLspi(samples, s).ok());
  s = {};
  s.maxIterations = 0;
  EXPECT_FALSE(runLspi(samples, s).ok());
  s = {};
  s.initialWeights = {1.0};
  EXPECT_FALSE(runLspi(samples, s).ok());
  EXPECT_FALSE(runLspi(SampleSet(3, 2), LspiSettings{}).ok());
}

// OA-shaped samples from raw readings through the real basis.
constexpr int kOaSamples = 1200;
SampleSet oaSamples(std::uint64_t seed) {
  const OaSettings oa = OaSettings::defaults();
  const Result<Basis> basis = Basis::create(oaBasisSpec(SensorSettings{}, oa));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> reading(0.2, 5.0);
  std::uniform_int_distribution<int> action(0, 2);
  SampleSet samples(basis->stateFeatureCount(), 3);
  std::optional<Action> previous;
  for (int i = 0; i < kOaSamples; ++i) {
    double s[6], next[6];
    for (double& v : s) v = reading(rng);
    for (double& v : next) v = reading(rng);
    const Action a = actionFromIndex(action(rng));
    const bool collided = next[2] < 0.4;
    EXPECT_TRUE(
        samples
            .addRaw(*basis, s, previous, actionIndex(a), oaReward(next, collided, a, previous, oa), next, a, collided)
            .ok());
    previous = collided ? std::nullopt : std::optional<Action>(a);
  }
  return samples;
}

TEST(LspiLstdq, SameSamplesGiveBitIdenticalWeights) {
  LspiSettings settings;
  settings.ridge = navigationRidge(kOaSamples);
  const Result<LspiResult> first = runLspi(oaSamples(99), settings);
  const Result<LspiResult> second = runLspi(oaSamples(99), settings);
  ASSERT_TRUE(first.ok() && second.ok());
  ASSERT_EQ(first->weights.size(), 258u);
  ASSERT_EQ(first->weights.size(), second->weights.size());
  EXPECT_EQ(std::memcmp(first->weights.data(), second->weights.data(), first->weights.size() * sizeof(double)), 0);
  EXPECT_EQ(first->iterations, second->iterations);
  EXPECT_EQ(first->finalWeightChange, second->finalWeightChange);
  const Result<LspiResult> other = runLspi(oaSamples(100), settings);
  EXPECT_NE(std::memcmp(first->weights.data(), other->weights.data(), first->weights.size() * sizeof(double)), 0);
}

TEST(LspiLstdq, ReportsIterationsAndStopsOnSmallChange) {
  LspiSettings settings;
  settings.ridge = navigationRidge(kOaSamples);
  const Result<LspiResult> result = runLspi(oaSamples(3), settings);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->history.size(), static_cast<std::size_t>(result->iterations));
  EXPECT_EQ(result->finalWeightChange, result->history.back().weightChange);
  EXPECT_EQ(result->converged, result->finalWeightChange < settings.epsilon);
  for (std::size_t i = 0; i + 1 < result->history.size(); ++i) {
    EXPECT_GE(result->history[i].weightChange, settings.epsilon) << "kept iterating after convergence";
  }
  settings.maxIterations = 1;
  const Result<LspiResult> one = runLspi(oaSamples(3), settings);
  EXPECT_EQ(one->iterations, 1);
}

}  // namespace
}  // namespace sgrl::tools
