// ROS map_server importer: the shared willow maps, the pixel rule re-derived from the
// raw PGM bytes, and every field's validation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "import/ros_import.h"
#include "test_paths.h"

namespace {

using sgrl::tools::importMap;
using sgrl::tools::parseRosMapYaml;

// Independent binary PGM (P5, maxval 255) reader.
struct RawPgm {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // rows top-down
};

RawPgm readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  auto skipSpaceAndComments = [&] {
    while (pos < bytes.size()) {
      if (std::isspace(static_cast<unsigned char>(bytes[pos])))
        ++pos;
      else if (bytes[pos] == '#')
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      else
        break;
    }
  };
  auto readNumber = [&] {
    skipSpaceAndComments();
    int value = 0;
    while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos])))
      value = value * 10 + (bytes[pos++] - '0');
    return value;
  };
  RawPgm pgm;
  EXPECT_EQ(bytes.substr(0, 2), "P5");
  pos = 2;
  pgm.width = readNumber();
  pgm.height = readNumber();
  EXPECT_EQ(readNumber(), 255);
  ++pos;  // the single whitespace byte before the raster
  pgm.pixels.assign(bytes.begin() + static_cast<std::ptrdiff_t>(pos), bytes.end());
  return pgm;
}

struct Expected {
  const char* name;
  int width, height;
  double resolution;
};

// Sizes and resolutions from /work/shared/maps/README.md; thresholds from the yaml files.
const Expected kRosMaps[] = {{"willow-2010-02-18-0.10", 566, 608, 0.10}, {"willow-full-0.05", 1165, 945, 0.05}};

TEST(RosImport, SharedWillowMapsFollowThePixelRule) {
  int checked = 0;
  for (const Expected& expected : kRosMaps) {
    const std::string yaml = sgrl::test::mapPath(std::string("ros/") + expected.name + ".yaml");
    if (yaml.empty()) continue;
    SCOPED_TRACE(yaml);
    auto imported = importMap(yaml);
    ASSERT_TRUE(imported.ok()) << imported.message();
    EXPECT_EQ(imported->format, "ros");
    const sgrl::Grid& grid = imported->grid;
    ASSERT_EQ(grid.width(), expected.width);
    ASSERT_EQ(grid.height(), expected.height);
    EXPECT_DOUBLE_EQ(grid.cellSize(), expected.resolution);
    EXPECT_EQ(grid.origin(), (sgrl::Vec2{0.0, 0.0}));

    const RawPgm pgm = readPgm(std::filesystem::path(yaml).replace_extension(".pgm").string());
    ASSERT_EQ(pgm.width, expected.width);
    ASSERT_EQ(pgm.height, expected.height);
    ASSERT_EQ(pgm.pixels.size(), static_cast<std::size_t>(pgm.width) * static_cast<std::size_t>(pgm.height));
    // negate 0, occupied 0.65, free 0.196: free only when (255 - p) / 255 < 0.196.
    std::size_t mismatches = 0, freeCells = 0;
    for (int row = 0; row < pgm.height; ++row)
      for (int x = 0; x < pgm.width; ++x) {
        const int p = pgm.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(pgm.width) +
                                 static_cast<std::size_t>(x)];
        const bool isFree = (255.0 - p) / 255.0 < 0.196;
        freeCells += isFree;
        mismatches += grid.free(x, pgm.height - 1 - row) != isFree;
      }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(freeCells, grid.cellCount() / 10) << "a building map should be substantially free";
    EXPECT_EQ(grid.cellCount() - grid.blockedCount(), freeCells);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "shared ROS maps absent";
}

// Writes a tiny greyscale PGM and a yaml next to it, returns the yaml path.
std::string writeRosMap(const std::string& dir, const std::string& yamlText, const std::vector<unsigned char>& pixels,
                        int width, int height) {
  std::ofstream pgm(dir + "/tiny.pgm", std::ios::binary);
  pgm << "P5\n" << width << " " << height << "\n255\n";
  pgm.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
  std::ofstream yaml(dir + "/tiny.yaml", std::ios::binary);
  yaml << yamlText;
  return dir + "/tiny.yaml";
}

// Top row: white, black, mid grey (unknown); bottom row: light grey, dark grey, 100.
const std::vector<unsigned char> kTinyPixels = {255, 0, 205, 230, 50, 100};

