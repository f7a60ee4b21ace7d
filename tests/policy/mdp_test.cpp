// The MDP definitions against docs/conventions.md section 7 and paper Table 2, case by case.
// Expected values are computed here from the written formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sgrl/mdp.h"
#include "sgrl/sensors.h"

namespace sgrl {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SaMdp, BasisInputsKeepTheAngleSign) {
  const auto left = saBasisInputs(4.0, 1.0);
  const auto right = saBasisInputs(4.0, -1.0);
  EXPECT_DOUBLE_EQ(left[0], 0.4);
  EXPECT_DOUBLE_EQ(left[1], 1.0 / kPi);
  EXPECT_DOUBLE_EQ(right[1], -1.0 / kPi);
  EXPECT_DOUBLE_EQ(saBasisInputs(30.0, kPi)[0], 1.0);  // d~ = min(d / 10, 1)
  EXPECT_DOUBLE_EQ(saBasisInputs(30.0, -kPi)[1], -1.0);
  SaSettings wide;
  wide.distanceNorm = 20.0;
  EXPECT_DOUBLE_EQ(saBasisInputs(4.0, 0.0, wide)[0], 0.2);
}

TEST(SaMdp, RewardCasesOfSpec7) {
  const SaSettings s;                                   // d_n 1.5, d_norm 10, behind threshold pi/2
  EXPECT_DOUBLE_EQ(saReward(1.0, 0.3, s), 10.0);        // inside the tolerance
  EXPECT_DOUBLE_EQ(saReward(1.0, 3.0, s), 10.0);        // ... even when behind
  EXPECT_DOUBLE_EQ(saReward(4.0, 2.0, s), -2.0 / kPi);  // behind: -a~
  EXPECT_DOUBLE_EQ(saReward(4.0, -2.0, s), -2.0 / kPi);
  EXPECT_DOUBLE_EQ(saReward(4.0, 1.0, s), 1.0 - 0.4 - 1.0 / kPi);
  EXPECT_DOUBLE_EQ(saReward(4.0, -1.0, s), 1.0 - 0.4 - 1.0 / kPi);
  EXPECT_DOUBLE_EQ(saReward(4.0, kPi / 2, s), 1.0 - 0.4 - 0.5);     // at the threshold: not behind
  EXPECT_DOUBLE_EQ(saReward(25.0, 0.5, s), 1.0 - 1.0 - 0.5 / kPi);  // d~ saturates at 1
  EXPECT_DOUBLE_EQ(saReward(1.5, 0.0, s), 1.0 - 0.15);              // d_g < d_n is strict
  SaSettings narrow;
  narrow.behindThreshold = 1.0;
  EXPECT_DOUBLE_EQ(saReward(4.0, 1.2, narrow), -1.2 / kPi);
  EXPECT_TRUE(saReachedGoal(1.49));
  EXPECT_FALSE(saReachedGoal(1.5));
}

TEST(SaMdp, SignedAngleIsPositiveOnTheLeft) {
  EXPECT_NEAR(signedAngleTo(0.0, 0.0, 1.0), kPi / 2, 1e-15);
  EXPECT_NEAR(signedAngleTo(0.0, 0.0, -1.0), -kPi / 2, 1e-15);
  EXPECT_NEAR(signedAngleTo(kPi / 2, 1.0, 0.0), -kPi / 2, 1e-15);
  EXPECT_NEAR(signedAngleTo(kPi / 2, -1.0, 1.0), kPi / 4, 1e-15);
  EXPECT_NEAR(std::abs(signedAngleTo(0.0, -1.0, 0.0)), kPi, 1e-15);
  EXPECT_NEAR(std::abs(signedAngleTo(7.0 * kPi, 1.0, 0.0)), kPi, 1e-9);  // heading wraps
  EXPECT_NEAR(signedAngleTo(4.0 * kPi + 0.5, 0.0, 1.0), kPi / 2 - 0.5, 1e-9);
  EXPECT_EQ(signedAngleTo(1.0, 0.0, 0.0), 0.0);
}

TEST(OaMdp, BasisInputsAreReadingsOverRange) {
  const double readings[] = {5.0, 2.5, 0.1, 6.0, 1.0, 4.0};
  const auto x = oaBasisInputs(readings, SensorSettings{});
  EXPECT_DOUBLE_EQ(x[0], 1.0);
  EXPECT_DOUBLE_EQ(x[1], 0.5);
  EXPECT_DOUBLE_EQ(x[2], 0.02);
  EXPECT_DOUBLE_EQ(x[3], 1.0);  // clamped
  EXPECT_DOUBLE_EQ(x[4], 0.2);
  EXPECT_DOUBLE_EQ(x[5], 0.8);
}

