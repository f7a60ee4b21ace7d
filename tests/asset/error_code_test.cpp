// Loader failures carry a machine-readable ErrorCode beside the message: what a C caller
// or an engine branches on without parsing text.
#include <gtest/gtest.h>

#include <fstream>

#include "nav_test_support.h"
#include "sgrl/nav_asset.h"
#include "test_paths.h"

namespace sgrl::test {
namespace {

TEST(NavAssetErrorCodes, DamagedBytesAreBadAsset) {
  const std::vector<std::uint8_t> garbage(200, 0x5A);
  Result<NavAsset> loaded = NavAsset::load(garbage.data(), garbage.size(), "garbage.nav");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::BadAsset) << loaded.message();
  EXPECT_STREQ(errorCodeName(loaded.code()), "bad asset");
}

TEST(NavAssetErrorCodes, AFileThatCannotBeReadIsIo) {
  const std::string dir = scratchDir("nav_error_codes");
  Result<NavAsset> missing = NavAsset::loadFile(dir + "/absent.nav");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.code(), ErrorCode::Io) << missing.message();
  Result<NavAsset> folder = NavAsset::loadFile(dir);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.code(), ErrorCode::Io) << folder.message();
}

TEST(NavAssetErrorCodes, NullBytesAreABadArgument) {
  Result<NavAsset> loaded = NavAsset::load(nullptr, 64, "null");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.code(), ErrorCode::BadArgument) << loaded.message();
}

TEST(NavAssetErrorCodes, ATruncatedRealAssetIsBadAsset) {
  NavAssetInput input = makeInput(Grid(12, 12), NavGraphKind::Simple, noAlertCells(), HierarchySearch::Automatic);
  Result<NavAsset> built = NavAsset::build(std::move(input));
  ASSERT_TRUE(built.ok()) << built.message();
  const std::vector<std::uint8_t> bytes = built->serialize();
  for (std::size_t size : {std::size_t{0}, std::size_t{63}, bytes.size() / 2, bytes.size() - 1}) {
    Result<NavAsset> loaded = NavAsset::load(bytes.data(), size, "truncated.nav");
    ASSERT_FALSE(loaded.ok()) << size;
    EXPECT_EQ(loaded.code(), ErrorCode::BadAsset) << size << ": " << loaded.message();
  }
}

}  // namespace
}  // namespace sgrl::test
