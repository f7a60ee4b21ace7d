// Top-down BMPs (negative height in the header; found by fuzzing to be rejected as
// "5 x -3 pixels"). The files are written here byte by byte from the BMP format, so
// the expected pixels are known independently of stb_image and the importer.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "import/image_import.h"
#include "import/import_map.h"
#include "test_paths.h"

namespace {

constexpr int kWidth = 5, kHeight = 3;

struct Rgb {
  unsigned char r, g, b;
};

// Every pixel and every channel different, so a flipped or mirrored image, or swapped
// channels, cannot match.
Rgb colourAt(int x, int rowFromTop) {
  return {static_cast<unsigned char>(20 + 40 * x + rowFromTop), static_cast<unsigned char>(230 - 70 * rowFromTop - x),
          static_cast<unsigned char>((x * 37 + rowFromTop * 101 + 7) % 256)};
}

void putU16(std::string& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

// A 24-bit BITMAPINFOHEADER BMP. topDown: rows stored first row first and the height
// written negative; otherwise bottom row first. `storedRows` < kHeight truncates it.
std::string bmp24(bool topDown, int storedRows = kHeight) {
  const int stride = (kWidth * 3 + 3) / 4 * 4;
  std::string raster;
  for (int i = 0; i < storedRows; ++i) {
    const int rowFromTop = topDown ? i : kHeight - 1 - i;
    std::string row;
    for (int x = 0; x < kWidth; ++x) {
      const Rgb c = colourAt(x, rowFromTop);
      row += static_cast<char>(c.b);  // BMP stores blue, green, red
      row += static_cast<char>(c.g);
      row += static_cast<char>(c.r);
    }
    row.resize(static_cast<std::size_t>(stride), '\0');
    raster += row;
  }
  std::string file = "BM";
  putU32(file, static_cast<std::uint32_t>(54 + raster.size()));
  putU32(file, 0);
  putU32(file, 54);  // raster offset
  putU32(file, 40);  // info header size
  putU32(file, kWidth);
  putU32(file, static_cast<std::uint32_t>(topDown ? -kHeight : kHeight));  // two's complement
  putU16(file, 1);                                                         // planes
  putU16(file, 24);                                                        // bits per pixel
  putU32(file, 0);                                                         // BI_RGB
  putU32(file, static_cast<std::uint32_t>(raster.size()));
  putU32(file, 2835);
  putU32(file, 2835);
  putU32(file, 0);
  putU32(file, 0);
  return file + raster;
}

void expectKnownPixels(const sgrl::tools::DecodedImage& image) {
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.channels, 3);
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x) {
      const Rgb c = colourAt(x, row);
      const std::size_t at = (static_cast<std::size_t>(row) * kWidth + static_cast<std::size_t>(x)) * 3;
      EXPECT_EQ(image.pixels[at], c.r) << x << "," << row;
      EXPECT_EQ(image.pixels[at + 1], c.g) << x << "," << row;
      EXPECT_EQ(image.pixels[at + 2], c.b) << x << "," << row;
    }
}

TEST(TopDownBmp, DecodesWithTheKnownPixelsTheRightWayUp) {
  const auto topDown = sgrl::tools::decodeImage(bmp24(true), "top-down.bmp");
  ASSERT_TRUE(topDown.ok()) << topDown.message();
  expectKnownPixels(*topDown);
  // The usual bottom-up layout of the same picture decodes identically.
  const auto bottomUp = sgrl::tools::decodeImage(bmp24(false), "bottom-up.bmp");
  ASSERT_TRUE(bottomUp.ok()) << bottomUp.message();
  expectKnownPixels(*bottomUp);
}

TEST(TopDownBmp, ImportsAsAGridWithTheTopRowOnTop) {
  const std::string path = sgrl::test::scratchDir("top_down_bmp") + "/map.bmp";
  {
    const std::string bytes = bmp24(true);
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  sgrl::tools::ImportOptions options;
  options.imageThreshold = 0.5;
  const auto imported = sgrl::tools::importMap(path, options);
  ASSERT_TRUE(imported.ok()) << imported.message();
  const sgrl::Grid& grid = imported->grid;
  ASSERT_EQ(grid.width(), kWidth);
  ASSERT_EQ(grid.height(), kHeight);
  int blocked = 0;
  for (int row = 0; row < kHeight; ++row)
    for (int x = 0; x < kWidth; ++x) {
      const Rgb c = colourAt(x, row);
      const double mean = (c.r + c.g + c.b) / 3.0;
      const bool expected = 1.0 - mean / 255.0 > 0.5;
      blocked += expected ? 1 : 0;
      EXPECT_EQ(grid.blocked(x, kHeight - 1 - row), expected) << x << "," << row;  // grid row 0 = bottom
    }
  // The pattern has both kinds of cell, so a wrong orientation shows.
  EXPECT_GT(blocked, 0);
  EXPECT_LT(blocked, kWidth * kHeight);
}

TEST(TopDownBmp, TruncatedTopDownRasterIsStillRejected) {
  const auto truncated = sgrl::tools::decodeImage(bmp24(true, kHeight - 1), "short.bmp");
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.message().find("short.bmp"), std::string::npos) << truncated.message();
  EXPECT_NE(truncated.message().find("truncated"), std::string::npos) << truncated.message();
}

}  // namespace
