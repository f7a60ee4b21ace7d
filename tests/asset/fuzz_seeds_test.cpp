// The fuzz seeds of tests/fuzz/corpus/nav_asset/ (seed-*.nav): small real assets of
// every graph kind. This test checks the committed seeds load; with
// SGRL_WRITE_NAV_SEEDS=<folder> set it (re)writes them there instead:
//   SGRL_WRITE_NAV_SEEDS=tests/fuzz/corpus/nav_asset build/bin/test_asset --gtest_filter='NavFuzzSeeds.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "nav_test_support.h"
#include "test_paths.h"

namespace sgrl::test {
namespace {

struct Seed {
  std::string name;
  nav::Bytes bytes;
  NavGraphKind kind;
  HierarchySearch search;  // expected search of a hierarchy
};

NavAsset seedAsset(int side, NavGraphKind kind, HierarchySearch search, AlertSettings alert = noAlertCells()) {
  NavAssetInput input = makeInput(roomsGrid(side), kind, alert, search);
  input.bakeInfo = {{"tool", "\"fuzz seed\""}, {"side", std::to_string(side)}};
  return buildOrFail(std::move(input));
}

std::vector<Seed> makeSeeds() {
  std::vector<Seed> seeds;
  const auto add = [&](const std::string& name, const NavAsset& asset,
                       HierarchySearch search = HierarchySearch::Automatic) {
    seeds.push_back({name, asset.serialize(), asset.graphKind(), search});
  };
  add("simple-16", seedAsset(16, NavGraphKind::Simple, HierarchySearch::Automatic));
  add("two-level-24", seedAsset(24, NavGraphKind::TwoLevel, HierarchySearch::Automatic));
  add("hierarchy-table-22", seedAsset(22, NavGraphKind::Hierarchy, HierarchySearch::DistanceTable),
      HierarchySearch::DistanceTable);
  add("hierarchy-contraction-32", seedAsset(32, NavGraphKind::Hierarchy, HierarchySearch::Hierarchy),
      HierarchySearch::Hierarchy);
  add("hierarchy-two-level-20", seedAsset(20, NavGraphKind::Hierarchy, HierarchySearch::TwoLevel),
      HierarchySearch::TwoLevel);
  // Alert cells (threshold 1.2 cells) and a non-unit cell size with an origin.
  {
    NavAssetInput input = makeInput(roomsGrid(24), NavGraphKind::TwoLevel, AlertSettings{0.25, 0.05});
    input.grid.setCellSize(0.25);
    input.grid.setOrigin({-3.0, 1.5});
    add("alert-cells-24", buildOrFail(std::move(input)));
  }
  // The face clearance rule: an ACLR section before ALRT, and alert cells of that rule.
  {
    AlertSettings faces{0.25, 0.05};
    faces.clearance = ClearanceRule::CellFaces;
    NavAssetInput input = makeInput(roomsGrid(24), NavGraphKind::Simple, faces);
    input.grid.setCellSize(0.25);
    add("alert-faces-24", buildOrFail(std::move(input)));
  }
  // An unknown optional section, which the loader skips.
  {
    const NavAsset asset = seedAsset(16, NavGraphKind::Simple, HierarchySearch::Automatic);
    seeds.push_back({"optional-section-16", nav::insertSection(asset.serialize(), 3, "XTRA", false, nav::Bytes(40, 7)),
                     NavGraphKind::Simple, HierarchySearch::Automatic});
  }
  return seeds;
}

TEST(NavFuzzSeeds, CommittedSeedsLoad) {
  const char* out = std::getenv("SGRL_WRITE_NAV_SEEDS");
  const std::vector<Seed> seeds = makeSeeds();
  ASSERT_FALSE(::testing::Test::HasFailure());
  for (const Seed& seed : seeds) {
    EXPECT_LT(seed.bytes.size(), 64u * 1024) << seed.name;
    Result<NavAsset> loaded = loadBytes(seed.bytes, seed.name);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    EXPECT_EQ(loaded->graphKind(), seed.kind) << seed.name;
    if (seed.kind == NavGraphKind::Hierarchy) {
      EXPECT_EQ(loaded->hierarchy()->search(), seed.search) << seed.name;
      if (seed.search == HierarchySearch::Hierarchy) {
        EXPECT_GT(loaded->hierarchy()->shortcutCount(), 0u) << seed.name;
      }
    }
  }
  if (out != nullptr) {
    std::filesystem::create_directories(out);
    for (const Seed& seed : seeds) {
      std::ofstream file(std::filesystem::path(out) / ("seed-" + seed.name + ".nav"), std::ios::binary);
      file.write(reinterpret_cast<const char*>(seed.bytes.data()), static_cast<std::streamsize>(seed.bytes.size()));
      ASSERT_TRUE(file.good()) << seed.name;
    }
    return;
  }
  const std::filesystem::path corpus = sourcePath("tests/fuzz/corpus/nav_asset");
  ASSERT_TRUE(std::filesystem::is_directory(corpus)) << corpus;
  int found = 0;
  for (const Seed& seed : seeds) {
    const std::filesystem::path path = corpus / ("seed-" + seed.name + ".nav");
    if (!std::filesystem::exists(path)) continue;
    ++found;
    Result<NavAsset> loaded = NavAsset::loadFile(path.string());
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.message());
  }
  EXPECT_EQ(found, static_cast<int>(seeds.size())) << "regenerate the seeds (see the top of this file)";
}

}  // namespace
}  // namespace sgrl::test