TEST(RosImport, TrinaryNegateRawAndOrigin) {
  const std::string dir = sgrl::test::scratchDir("ros_modes");
  {
    const std::string yaml =
        writeRosMap(dir,
                    "image: tiny.pgm  # next to the yaml\nresolution: 0.25\norigin: [-1.5, 2.0, 0.0]\n"
                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                    kTinyPixels, 3, 2);
    auto imported = importMap(yaml);
    ASSERT_TRUE(imported.ok()) << imported.message();
    const sgrl::Grid& g = imported->grid;
    EXPECT_DOUBLE_EQ(g.cellSize(), 0.25);
    EXPECT_EQ(g.origin(), (sgrl::Vec2{-1.5, 2.0}));
    // occupancy: 0, 1, 0.196 (not < free -> unknown -> blocked) | 0.098, 0.804, 0.608 (unknown)
    EXPECT_FALSE(g.blocked(0, 1));
    EXPECT_TRUE(g.blocked(1, 1));
    EXPECT_TRUE(g.blocked(2, 1));
    EXPECT_FALSE(g.blocked(0, 0));
    EXPECT_TRUE(g.blocked(1, 0));
    EXPECT_TRUE(g.blocked(2, 0));
  }
  {
    const std::string yaml = writeRosMap(
        dir,
        "image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        kTinyPixels, 3, 2);
    auto imported = importMap(yaml);
    ASSERT_TRUE(imported.ok()) << imported.message();
    // negate: occupancy p/255: 1, 0, 0.80 | 0.90, 0.196, 0.39 -> only (1,1) is free.
    EXPECT_EQ(imported->grid.blockedCount(), 5u);
    EXPECT_FALSE(imported->grid.blocked(1, 1));
  }
  {
    const std::string yaml = writeRosMap(
        dir,
        "image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: raw\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        kTinyPixels, 3, 2);
    auto imported = importMap(yaml);
    ASSERT_TRUE(imported.ok()) << imported.message();
    // raw: value is a percentage; only 0 (< 19.6 %) is free; > 100 is unknown.
    EXPECT_EQ(imported->grid.blockedCount(), 5u);
    EXPECT_FALSE(imported->grid.blocked(1, 1));
  }
}

void expectYamlError(const std::string& text, const std::string& fragment) {
  auto info = parseRosMapYaml(text, "dir/bad.yaml");
  ASSERT_FALSE(info.ok()) << "accepted: " << text;
  EXPECT_NE(info.message().find("dir/bad.yaml"), std::string::npos) << info.message();
  EXPECT_NE(info.message().find(fragment), std::string::npos) << info.message();
}

const std::string kGood =
    "image: m.pgm\nresolution: 0.05\norigin: [1, 2, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST(RosImport, YamlSubsetParsing) {
  auto info = parseRosMapYaml(
      "---\n# header\nimage: \"m p.pgm\" # quoted\nresolution: 0.05\norigin: [1.5,\n  -2, 0.0]\n"
      "occupied_thresh: 0.7\nfree_thresh: 0.1\nmode: Scale\nextra_key: ignored\n",
      "d/x.yaml");
  ASSERT_TRUE(info.ok()) << info.message();
  EXPECT_EQ(info->imagePath, (std::filesystem::path("d") / "m p.pgm").string());
  EXPECT_DOUBLE_EQ(info->originX, 1.5);
  EXPECT_DOUBLE_EQ(info->originY, -2.0);
  EXPECT_DOUBLE_EQ(info->occupiedThresh, 0.7);
  EXPECT_EQ(info->mode, sgrl::tools::RosMapMode::Scale);
  EXPECT_TRUE(parseRosMapYaml(kGood, "g.yaml").ok());
}

TEST(RosImport, BadYamlNamesFileAndField) {
  expectYamlError("resolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "field 'image'");
  expectYamlError("image: m.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "field 'resolution'");
  expectYamlError("image: m.pgm\nresolution: 0.05\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "field 'origin'");
  expectYamlError("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.196\n", "field 'occupied_thresh'");
  expectYamlError("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n", "field 'free_thresh'");
  expectYamlError("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "line 2, field 'resolution'");
  expectYamlError("image: m.pgm\nresolution: abc\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "resolution");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "line 3, field 'origin'");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, x, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "field 'origin'");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "yaw");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, 0, 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                  "closing ']'");
  expectYamlError(kGood + "negate: 2\n", "field 'negate'");
  expectYamlError(kGood + "mode: fancy\n", "field 'mode'");
  expectYamlError(kGood + "image: again.pgm\n", "duplicate key");
  expectYamlError(kGood + "  indented: 1\n", "line 6");
  expectYamlError(kGood + "just words\n", "line 6");
  expectYamlError(kGood + "nested:\n", "line 6");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\nfree_thresh: 0.196\n",
                  "occupied_thresh");
  expectYamlError("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.1\nfree_thresh: 0.5\n",
                  "free_thresh");
  expectYamlError("image: \"m.pgm\nresolution: 1\n", "line 1");
}

TEST(RosImport, MissingOrBadImageNamesTheYamlField) {
  const std::string dir = sgrl::test::scratchDir("ros_bad_image");
  std::ofstream(dir + "/a.yaml")
      << "image: absent.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  auto missing = importMap(dir + "/a.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("a.yaml"), std::string::npos) << missing.message();
  EXPECT_NE(missing.message().find("field 'image'"), std::string::npos) << missing.message();

  std::ofstream(dir + "/garbage.pgm") << "P5\n10 10\n255\nxx";  // truncated raster
  std::ofstream(dir + "/b.yaml")
      << "image: garbage.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  auto garbage = importMap(dir + "/b.yaml");
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.message().find("garbage.pgm"), std::string::npos) << garbage.message();
}

}  // namespace
