// Sample collection (conventions 8.5): determinism, episode restarts, the action hold, terminal
// flags and rewards, checked against independent geometry and the MDP definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "sgrl/sensors.h"
#include "train/random_map.h"
#include "train/sampler.h"
#include "train_oracles.h"

namespace sgrl::tools {
namespace {

Grid testMap() {
  Result<Grid> map = randomObstacleMap({30, 30, 0.05}, 7);
  EXPECT_TRUE(map.ok());
  return *map;
}

SamplingSettings smallSettings(std::size_t samples) {
  SamplingSettings settings;
  settings.sampleCount = samples;
  return settings;
}

bool samePose(const RobotPose& a, const RobotPose& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

bool sameOa(const OaTransition& a, const OaTransition& b) {
  return a.state == b.state && a.next == b.next && a.previousAction == b.previousAction && a.action == b.action &&
         a.reward == b.reward && a.terminal == b.terminal && a.end == b.end && a.episode == b.episode &&
         samePose(a.from, b.from) && samePose(a.to, b.to);
}

TEST(Sampler, SameSeedGivesIdenticalSamplesAndOtherSeedsDiffer) {
  const Grid map = testMap();
  const auto a = sampleOa(map, smallSettings(3000), 11);
  const auto b = sampleOa(map, smallSettings(3000), 11);
  const auto c = sampleOa(map, smallSettings(3000), 12);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_EQ(a->transitions.size(), 3000u);
  ASSERT_EQ(b->transitions.size(), 3000u);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < 3000; ++i) {
    EXPECT_TRUE(sameOa(a->transitions[i], b->transitions[i])) << "transition " << i;
    differing += sameOa(a->transitions[i], c->transitions[i]) ? 0 : 1;
  }
  EXPECT_GT(differing, 2900u);

  const auto sa1 = sampleSa(map, smallSettings(2000), 5);
  const auto sa2 = sampleSa(map, smallSettings(2000), 5);
  ASSERT_TRUE(sa1.ok() && sa2.ok());
  for (std::size_t i = 0; i < 2000; ++i) {
    const SaTransition& x = sa1->transitions[i];
    const SaTransition& y = sa2->transitions[i];
    EXPECT_TRUE(x.distance == y.distance && x.angle == y.angle && x.action == y.action && x.reward == y.reward &&
                x.terminal == y.terminal && samePose(x.to, y.to));
  }
}

TEST(Sampler, CollisionsAndLeavingTheMapAreTerminalAndRestartElsewhere) {
  const Grid map = testMap();
  const SamplingSettings settings = smallSettings(6000);
  const auto samples = sampleOa(map, settings, 3);
  ASSERT_TRUE(samples.ok());
  const auto& ts = samples->transitions;
  const double r = settings.robot.radius;
  std::size_t collisions = 0, left = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const OaTransition& t = ts[i];
    const Vec2 to{t.to.x, t.to.y};
    const double gap = test::clearance(map, to);
    // Independent geometry agrees with the terminal flag (away from float noise).
    if (t.terminal) {
      EXPECT_LT(gap, r + 1e-4) << i;
    } else {
      EXPECT_GT(gap, r - 1e-4) << i;
    }
    EXPECT_EQ(t.terminal, t.end == EpisodeEnd::Collision || t.end == EpisodeEnd::LeftMap);
    if (t.end == EpisodeEnd::LeftMap) {
      ++left;
      const double outside = std::min({to.x, to.y, map.width() - to.x, map.height() - to.y});
      EXPECT_LT(outside, r + 1e-4) << "left the map far from its edge at " << i;
    }
    if (t.end == EpisodeEnd::Collision) ++collisions;
    // Every start pose is free.
    EXPECT_GT(test::clearance(map, {t.from.x, t.from.y}), r - 1e-4) << i;
    if (i + 1 == ts.size()) break;
    const OaTransition& n = ts[i + 1];
    if (t.end != EpisodeEnd::None) {
      EXPECT_EQ(n.episode, t.episode + 1) << i;
    } else {
      EXPECT_EQ(n.episode, t.episode);
      EXPECT_TRUE(samePose(n.from, t.to)) << i;
      EXPECT_EQ(n.state, t.next) << i;
      EXPECT_EQ(n.previousAction, t.action) << i;
    }
  }
  EXPECT_GT(collisions, 0u);
  EXPECT_GT(left, 0u);
  EXPECT_EQ(collisions, samples->stats.collisions);
  EXPECT_EQ(left, samples->stats.leftMap);
}

TEST(Sampler, ActionsAreRedrawnEveryTwoDecisions) {
  const Grid map = testMap();
  const auto samples = sampleOa(map, smallSettings(6000), 9);
  ASSERT_TRUE(samples.ok());
  const auto& ts = samples->transitions;
  std::size_t redraws = 0, changedAtRedraw = 0;
  std::map<int, std::size_t> counts;
  int indexInEpisode = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (i > 0 && ts[i].episode != ts[i - 1].episode) indexInEpisode = 0;
    ++counts[actionIndex(ts[i].action)];
    if (indexInEpisode % 2 == 1) {
      EXPECT_EQ(ts[i].action, ts[i - 1].action) << "action changed inside its 1 s hold at " << i;
    } else if (indexInEpisode > 0) {
      ++redraws;
      changedAtRedraw += ts[i].action != ts[i - 1].action ? 1 : 0;
    }
    ++indexInEpisode;
  }
  // A uniform redraw over three actions changes the action 2/3 of the time.
  const double changeRate = static_cast<double>(changedAtRedraw) / static_cast<double>(redraws);
  EXPECT_NEAR(changeRate, 2.0 / 3.0, 0.05);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(static_cast<double>(counts[a]) / ts.size(), 1.0 / 3.0, 0.05);
}

