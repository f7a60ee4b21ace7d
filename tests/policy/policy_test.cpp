#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "sgrl/mdp.h"
#include "sgrl/policy.h"
#include "sgrl/sensors.h"

namespace sgrl {
namespace {

std::vector<double> randomWeights(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> w(n);
  for (double& x : w) x = g(rng);
  return w;
}

// argmax over a of phi(s, a) . w with the full block-layout vector (lowest index on ties).
int explicitArgmax(const Policy& policy, std::span<const double> raw, std::optional<Action> previous) {
  const std::size_t n = policy.weights().size();
  int best = -1;
  double bestQ = 0.0;
  for (int a = 0; a < policy.actionCount(); ++a) {
    std::vector<double> phi(n);
    policy.basis().evaluateStateAction(raw, previous, a, policy.actionCount(), phi);
    double q = 0.0;
    for (std::size_t i = 0; i < n; ++i) q += phi[i] * policy.weights()[i];
    if (best < 0 || q > bestQ) {
      best = a;
      bestQ = q;
    }
  }
  return best;
}

TEST(Policy, GreedyActionIsTheArgmaxOfQ) {
  const BasisSpec spec = oaBasisSpec(SensorSettings{});
  const Result<Policy> policy = Policy::create(MdpKind::ObstacleAvoiding, spec, 3, randomWeights(258, 1));
  ASSERT_TRUE(policy.ok()) << policy.message();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> reading(0.05, 6.0);
  std::uniform_int_distribution<int> previous(-1, 2);
  int counts[3] = {0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    double s[6];
    for (double& v : s) v = reading(rng);
    const int prevIndex = previous(rng);  // -1: no previous action
    const std::optional<Action> prev = prevIndex < 0 ? std::nullopt : std::optional<Action>(actionFromIndex(prevIndex));
    const int action = actionIndex(policy->greedyAction(s, prev).value());
    EXPECT_EQ(action, explicitArgmax(*policy, s, prev));
    ++counts[action];
  }
  for (int c : counts) EXPECT_GT(c, 0);  // the check saw every action win
}

TEST(Policy, QValuesMatchTheBlockDotProducts) {
  const Result<Policy> policy = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, randomWeights(45, 4));
  const double s[] = {3.5, -1.2};
  double q[3];
  ASSERT_TRUE(policy->qValues(s, std::nullopt, q).ok());
  for (int a = 0; a < 3; ++a) {
    std::vector<double> phi(45);
    policy->basis().evaluateStateAction(s, std::nullopt, a, 3, phi);
    double expected = 0.0;
    for (std::size_t i = 0; i < phi.size(); ++i) expected += phi[i] * policy->weights()[i];
    EXPECT_NEAR(q[a], expected, 1e-12);
  }
}

TEST(Policy, TiesGoToTheLowestActionIndex) {
  const double s[] = {4.0, 0.3};
  const Result<Policy> zero =
      Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, std::vector<double>(45, 0.0));
  EXPECT_EQ(zero->greedyAction(s).value(), Action::Forward);
  // Only the constant term: left and right tie above forward.
  std::vector<double> w(45, 0.0);
  w[15] = 2.0;
  w[30] = 2.0;
  const Result<Policy> tie = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, w);
  EXPECT_EQ(tie->greedyAction(s).value(), Action::Left);
}

TEST(Policy, RawSaStateIsNormalisedLikeTheMdpDefinesIt) {
  const Result<Policy> policy = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, randomWeights(45, 9));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> distance(0.0, 20.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 500; ++trial) {
    const double raw[] = {distance(rng), angle(rng)};
    const std::array<double, 2> x = saBasisInputs(raw[0], raw[1]);
    std::vector<double> phi(15);
    policy->basis().evaluateNormalised(x, std::nullopt, phi);
    int best = 0;
    double bestQ = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double q = 0.0;
      for (std::size_t j = 0; j < 15; ++j) q += policy->actionWeights(actionFromIndex(a))[j] * phi[j];
      if (q > bestQ) {
        best = a;
        bestQ = q;
      }
    }
    EXPECT_EQ(actionIndex(policy->greedyAction(raw).value()), best);
  }
}

TEST(Policy, AngleSignDecidesBetweenLeftAndRight) {
  // Q(left) = +a_g/pi, Q(right) = -a_g/pi, Q(forward) = 0: only the sign of a_g separates them.
  std::vector<double> w(45, 0.0);
  w[15 + 2] = 1.0;  // term 2 of the SA basis is x2 = a_g / pi (graded order: 1, x1, x2, ...)
  w[30 + 2] = -1.0;
  const Result<Policy> policy = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, w);
  const double onLeft[] = {5.0, 0.8};
  const double onRight[] = {5.0, -0.8};
  EXPECT_EQ(policy->greedyAction(onLeft).value(), Action::Left);
  EXPECT_EQ(policy->greedyAction(onRight).value(), Action::Right);
}

TEST(Policy, PreviousActionFeaturesReachTheOaPolicy) {
  std::vector<double> w(258, 0.0);
  w[86 * 1 + 84] = 1.0;  // left block, "previous was left"
  w[86 * 2 + 85] = 1.0;  // right block, "previous was right"
  const Result<Policy> policy = Policy::create(MdpKind::ObstacleAvoiding, oaBasisSpec(SensorSettings{}), 3, w);
  const double s[] = {2, 2, 2, 2, 2, 2};
  EXPECT_EQ(policy->greedyAction(s, Action::Left).value(), Action::Left);
  EXPECT_EQ(policy->greedyAction(s, Action::Right).value(), Action::Right);
  EXPECT_EQ(policy->greedyAction(s, std::nullopt).value(), Action::Forward);
}

TEST(Policy, CreateRejectsInconsistentDescriptions) {
  EXPECT_FALSE(Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, std::vector<double>(44, 0.0)).ok());
  EXPECT_FALSE(Policy::create(MdpKind::ObstacleAvoiding, saBasisSpec(), 3, std::vector<double>(45, 0.0)).ok());
  EXPECT_FALSE(Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 0, {}).ok());
  EXPECT_FALSE(Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 4, std::vector<double>(60, 0.0)).ok());
  std::vector<double> w(45, 0.0);
  w[7] = std::numeric_limits<double>::quiet_NaN();
  const Result<Policy> nan = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, w);
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.message().find("weight 7"), std::string::npos) << nan.message();
}

TEST(Policy, WrongInputCountOrAnEmptyPolicyIsAnErrorNotACrash) {
  const Result<Policy> policy = Policy::create(MdpKind::SubgoalApproaching, saBasisSpec(), 3, randomWeights(45, 3));
  const double three[] = {1.0, 2.0, 3.0};
  const Result<Action> wrongLength = policy->greedyAction(three);
  ASSERT_FALSE(wrongLength.ok());
  EXPECT_EQ(wrongLength.code(), ErrorCode::BadArgument);
  EXPECT_NE(wrongLength.message().find("got 3 raw inputs"), std::string::npos) << wrongLength.message();
  double q[3];
  EXPECT_FALSE(policy->qValues(three, std::nullopt, q).ok());
  const Result<Action> empty = Policy().greedyAction(three);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.message().find("empty"), std::string::npos) << empty.message();
}

}  // namespace
}  // namespace sgrl
