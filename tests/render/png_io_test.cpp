#include "render/png_io.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "render/atomic_file.h"
#include "test_paths.h"

namespace sgrl::tools {
namespace {

namespace fs = std::filesystem;

Image randomImage(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  Image image(width, height);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px)
      image.setPixel(px, py,
                     Color{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                           static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng))});
  return image;
}

std::size_t fileCount(const fs::path& dir) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
  return count;
}

TEST(PngIo, WrittenFileDecodesToTheSamePixels) {
  const fs::path dir = test::scratchDir("render_png_round_trip");
  const std::string path = (dir / "random.png").string();
  const Image original = randomImage(37, 23, 20240601);
  ASSERT_TRUE(writePng(original, path).ok());

  // Decode with stb_image directly, independently of readPng.
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(width, 37);
  EXPECT_EQ(height, 23);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const stbi_uc* p = data + (py * width + px) * 4;
      const Color c = original.pixel(px, py);
      ASSERT_EQ((Color{p[0], p[1], p[2], p[3]}), c) << px << "," << py;
    }
  stbi_image_free(data);

  Result<Image> decoded = readPng(path);
  ASSERT_TRUE(decoded.ok()) << decoded.message();
  EXPECT_EQ(decoded->pixels(), original.pixels());
  EXPECT_EQ(fileCount(dir), 1u) << "the temporary file must be renamed away";
}

TEST(PngIo, FileStartsWithThePngSignature) {
  Result<std::string> bytes = encodePng(Image(3, 2));
  ASSERT_TRUE(bytes.ok());
  ASSERT_GE(bytes->size(), 24u);
  EXPECT_EQ(bytes->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR holds width and height as big-endian 32-bit numbers at offsets 16 and 20.
  EXPECT_EQ(static_cast<unsigned char>((*bytes)[19]), 3);
  EXPECT_EQ(static_cast<unsigned char>((*bytes)[23]), 2);
}

TEST(PngIo, EmptyImageIsAnErrorNotACrash) {
  Result<std::string> bytes = encodePng(Image());
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.message().find("empty"), std::string::npos);
}

TEST(PngIo, UnwritableTargetFailsAndLeavesNoFiles) {
  const fs::path dir = test::scratchDir("render_png_unwritable");
  const std::string missingFolder = (dir / "no_such_folder" / "out.png").string();
  Status status = writePng(Image(2, 2), missingFolder);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(missingFolder), std::string::npos) << status.message();

  Status intoFolder = writePng(Image(2, 2), dir.string());
  ASSERT_FALSE(intoFolder.ok());
  EXPECT_NE(intoFolder.message().find("folder"), std::string::npos) << intoFolder.message();
  EXPECT_EQ(fileCount(dir), 0u);
}

TEST(PngIo, AtomicWriteReplacesAnExistingFileWhole) {
  const fs::path dir = test::scratchDir("render_atomic_replace");
  const std::string path = (dir / "data.csv").string();
  ASSERT_TRUE(writeFileAtomically(path, "a much longer first version\n").ok());
  ASSERT_TRUE(writeFileAtomically(path, "short\n").ok());
  std::ifstream in(path, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "short\n");
  EXPECT_EQ(fileCount(dir), 1u);
}

TEST(PngIo, ReadingAMissingFileNamesIt) {
  Result<Image> image = readPng("/nonexistent/sgrl/missing.png");
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.message().find("/nonexistent/sgrl/missing.png"), std::string::npos);
}

}  // namespace
}  // namespace sgrl::tools