double table2(double dSafe, double p, double m) { return -p * (dSafe - m); }

TEST(OaMdp, ComparativeRewardRow1BrakeDistance) {
  const double r[] = {3.0, 0.45, 4.0, 1.0, 2.0, 5.0};  // S_min 0.45 < D_ur 0.5
  EXPECT_DOUBLE_EQ(oaComparativeReward(r), -4.0);
}

TEST(OaMdp, ComparativeRewardRow2Safe) {
  const double clear[] = {1.6, 2.0, 5.0, 5.0, 3.0, 1.51};
  EXPECT_DOUBLE_EQ(oaComparativeReward(clear), 0.0);
  const double atSafe[] = {1.5, 2.0, 5.0, 5.0, 3.0, 1.5};  // S_min == D_sa: 0 (see mdp.h)
  EXPECT_DOUBLE_EQ(oaComparativeReward(atSafe), 0.0);
}

TEST(OaMdp, ComparativeRewardRow3SidesDiffer) {
  const double r[] = {2.0, 1.0, 4.0, 1.2, 5.0, 3.0};  // S_l1 = 1.0, S_r1 = 1.2
  EXPECT_DOUBLE_EQ(oaComparativeReward(r), table2(1.5, 0.9, 1.0));
}

TEST(OaMdp, ComparativeRewardRow4FirstMinimaTie) {
  const double r[] = {2.0, 1.0, 4.0, 1.3, 5.0, 1.0};  // S_l1 = S_r1 = 1.0; S_l2 = 2.0, S_r2 = 1.3
  EXPECT_DOUBLE_EQ(oaComparativeReward(r), table2(1.5, 0.9, 1.3));
}

TEST(OaMdp, ComparativeRewardRow5AllTieButThird) {
  // S_l = (1, 2, 4), S_r = (1, 2, 3): first and second minima tie; row 5 uses min(S_l3, S_r3) = 3,
  // which is beyond D_sa, so the literal formula gives a positive reward.
  const double r[] = {4.0, 1.0, 2.0, 2.0, 3.0, 1.0};
  EXPECT_DOUBLE_EQ(oaComparativeReward(r), table2(1.5, 0.9, 3.0));
  EXPECT_GT(oaComparativeReward(r), 0.0);
}

TEST(OaMdp, ComparativeRewardConditionsAreCheckedInOrder) {
  // Sides differ (row 3 would apply) but the brake distance is violated: row 1 wins.
  const double r[] = {0.3, 1.0, 4.0, 1.2, 5.0, 3.0};
  EXPECT_DOUBLE_EQ(oaComparativeReward(r), -4.0);
  // Equal within the tolerance counts as a tie.
  const double nearTie[] = {1.0, 2.0, 5.0, 1.0 + 1e-12, 1.3, 5.0};
  EXPECT_DOUBLE_EQ(oaComparativeReward(nearTie), table2(1.5, 0.9, 1.3));
  // Parameters are honoured.
  OaSettings s;
  s.comparativeScale = 0.5;
  ArbitrationSettings zone;  // the home of D_sa
  zone.safeDistance = 2.0;
  s.brakeDistance = 0.2;
  const double r3[] = {2.5, 0.3, 4.0, 1.2, 5.0, 3.0};
  EXPECT_DOUBLE_EQ(oaComparativeReward(r3, s, zone), table2(2.0, 0.5, 0.3));
}

TEST(OaMdp, ConciseRewardAndActionChangePenalty) {
  const double r[] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  const OaSettings def = OaSettings::defaults();
  EXPECT_DOUBLE_EQ(oaReward(r, true, Action::Forward, Action::Forward, def), -4.0);
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Forward, Action::Forward, def), 0.0);
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Left, Action::Forward, def), -0.1);
  EXPECT_DOUBLE_EQ(oaReward(r, true, Action::Right, Action::Left, def), -4.1);
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Left, std::nullopt, def), 0.0);
  OaSettings noPenalty = def;
  noPenalty.actionChangePenalty = false;
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Left, Action::Forward, noPenalty), 0.0);
  const OaSettings paper = OaSettings::paper();
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Right, Action::Forward, paper), -0.2);
  EXPECT_FALSE(paper.previousActionFeatures);
}

TEST(OaMdp, ComparativeRewardInTheFullReward) {
  const OaSettings comparative = OaSettings::defaults(OaRewardKind::ComparativeValue);
  const double r[] = {2.0, 1.0, 4.0, 1.2, 5.0, 3.0};
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Forward, Action::Forward, comparative), table2(1.5, 0.9, 1.0));
  EXPECT_DOUBLE_EQ(oaReward(r, false, Action::Left, Action::Forward, comparative), table2(1.5, 0.9, 1.0) - 0.1);
  EXPECT_DOUBLE_EQ(oaReward(r, true, Action::Forward, Action::Forward, comparative), -4.0);
}

