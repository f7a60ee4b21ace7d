// Determinism of building, serializing and baking, and the policies stored in an asset
// against the policy files they came from (read here with the JSON reader, not the baker).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "nav_test_support.h"
#include "test_paths.h"
#include "train/policy_json.h"

namespace sgrl::test {
namespace {

TEST(NavAssetDeterminism, BuildingAndSerializingTwiceGivesIdenticalBytes) {
  for (NavGraphKind kind : {NavGraphKind::Simple, NavGraphKind::TwoLevel, NavGraphKind::Hierarchy}) {
    const nav::Bytes a = smallAssetBytes(kind, HierarchySearch::Automatic, 40);
    const nav::Bytes b = smallAssetBytes(kind, HierarchySearch::Automatic, 40);
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, b) << navGraphKindName(kind);
    // And the built asset serializes the same way twice.
    const NavAsset asset = buildOrFail(makeInput(roomsGrid(40), kind));
    EXPECT_EQ(asset.serialize(), asset.serialize());
    EXPECT_EQ(asset.serialize(), a);
  }
}

TEST(NavAssetDeterminism, BakingTheSameMapTwiceGivesIdenticalBytes) {
  tools::BakeOptions options;
  options.mapPath = sourcePath("samples/office/office.tmj");
  Result<tools::BakeOutput> first = tools::bakeLevel(options);
  ASSERT_TRUE(first.ok()) << first.message();
  Result<tools::BakeOutput> second = tools::bakeLevel(options);
  ASSERT_TRUE(second.ok()) << second.message();
  ASSERT_GT(first->bytes.size(), 1000u);
  EXPECT_EQ(first->bytes, second->bytes);
  // The asset in the output is the loaded file: it serializes back to the same bytes.
  EXPECT_EQ(first->asset.serialize(), first->bytes);
  EXPECT_FALSE(first->asset.sections().empty());
}

struct PolicyCase {
  MdpKind mdp;
  const char* file;
};

void expectSamePolicy(const Policy& loaded, const Policy& json) {
  EXPECT_EQ(loaded.mdp(), json.mdp());
  EXPECT_EQ(loaded.actionCount(), json.actionCount());
  EXPECT_EQ(loaded.basisSpec(), json.basisSpec());
  ASSERT_EQ(loaded.weights().size(), json.weights().size());
  ASSERT_FALSE(json.weights().empty());
  EXPECT_EQ(std::memcmp(loaded.weights().data(), json.weights().data(), json.weights().size() * sizeof(double)), 0)
      << "weights are not bit-identical";
}

TEST(NavAssetPolicies, LoadedPoliciesEqualThePolicyFilesAndActTheSame) {
  Result<tools::PolicyFile> saFile = tools::readPolicyJson(sourcePath("samples/policies/sa.json"));
  ASSERT_TRUE(saFile.ok()) << saFile.message();
  Result<tools::PolicyFile> oaFile = tools::readPolicyJson(sourcePath("samples/policies/oa.json"));
  ASSERT_TRUE(oaFile.ok()) << oaFile.message();

  // Policies given to the asset through the baker's file reader, not the bundled copy.
  Result<NavPolicy> sa = tools::loadNavPolicy(sourcePath("samples/policies/sa.json"), MdpKind::SubgoalApproaching);
  ASSERT_TRUE(sa.ok()) << sa.message();
  Result<NavPolicy> oa = tools::loadNavPolicy(sourcePath("samples/policies/oa.json"), MdpKind::ObstacleAvoiding);
  ASSERT_TRUE(oa.ok()) << oa.message();
  NavAssetInput input = makeInput(roomsGrid(20), NavGraphKind::Simple);
  input.sa = *sa;
  input.oa = *oa;
  const nav::Bytes bytes = buildOrFail(std::move(input)).serialize();
  Result<NavAsset> loaded = loadBytes(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.message();

  const Policy& saLoaded = loaded->saPolicy().policy;
  const Policy& oaLoaded = loaded->oaPolicy().policy;
  expectSamePolicy(saLoaded, saFile->policy);
  expectSamePolicy(oaLoaded, oaFile->policy);

  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> distance(0.0, 15.0), angle(-std::numbers::pi, std::numbers::pi),
      reading(0.05, 5.0);
  std::uniform_int_distribution<int> previous(-1, 2);
  int saActions[3] = {0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const double state[2] = {distance(rng), angle(rng)};
    const int a = actionIndex(saLoaded.greedyAction(state).value());
    ASSERT_EQ(a, actionIndex(saFile->policy.greedyAction(state).value()))
        << "SA state " << state[0] << ", " << state[1];
    ASSERT_TRUE(a >= 0 && a < 3);
    ++saActions[a];
  }
  int oaActions[3] = {0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    double readings[6];
    for (double& r : readings) r = reading(rng);
    const int prevIndex = previous(rng);  // -1: no previous action
    const std::optional<Action> prev = prevIndex < 0 ? std::nullopt : std::optional<Action>(actionFromIndex(prevIndex));
    const int a = actionIndex(oaLoaded.greedyAction(readings, prev).value());
    ASSERT_EQ(a, actionIndex(oaFile->policy.greedyAction(readings, prev).value())) << "OA state " << i;
    ASSERT_TRUE(a >= 0 && a < 3);
    ++oaActions[a];
  }
  // The states are varied enough to reach more than one action of each policy.
  EXPECT_GE((saActions[0] > 0) + (saActions[1] > 0) + (saActions[2] > 0), 2);
  EXPECT_GE((oaActions[0] > 0) + (oaActions[1] > 0) + (oaActions[2] > 0), 2);

  // Training details survive, as JSON text.
  const auto value = [](const NavPolicy& p, const std::string& key) {
    for (const NavTextField& f : p.training)
      if (f.key == key) return f.value;
    return std::string();
  };
  ASSERT_TRUE(saFile->training.has_value());
  ASSERT_TRUE(oaFile->training.has_value());
  EXPECT_EQ(value(loaded->saPolicy(), "seed"), std::to_string(saFile->training->seed));
  EXPECT_EQ(value(loaded->saPolicy(), "samples"), std::to_string(saFile->training->samples));
  EXPECT_EQ(value(loaded->oaPolicy(), "seed"), std::to_string(oaFile->training->seed));
  EXPECT_EQ(value(loaded->oaPolicy(), "samples"), std::to_string(oaFile->training->samples));
  EXPECT_EQ(value(loaded->saPolicy(), "samples"), "240000");  // samples/policies/README.md
  EXPECT_EQ(loaded->saPolicy().training, sa->training);
  EXPECT_EQ(loaded->oaPolicy().training, oa->training);
}

// The bundled policies are the files' policies too.
TEST(NavAssetPolicies, BundledPoliciesAreThePolicyFiles) {
  Result<tools::PolicyFile> saFile = tools::readPolicyJson(sourcePath("samples/policies/sa.json"));
  ASSERT_TRUE(saFile.ok()) << saFile.message();
  const NavPolicy bundled = bundledPolicy(MdpKind::SubgoalApproaching);
  expectSamePolicy(bundled.policy, saFile->policy);
}

}  // namespace
}  // namespace sgrl::test