TEST(Sampler, OaRewardsFollowTheMdp) {
  const Grid map = testMap();
  SamplingSettings settings = smallSettings(4000);
  settings.oa = OaSettings::defaults(OaRewardKind::Concise);
  settings.oa.actionChangePenalty = true;
  const auto samples = sampleOa(map, settings, 4);
  ASSERT_TRUE(samples.ok());
  for (const OaTransition& t : samples->transitions) {
    const double expected = (t.terminal ? -4.0 : 0.0) - (t.action != t.previousAction ? 0.1 : 0.0);
    EXPECT_DOUBLE_EQ(t.reward, expected);
    for (double s : t.next) EXPECT_TRUE(s >= 0.0 && s <= 5.0);
  }
}

TEST(Sampler, SaSubgoalsAreTwoToTenAwayAndReachingOneIsTerminal) {
  const Grid map = testMap();
  const auto samples = sampleSa(map, smallSettings(8000), 21);
  ASSERT_TRUE(samples.ok());
  const auto& ts = samples->transitions;
  std::size_t reached = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const SaTransition& t = ts[i];
    EXPECT_NEAR(t.distance, std::hypot(t.subgoal.x - t.from.x, t.subgoal.y - t.from.y), 1e-12);
    EXPECT_NEAR(t.nextDistance, std::hypot(t.subgoal.x - t.to.x, t.subgoal.y - t.to.y), 1e-12);
    const bool firstOfSubgoal = i == 0 || ts[i - 1].end != EpisodeEnd::None;
    if (firstOfSubgoal) {
      EXPECT_GE(t.distance, 2.0 - 1e-9) << i;
      EXPECT_LE(t.distance, 10.0 + 1e-9) << i;
    }
    EXPECT_TRUE(map.free(map.worldToCell(t.subgoal).x, map.worldToCell(t.subgoal).y));
    if (t.end == EpisodeEnd::SubgoalReached) {
      ++reached;
      EXPECT_TRUE(t.terminal);
      EXPECT_LT(t.nextDistance, 1.5);
      EXPECT_DOUBLE_EQ(t.reward, 10.0);
    } else {
      EXPECT_EQ(t.reward, saReward(t.nextDistance, t.nextAngle));
      if (t.end == EpisodeEnd::None) {
        EXPECT_GE(t.nextDistance, 1.5);
      }
    }
    // The signed angle: positive when the subgoal is on the left (cross product > 0).
    const double cross =
        std::cos(t.from.theta) * (t.subgoal.y - t.from.y) - std::sin(t.from.theta) * (t.subgoal.x - t.from.x);
    if (std::abs(cross) > 1e-6) {
      EXPECT_EQ(t.angle > 0.0, cross > 0.0) << i;
    }
  }
  EXPECT_GT(reached, 0u);
  EXPECT_EQ(reached, samples->stats.subgoalsReached);
}

TEST(Sampler, AMapWithoutRoomIsAnError) {
  Grid full(10, 10);
  full.setBlocked(CellRect{0, 0, 10, 10});
  const auto samples = sampleOa(full, smallSettings(10), 1);
  ASSERT_FALSE(samples.ok());
  EXPECT_NE(samples.message().find("start pose"), std::string::npos);
  SamplingSettings bad = smallSettings(10);
  bad.decisionsPerAction = 0;
  EXPECT_FALSE(sampleOa(testMap(), bad, 1).ok());
}

TEST(Sampler, SampleSetsCarryTerminalFlagsAndPreviousActions) {
  const Grid map = testMap();
  const auto samples = sampleOa(map, smallSettings(1000), 2);
  ASSERT_TRUE(samples.ok());
  const Result<Basis> basis = Basis::create(oaBasisSpec(SensorSettings{}));
  ASSERT_TRUE(basis.ok());
  const auto set = toSampleSet(*basis, samples->transitions);
  ASSERT_TRUE(set.ok());
  ASSERT_EQ(set->size(), 1000u);
  const std::size_t k = basis->stateFeatureCount();
  ASSERT_EQ(k, 86u);
  for (std::size_t i = 0; i < set->size(); ++i) {
    const OaTransition& t = samples->transitions[i];
    EXPECT_EQ(set->terminal(i), t.terminal);
    // The two indicators (last features) encode the previous action of s and of s'.
    EXPECT_EQ(set->stateFeatures(i)[k - 2], t.previousAction == Action::Left ? 1.0f : 0.0f);
    EXPECT_EQ(set->stateFeatures(i)[k - 1], t.previousAction == Action::Right ? 1.0f : 0.0f);
    if (!t.terminal) {
      EXPECT_EQ(set->nextFeatures(i)[k - 2], t.action == Action::Left ? 1.0f : 0.0f);
    }
  }
}

}  // namespace
}  // namespace sgrl::tools