TEST(OaMdp, BasisSpecVariants) {
  const BasisSpec def = oaBasisSpec(SensorSettings{});
  EXPECT_EQ(def.order, 3);
  ASSERT_EQ(def.inputs.size(), 6u);
  EXPECT_EQ(def.inputs[0].scale, 5.0);
  EXPECT_EQ(def.extras.size(), 2u);
  EXPECT_TRUE(oaBasisSpec(SensorSettings{}, OaSettings::paper()).extras.empty());
  const BasisSpec sa = saBasisSpec();
  EXPECT_EQ(sa.order, 4);
  EXPECT_EQ(sa.inputs[0].scale, 10.0);
  EXPECT_EQ(sa.inputs[1].scale, kPi);
  EXPECT_EQ(sa.inputs[1].min, -1.0);  // signed angle
}

TEST(Arbitration, OaActsBelowTheSafeDistance) {
  const double near[] = {5.0, 5.0, 1.4, 5.0, 5.0, 5.0};
  const double clear[] = {5.0, 5.0, 1.5, 5.0, 2.0, 5.0};
  EXPECT_EQ(chooseMdp(near), MdpKind::ObstacleAvoiding);
  EXPECT_EQ(chooseMdp(clear), MdpKind::SubgoalApproaching);
  ArbitrationSettings wide;
  wide.safeDistance = 2.5;
  EXPECT_EQ(chooseMdp(clear, wide), MdpKind::ObstacleAvoiding);
}

TEST(Arbitration, OaThatActsKeepsActingWithinTheReleaseMargin) {
  ArbitrationSettings settings;
  settings.safeDistance = 1.5;
  settings.releaseMargin = 0.5;
  const double inBand[] = {5.0, 1.8, 5.0, 5.0, 5.0, 5.0};  // D_sa <= S_min < D_sa + margin
  const double beyond[] = {5.0, 2.0, 5.0, 5.0, 5.0, 5.0};  // S_min = D_sa + margin: released
  EXPECT_EQ(chooseMdp(inBand, settings, MdpKind::SubgoalApproaching), MdpKind::SubgoalApproaching);
  EXPECT_EQ(chooseMdp(inBand, settings, MdpKind::ObstacleAvoiding), MdpKind::ObstacleAvoiding);
  EXPECT_EQ(chooseMdp(beyond, settings, MdpKind::ObstacleAvoiding), MdpKind::SubgoalApproaching);
  settings.releaseMargin = 0.0;  // the paper's rule
  EXPECT_EQ(chooseMdp(inBand, settings, MdpKind::ObstacleAvoiding), MdpKind::SubgoalApproaching);
  settings.releaseMargin = -0.1;
  EXPECT_FALSE(settings.validate().ok());
  EXPECT_NE(settings.validate().message().find("releaseMargin"), std::string::npos);
}

TEST(Arbitration, Tolerances) {
  EXPECT_EQ(subgoalToleranceFor(false), 1.5);
  EXPECT_EQ(subgoalToleranceFor(true), 0.5);
  EXPECT_TRUE(subgoalReached(1.2, false));
  EXPECT_FALSE(subgoalReached(1.2, true));
  EXPECT_TRUE(subgoalReached(0.4, true));
}

TEST(MdpNames, RoundTrip) {
  const Result<MdpKind> kind = parseMdpKind("oa");
  ASSERT_TRUE(kind.ok());
  EXPECT_EQ(*kind, MdpKind::ObstacleAvoiding);
  EXPECT_STREQ(mdpKindName(MdpKind::SubgoalApproaching), "sa");
  const Result<MdpKind> upperCase = parseMdpKind("SA");
  ASSERT_FALSE(upperCase.ok());
  EXPECT_EQ(upperCase.code(), ErrorCode::BadArgument);
  EXPECT_EQ(upperCase.message(), "unknown MDP kind \"SA\"; expected \"sa\" or \"oa\"");
  const Result<OaRewardKind> reward = parseOaRewardKind("comparative");
  ASSERT_TRUE(reward.ok());
  EXPECT_EQ(*reward, OaRewardKind::ComparativeValue);
  EXPECT_EQ(parseOaRewardKind("dense").message(),
            "unknown OA reward kind \"dense\"; expected \"concise\" or \"comparative\"");
  EXPECT_STREQ(oaRewardKindName(OaRewardKind::Concise), "concise");
}

}  // namespace
}  // namespace sgrl
