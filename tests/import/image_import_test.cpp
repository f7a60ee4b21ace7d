// Plain image importer: PNG, BMP and PGM files written here with known pixels.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "import/image_import.h"
#include "import/import_map.h"
#include "test_paths.h"

namespace {

using sgrl::tools::importMap;
using sgrl::tools::ImportOptions;

constexpr int kWidth = 5, kHeight = 4;

// Grey value of pixel (column, row from the top): a pattern with every row different.
unsigned char greyAt(int x, int row) { return static_cast<unsigned char>((x * 53 + row * 97 + 11) % 256); }

std::vector<unsigned char> pixels(int channels) {
  std::vector<unsigned char> data;
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < channels; ++c) data.push_back(c == 3 ? 128 : greyAt(x, row));  // alpha ignored
  return data;
}

void expectThresholded(const sgrl::Grid& grid, double threshold) {
  ASSERT_EQ(grid.width(), kWidth);
  ASSERT_EQ(grid.height(), kHeight);
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x) {
      const bool expected = 1.0 - greyAt(x, row) / 255.0 > threshold;
      EXPECT_EQ(grid.blocked(x, kHeight - 1 - row), expected) << x << "," << row;
    }
}

TEST(ImageImport, PngGreyRgbRgbaBmpAndPgm) {
  const std::string dir = sgrl::test::scratchDir("image_formats");
  std::vector<std::string> files;
  for (int channels : {1, 3, 4}) {
    const std::string path = dir + "/img" + std::to_string(channels) + ".png";
    const auto data = pixels(channels);
    ASSERT_TRUE(stbi_write_png(path.c_str(), kWidth, kHeight, channels, data.data(), kWidth * channels));
    files.push_back(path);
  }
  const std::string bmp = dir + "/img.bmp";
  ASSERT_TRUE(stbi_write_bmp(bmp.c_str(), kWidth, kHeight, 3, pixels(3).data()));
  files.push_back(bmp);
  const std::string pgm = dir + "/img.PGM";  // extension matching is case-insensitive
  {
    std::ofstream out(pgm, std::ios::binary);
    out << "P5\n# comment\n" << kWidth << " " << kHeight << "\n255\n";
    const auto data = pixels(1);
    out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  }
  files.push_back(pgm);

  for (const std::string& file : files) {
    for (double threshold : {0.0, 0.3, 0.5, 0.9, 1.0}) {
      SCOPED_TRACE(file + " threshold " + std::to_string(threshold));
      ImportOptions options;
      options.imageThreshold = threshold;
      auto imported = importMap(file, options);
      ASSERT_TRUE(imported.ok()) << imported.message();
      EXPECT_EQ(imported->format, "image");
      expectThresholded(imported->grid, threshold);
    }
  }
}

TEST(ImageImport, BadImagesAndThresholds) {
  const std::string dir = sgrl::test::scratchDir("image_bad");
  std::ofstream(dir + "/text.png") << "this is not a png";
  std::ofstream(dir + "/empty.bmp");
  std::ofstream(dir + "/short.pgm") << "P5\n4 4\n255\nab";
  for (const char* name : {"text.png", "empty.bmp", "short.pgm"}) {
    auto imported = importMap(dir + "/" + name);
    ASSERT_FALSE(imported.ok()) << name;
    EXPECT_NE(imported.message().find(name), std::string::npos) << imported.message();
  }
  const std::string good = dir + "/good.png";
  ASSERT_TRUE(stbi_write_png(good.c_str(), kWidth, kHeight, 1, pixels(1).data(), kWidth));
  for (double threshold : {-0.1, 1.5}) {
    ImportOptions options;
    options.imageThreshold = threshold;
    auto imported = importMap(good, options);
    ASSERT_FALSE(imported.ok());
    EXPECT_NE(imported.message().find("imageThreshold"), std::string::npos) << imported.message();
  }
}

TEST(ImportDispatch, UnknownExtensionAndBadFactor) {
  auto unknown = importMap("maps/level.xyz");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("maps/level.xyz"), std::string::npos);
  EXPECT_NE(unknown.message().find(".xyz"), std::string::npos);
  ImportOptions options;
  options.downsampleFactor = 0;
  auto bad = importMap("maps/level.map", options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("downsampleFactor"), std::string::npos);
}

TEST(ImportDispatch, DownsampleOptionIsApplied) {
  const std::string path = sgrl::test::mapPath("movingai/rmtst01.map");
  ASSERT_FALSE(path.empty());
  auto fine = importMap(path);
  ASSERT_TRUE(fine.ok()) << fine.message();
  ImportOptions options;
  options.downsampleFactor = 4;
  auto coarse = importMap(path, options);
  ASSERT_TRUE(coarse.ok()) << coarse.message();
  EXPECT_EQ(coarse->grid.width(), (182 + 3) / 4);
  EXPECT_EQ(coarse->grid.height(), (50 + 3) / 4);
  EXPECT_EQ(coarse->grid.cellSize(), 4.0);
  // AnyBlocked: each coarse cell is blocked iff one of its fine cells is.
  for (int y = 0; y < coarse->grid.height(); ++y)
    for (int x = 0; x < coarse->grid.width(); ++x) {
      bool any = false;
      for (int fy = 4 * y; fy < 4 * y + 4; ++fy)
        for (int fx = 4 * x; fx < 4 * x + 4; ++fx)
          any = any || (fine->grid.inBounds(fx, fy) && fine->grid.blocked(fx, fy));
      EXPECT_EQ(coarse->grid.blocked(x, y), any) << x << "," << y;
    }
}

}  // namespace
