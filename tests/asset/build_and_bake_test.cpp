// NavAsset::build's input checks, and bakeLevel: cell sizes, units, a ROS map's metres
// and origin, provenance without absolute paths.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "import/import_map.h"
#include "nav_test_support.h"
#include "test_paths.h"

namespace sgrl::test {
namespace {

std::string buildError(NavAssetInput input) {
  Result<NavAsset> built = NavAsset::build(std::move(input));
  return built.ok() ? std::string("(built)") : built.message();
}

TEST(NavAssetBuild, RejectsAnEmptyGrid) {
  EXPECT_NE(buildError(makeInput(Grid{}, NavGraphKind::Simple)).find("NavAssetInput.grid"), std::string::npos);
  EXPECT_NE(buildError(makeInput(Grid(0, 5), NavGraphKind::Simple)).find("no cells"), std::string::npos);
}

TEST(NavAssetBuild, RejectsBadAlertSettings) {
  const std::string negative = buildError(makeInput(roomsGrid(20), NavGraphKind::Simple, AlertSettings{-0.5, 0.2}));
  EXPECT_NE(negative.find("robotRadius"), std::string::npos) << negative;
  EXPECT_NE(negative.find("-0.5"), std::string::npos) << negative;
  const std::string zero = buildError(makeInput(roomsGrid(20), NavGraphKind::Simple, AlertSettings{0.0, 0.2}));
  EXPECT_NE(zero.find("robotRadius"), std::string::npos) << zero;
  const std::string safety = buildError(makeInput(roomsGrid(20), NavGraphKind::Simple, AlertSettings{0.3, -1.0}));
  EXPECT_NE(safety.find("safetyDistance"), std::string::npos) << safety;
  const std::string nan = buildError(
      makeInput(roomsGrid(20), NavGraphKind::Simple, AlertSettings{std::numeric_limits<double>::quiet_NaN(), 0.2}));
  EXPECT_NE(nan.find("robotRadius"), std::string::npos) << nan;
}

TEST(NavAssetBuild, ARobotTooLargeForEveryCellNamesTheLargestDistance) {
  // An open 9 x 9 room inside walls: the centre is 5 cells from the nearest wall cell.
  Grid grid(11, 11);
  for (int i = 0; i < 11; ++i) {
    grid.setBlocked(i, 0);
    grid.setBlocked(i, 10);
    grid.setBlocked(0, i);
    grid.setBlocked(10, i);
  }
  const DistanceMap truth = DistanceMap::build(grid).value();
  const double largest = truth.maxDistance();
  ASSERT_GT(largest, 3.0);
  const std::string message = buildError(makeInput(grid, NavGraphKind::Simple, AlertSettings{largest, 1.0}));
  EXPECT_NE(message.find("leaves no free cell"), std::string::npos) << message;
  char text[32];
  std::snprintf(text, sizeof text, "%g", largest);
  EXPECT_NE(message.find("largest distance"), std::string::npos) << message;
  EXPECT_NE(message.find(std::string(" ") + text + " "), std::string::npos) << message;
  // Just below the largest distance it builds.
  EXPECT_EQ(buildError(makeInput(grid, NavGraphKind::Simple, AlertSettings{largest - 2.1, 2.0})), "(built)");
}

TEST(NavAssetBuild, RejectsAPolicyOfTheWrongKind) {
  NavAssetInput swapped = makeInput(roomsGrid(20), NavGraphKind::Simple);
  std::swap(swapped.sa, swapped.oa);
  EXPECT_NE(buildError(swapped).find("NavAssetInput.sa"), std::string::npos);
  NavAssetInput wrongOa = makeInput(roomsGrid(20), NavGraphKind::Simple);
  wrongOa.oa = wrongOa.sa;
  EXPECT_NE(buildError(wrongOa).find("NavAssetInput.oa"), std::string::npos);
  NavAssetInput empty = makeInput(roomsGrid(20), NavGraphKind::Simple);
  empty.sa = NavPolicy{};
  EXPECT_NE(buildError(empty).find("NavAssetInput.sa"), std::string::npos);
}

TEST(NavAssetBuild, ReportsEveryStageInOrder) {
  std::vector<NavBuildStage> stages;
  Result<NavAsset> built =
      NavAsset::build(makeInput(roomsGrid(20), NavGraphKind::TwoLevel), [&](NavBuildStage s) { stages.push_back(s); });
  ASSERT_TRUE(built.ok()) << built.message();
  EXPECT_EQ(stages, (std::vector<NavBuildStage>{NavBuildStage::DistanceMap, NavBuildStage::AlertAreas,
                                                NavBuildStage::Graph, NavBuildStage::Done}));
  EXPECT_TRUE(built->sections().empty());
}

tools::BakeOptions officeOptions() {
  tools::BakeOptions options;
  options.mapPath = sourcePath("samples/office/office.tmj");
  options.graph = NavGraphKind::Simple;
  return options;
}

TEST(Bake, ACellSizeThatIsNotAMultipleNamesTheNearestMultiples) {
  Result<tools::ImportedMap> map = tools::importMap(sourcePath("samples/office/office.tmj"));
  ASSERT_TRUE(map.ok()) << map.message();
  const double cell = map->grid.cellSize();
  tools::BakeOptions options = officeOptions();
  options.cellSize = 2.5 * cell;
  Result<tools::BakeOutput> baked = tools::bakeLevel(options);
  ASSERT_FALSE(baked.ok());
  std::ostringstream two, three;
  two.precision(12);
  three.precision(12);
  two << 2 * cell;
  three << 3 * cell;
  EXPECT_NE(baked.message().find("--cell-size"), std::string::npos) << baked.message();
  EXPECT_NE(baked.message().find(two.str() + " or " + three.str()), std::string::npos) << baked.message();
  // A whole multiple works and down-samples.
  options.cellSize = 2 * cell;
  Result<tools::BakeOutput> ok = tools::bakeLevel(options);
  ASSERT_TRUE(ok.ok()) << ok.message();
  EXPECT_EQ(ok->asset.grid().width(), (map->grid.width() + 1) / 2);
  EXPECT_EQ(ok->asset.grid().cellSize(), 2 * cell);
  EXPECT_EQ(ok->asset.bakeValue("downsample"), "2");
}

TEST(Bake, CellUnitsGiveCellSizeOneAndOriginZero) {
  tools::BakeOptions options = officeOptions();
  options.units = tools::BakeUnits::Cells;
  Result<tools::BakeOutput> baked = tools::bakeLevel(options);
  ASSERT_TRUE(baked.ok()) << baked.message();
  EXPECT_EQ(baked->asset.grid().cellSize(), 1.0);
  EXPECT_EQ(baked->asset.grid().origin(), (Vec2{0.0, 0.0}));
  EXPECT_EQ(baked->asset.bakeValue("units"), "\"cells\"");
  Result<tools::ImportedMap> map = tools::importMap(options.mapPath);
  ASSERT_TRUE(map.ok());
  EXPECT_EQ(baked->asset.grid().cells(), map->grid.cells());
}

TEST(Bake, ARosMapKeepsMetresAndItsOrigin) {
  const std::string yaml = mapPath("ros/willow-2010-02-18-0.10.yaml");
  if (yaml.empty()) GTEST_SKIP() << "ros/willow-2010-02-18-0.10.yaml not found";
  // The yaml's own resolution and origin, read here as plain text.
  std::ifstream in(yaml);
  std::string line;
  double resolution = 0.0, ox = 1e9, oy = 1e9;
  while (std::getline(in, line)) {
    if (line.rfind("resolution:", 0) == 0) resolution = std::stod(line.substr(11));
    if (line.rfind("origin:", 0) == 0) std::sscanf(line.c_str(), "origin: [%lf, %lf", &ox, &oy);
  }
  ASSERT_GT(resolution, 0.0);
  tools::BakeOptions options;
  options.mapPath = yaml;
  options.units = tools::BakeUnits::Map;
  options.graph = NavGraphKind::Simple;
  Result<tools::BakeOutput> baked = tools::bakeLevel(options);
  ASSERT_TRUE(baked.ok()) << baked.message();
  const Grid& grid = baked->asset.grid();
  EXPECT_DOUBLE_EQ(grid.cellSize(), resolution);
  EXPECT_DOUBLE_EQ(grid.origin().x, ox);
  EXPECT_DOUBLE_EQ(grid.origin().y, oy);
  EXPECT_EQ(baked->asset.bakeValue("source_format"), "\"ros\"");
  EXPECT_EQ(baked->asset.bakeValue("units"), "\"map\"");
  // Alert settings stay in metres: 0.3 + 0.9 m is 12 cells of 0.1 m, so alert cells exist.
  EXPECT_GT(baked->asset.planningGrid().blockedCount(), grid.blockedCount());
  EXPECT_TRUE(sameBits(baked->asset.alert().robotRadius, 0.3));

  // The same map with a nonzero origin (a copy of the yaml naming the image by its path).
  const std::string dir = scratchDir("bake_ros_origin");
  const std::filesystem::path image = std::filesystem::path(yaml).parent_path() / "willow-2010-02-18-0.10.pgm";
  {
    std::ofstream out(dir + "/shifted.yaml");
    out << "image: " << image.string() << "\nresolution: " << resolution
        << "\norigin: [-12.5, 3.25, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  options.mapPath = dir + "/shifted.yaml";
  options.downsample = 2;
  Result<tools::BakeOutput> shifted = tools::bakeLevel(options);
  ASSERT_TRUE(shifted.ok()) << shifted.message();
  EXPECT_DOUBLE_EQ(shifted->asset.grid().origin().x, -12.5);
  EXPECT_DOUBLE_EQ(shifted->asset.grid().origin().y, 3.25);
  EXPECT_DOUBLE_EQ(shifted->asset.grid().cellSize(), 2 * resolution);
  EXPECT_EQ(shifted->asset.grid().width(), (grid.width() + 1) / 2);
  EXPECT_EQ(shifted->asset.bakeValue("source_origin"), "[-12.5,3.25]");
  for (const NavTextField& field : shifted->asset.bakeInfo())
    EXPECT_EQ(field.value.find(dir), std::string::npos) << field.key << " = " << field.value;
}

TEST(Bake, ProvenanceHasTheSourceHashAndNoAbsolutePath) {
  const tools::BakeOptions options = officeOptions();
  Result<tools::BakeOutput> baked = tools::bakeLevel(options);
  ASSERT_TRUE(baked.ok()) << baked.message();
  const std::string hash = baked->asset.bakeValue("source_sha256");
  ASSERT_EQ(hash.size(), 66u) << hash;  // a JSON string: quotes around 64 hex digits
  EXPECT_EQ(hash.front(), '"');
  EXPECT_EQ(hash.back(), '"');
  for (std::size_t i = 1; i + 1 < hash.size(); ++i)
    EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(hash[i])) &&
                !std::isupper(static_cast<unsigned char>(hash[i])))
        << hash;
  EXPECT_EQ(baked->asset.bakeValue("source_name"), "\"office.tmj\"");
  const std::string absolute = std::filesystem::absolute(options.mapPath).parent_path().string();
  ASSERT_GT(absolute.size(), 1u);
  for (const NavTextField& field : baked->asset.bakeInfo()) {
    EXPECT_EQ(field.value.find(absolute), std::string::npos) << field.key << " = " << field.value;
    EXPECT_EQ(field.value.find(SGRL_SOURCE_DIR), std::string::npos) << field.key << " = " << field.value;
  }
  const std::string bytes(baked->bytes.begin(), baked->bytes.end());
  EXPECT_EQ(bytes.find(absolute), std::string::npos) << "the file holds the map's folder";
  // The hash changes with the file's bytes: a copy with one more byte elsewhere.
  const std::string dir = scratchDir("bake_hash");
  std::filesystem::copy_file(options.mapPath, dir + "/office.tmj");
  {
    std::ofstream out(dir + "/office.tmj", std::ios::app);
    out << "\n";
  }
  tools::BakeOptions copy = options;
  copy.mapPath = dir + "/office.tmj";
  Result<tools::BakeOutput> again = tools::bakeLevel(copy);
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_NE(again->asset.bakeValue("source_sha256"), hash);
  EXPECT_EQ(again->asset.bakeValue("source_name"), "\"office.tmj\"");
}

TEST(Bake, ErrorsNameTheOption) {
  tools::BakeOptions options = officeOptions();
  options.robotRadius = 0.0;
  Result<tools::BakeOutput> radius = tools::bakeLevel(options);
  ASSERT_FALSE(radius.ok());
  EXPECT_NE(radius.message().find("--robot-radius"), std::string::npos) << radius.message();
  options = officeOptions();
  options.mapPath = "/nonexistent-sgrl/level.tmj";
  Result<tools::BakeOutput> missing = tools::bakeLevel(options);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("/nonexistent-sgrl/level.tmj"), std::string::npos) << missing.message();
  options = officeOptions();
  options.saPolicyPath = sourcePath("samples/policies/oa.json");
  Result<tools::BakeOutput> swapped = tools::bakeLevel(options);
  ASSERT_FALSE(swapped.ok());
  EXPECT_NE(swapped.message().find("oa.json"), std::string::npos) << swapped.message();
}

}  // namespace
}  // namespace sgrl::test
