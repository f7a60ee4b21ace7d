// Seeded random mutations of valid files of every format: the importers must never
// crash or hang, and always return either a grid or an error message.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "import/image_import.h"
#include "import/movingai_import.h"
#include "import/ros_import.h"
#include "import/tiled_common.h"
#include "import/tiled_import.h"
#include "tiled_writer.h"

namespace {

namespace tiled = sgrl::test::tiled;
using tiled::Encoding;

std::string mutate(const std::string& original, std::mt19937_64& rng) {
  std::string text = original;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng() % text.size();
    switch (rng() % 6) {
      case 0: text[at] = static_cast<char>(rng() & 0xFF); break;           // random byte
      case 1: text[at] = "0123456789,[]{}\"<>=/-:.\n"[rng() % 25]; break;  // structural byte
      case 2: text.erase(at, 1 + rng() % 8); break;                        // deletion
      case 3: text.insert(at, std::string(1 + rng() % 3, static_cast<char>(rng() & 0xFF))); break;
      case 4: text.resize(at); break;                                              // truncation
      case 5: text[at] = static_cast<char>(text[at] ^ (1 << (rng() % 8))); break;  // bit flip
    }
  }
  return text;
}

template <class R>
void expectOkOrMessage(const R& result, const std::string& what) {
  if (!result.ok()) {
    EXPECT_FALSE(result.message().empty()) << what;
    EXPECT_NE(result.message().find("fuzz"), std::string::npos) << what << ": " << result.message();
  }
}

using Parser = std::function<void(const std::string& bytes)>;

struct Corpus {
  std::string name;
  std::string bytes;
  Parser parse;
};

std::vector<Corpus> corpus() {
  std::vector<Corpus> items;
  const auto tiledJson = [](const std::string& b) {
    auto r = sgrl::tools::parseTiledJson(b, "fuzz.tmj", {});
    expectOkOrMessage(r, "json");
    if (r.ok()) {
      EXPECT_EQ(r->cellCount(), static_cast<std::size_t>(r->width()) * static_cast<std::size_t>(r->height()));
    }
  };
  const auto tiledTmx = [](const std::string& b) {
    auto r = sgrl::tools::parseTiledTmx(b, "fuzz.tmx", {});
    expectOkOrMessage(r, "tmx");
    if (r.ok()) {
      EXPECT_EQ(r->cellCount(), static_cast<std::size_t>(r->width()) * static_cast<std::size_t>(r->height()));
    }
  };
  items.push_back(
      {"movingai", "type octile\r\nheight 4\r\nwidth 5\r\nmap\r\n@@@@@\r\n@..G@\r\n@TSW@\r\n@@@@@\r\n",
       [](const std::string& b) { expectOkOrMessage(sgrl::tools::parseMovingAiMap(b, "fuzz.map"), "map"); }});
  items.push_back(
      {"ros-yaml",
       "image: m.pgm # c\nresolution: 0.05\norigin: [-1.0, 2.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
       "free_thresh: 0.196\nmode: trinary\n",
       [](const std::string& b) { expectOkOrMessage(sgrl::tools::parseRosMapYaml(b, "fuzz.yaml"), "yaml"); }});
  const auto image = [](const std::string& b) {
    auto r = sgrl::tools::decodeImage(b, "fuzz.img");
    expectOkOrMessage(r, "image");
    if (r.ok()) {
      EXPECT_EQ(r->pixels.size(), static_cast<std::size_t>(r->width) * static_cast<std::size_t>(r->height) *
                                      static_cast<std::size_t>(r->channels));
    }
  };
  std::vector<unsigned char> pixels(6 * 5 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<unsigned char>(i * 37);
  {
    std::string pgm = "P5\n6 5\n255\n";
    pgm.append(reinterpret_cast<const char*>(pixels.data()), 30);
    items.push_back({"pgm", pgm, image});
    const auto append = [](void* context, void* data, int size) {
      static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    std::string png;
    stbi_write_png_to_func(append, &png, 6, 5, 3, pixels.data(), 18);
    items.push_back({"png", png, image});
    std::string bmp;
    stbi_write_bmp_to_func(append, &bmp, 6, 5, 3, pixels.data());
    items.push_back({"bmp", bmp, image});
  }
  tiled::Map map;
  map.width = 6;
  map.height = 5;
  map.tilesets.push_back({1, {1}, 4, ""});
  tiled::Layer layer{"ground", false, 0, 0, 6, 5, {}};
  for (int i = 0; i < 30; ++i)
    layer.gids.push_back(static_cast<std::uint32_t>(i % 3) | (i % 7 == 0 ? 0x80000000u : 0u));
  map.layers = {layer};
  tiled::Map infinite = map;
  infinite.infinite = true;
  infinite.chunkSize = 4;
  infinite.layers[0].x = -4;
  infinite.layers[0].y = -2;
  for (Encoding e : {Encoding::Csv, Encoding::Base64, Encoding::Zlib, Encoding::Gzip, Encoding::Zstd}) {
    items.push_back({std::string("json ") + tiled::encodingName(e), tiled::toJson(map, e), tiledJson});
    items.push_back({std::string("tmx ") + tiled::encodingName(e), tiled::toTmx(map, e), tiledTmx});
    items.push_back({std::string("json infinite ") + tiled::encodingName(e), tiled::toJson(infinite, e), tiledJson});
    items.push_back({std::string("tmx infinite ") + tiled::encodingName(e), tiled::toTmx(infinite, e), tiledTmx});
  }
  items.push_back({"tmx xml tiles", tiled::toTmx(map, Encoding::XmlTiles), tiledTmx});
  items.push_back({"tsx", tiled::tsxText(map.tilesets[0]), [](const std::string& b) {
                     expectOkOrMessage(sgrl::tools::detail::parseTsxTilesetText(b, "fuzz.tsx", "collision"), "tsx");
                   }});
  return items;
}

TEST(MutationRobustness, EveryFormatSurvivesRandomMutations) {
  const auto items = corpus();
  constexpr int kMutationsPerFile = 250;
  int total = 0;
  for (const Corpus& item : items) {
    SCOPED_TRACE(item.name);
    item.parse(item.bytes);  // the original is valid
    std::mt19937_64 rng(0xC0FFEEull + static_cast<std::uint64_t>(total));
    for (int i = 0; i < kMutationsPerFile; ++i, ++total) item.parse(mutate(item.bytes, rng));
  }
  EXPECT_GE(total, 5000);
}

TEST(MutationRobustness, OriginalsAreValid) {
  for (const Corpus& item : corpus()) {
    SCOPED_TRACE(item.name);
    if (item.name == "movingai") {
      EXPECT_TRUE(sgrl::tools::parseMovingAiMap(item.bytes, "x.map").ok());
    }
    if (item.name.rfind("json", 0) == 0) {
      auto r = sgrl::tools::parseTiledJson(item.bytes, "x.tmj", {});
      EXPECT_TRUE(r.ok()) << r.message();
    }
    if (item.name.rfind("tmx", 0) == 0) {
      auto r = sgrl::tools::parseTiledTmx(item.bytes, "x.tmx", {});
      EXPECT_TRUE(r.ok()) << r.message();
    }
    if (item.name == "pgm" || item.name == "png" || item.name == "bmp") {
      auto r = sgrl::tools::decodeImage(item.bytes, "x.img");
      EXPECT_TRUE(r.ok()) << r.message();
    }
  }
}

}  // namespace
