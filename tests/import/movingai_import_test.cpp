// MovingAI importer against the shared benchmark maps, re-read independently here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "import/import_map.h"
#include "import/movingai_import.h"
#include "test_paths.h"

namespace {

using sgrl::tools::importMap;
using sgrl::tools::parseMovingAiMap;

// Independent reading of a .map: header words, then rows top-down.
struct RawMovingAi {
  int width = 0, height = 0;
  std::vector<std::string> rowsTopDown;
};

RawMovingAi readRaw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  RawMovingAi raw;
  std::string word;
  in >> word;  // type
  in >> word;  // octile
  for (int i = 0; i < 2; ++i) {
    in >> word;
    if (word == "height")
      in >> raw.height;
    else
      in >> raw.width;
  }
  in >> word;  // map
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) raw.rowsTopDown.push_back(line);
  }
  return raw;
}

bool rawBlocked(char c) { return c == '@' || c == 'O' || c == 'T' || c == 'W'; }

const char* const kMaps[] = {"den520d",        "ost003d",   "brc202d",      "AR0011SR", "maze512-1-0",
                             "random512-10-0", "8room_000", "Boston_0_512", "rmtst01"};

TEST(MovingAiImport, EverySharedMapMatchesItsRawText) {
  int checked = 0;
  for (const char* name : kMaps) {
    const std::string path = sgrl::test::mapPath(std::string("movingai/") + name + ".map");
    if (path.empty()) continue;
    SCOPED_TRACE(path);
    const RawMovingAi raw = readRaw(path);
    ASSERT_EQ(raw.rowsTopDown.size(), static_cast<std::size_t>(raw.height));
    auto imported = importMap(path);
    ASSERT_TRUE(imported.ok()) << imported.message();
    EXPECT_EQ(imported->format, "movingai");
    const sgrl::Grid& grid = imported->grid;
    ASSERT_EQ(grid.width(), raw.width);
    ASSERT_EQ(grid.height(), raw.height);
    EXPECT_EQ(grid.cellSize(), 1.0);
    // Every cell: file row r (from the top) is grid row height - 1 - r.
    std::size_t mismatches = 0, blocked = 0;
    for (int r = 0; r < raw.height; ++r)
      for (int x = 0; x < raw.width; ++x) {
        const bool expected = rawBlocked(raw.rowsTopDown[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)]);
        blocked += expected;
        mismatches += grid.blocked(x, raw.height - 1 - r) != expected;
      }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(grid.blockedCount(), blocked);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no MovingAI maps found (shared maps and tests/data absent)";
}

TEST(MovingAiImport, KnownSizesFromTheMapsReadme) {
  const std::string path = sgrl::test::mapPath("movingai/den520d.map");
  if (path.empty()) GTEST_SKIP() << "shared maps absent";
  auto imported = importMap(path);
  ASSERT_TRUE(imported.ok()) << imported.message();
  // README: den520d is 256 x 257 (width x height).
  EXPECT_EQ(imported->grid.width(), 256);
  EXPECT_EQ(imported->grid.height(), 257);
  const std::string rm = sgrl::test::mapPath("movingai/rmtst01.map");
  ASSERT_FALSE(rm.empty()) << "tests/data/movingai/rmtst01.map fallback missing";
  auto small = importMap(rm);
  ASSERT_TRUE(small.ok()) << small.message();
  EXPECT_EQ(small->grid.width(), 182);
  EXPECT_EQ(small->grid.height(), 50);
}

TEST(MovingAiImport, RowZeroIsTheBottomRow) {
  // Top row blocked on the left, bottom row blocked on the right.
  auto grid = parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n@..\n..T\n", "mem.map");
  ASSERT_TRUE(grid.ok()) << grid.message();
  EXPECT_TRUE(grid->blocked(0, 1));
  EXPECT_FALSE(grid->blocked(1, 1));
  EXPECT_TRUE(grid->blocked(2, 0));
  EXPECT_FALSE(grid->blocked(0, 0));
  EXPECT_EQ(grid->blockedCount(), 2u);
}

TEST(MovingAiImport, CrlfAndAllTerrainLetters) {
  auto grid = parseMovingAiMap("type octile\r\nheight 1\r\nwidth 7\r\nmap\r\n.GS@OTW\r\n", "crlf.map");
  ASSERT_TRUE(grid.ok()) << grid.message();
  const bool expected[7] = {false, false, false, true, true, true, true};
  for (int x = 0; x < 7; ++x) EXPECT_EQ(grid->blocked(x, 0), expected[x]) << x;
}

void expectError(const std::string& text, const std::string& fragment) {
  auto grid = parseMovingAiMap(text, "bad.map");
  ASSERT_FALSE(grid.ok()) << "accepted: " << text;
  EXPECT_NE(grid.message().find("bad.map"), std::string::npos) << grid.message();
  EXPECT_NE(grid.message().find(fragment), std::string::npos) << grid.message();
}

TEST(MovingAiImport, BadInputNamesFileAndLine) {
  expectError("", "no 'map' line");
  expectError("type octile\nheight 2\nwidth 2\n", "no 'map' line");
  expectError("type octile\nwidth 2\nmap\n..\n", "missing 'height");
  expectError("type octile\nheight 2\nmap\n..\n..\n", "missing 'width");
  expectError("type octile\nheight x\nwidth 2\nmap\n..\n..\n", "line 2");
  expectError("type octile\nheight -3\nwidth 2\nmap\n", "height");
  expectError("type hex\nheight 1\nwidth 1\nmap\n.\n", "line 1");
  expectError("type octile\nheight 2\nwidth 2\nmap\n..\n", "expected height 2 rows");
  expectError("type octile\nheight 2\nwidth 2\nmap\n..\n...\n", "line 6");
  expectError("type octile\nheight 2\nwidth 2\nmap\n..\n.x\n", "line 6, column 2");
  expectError("type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "line 6");
  expectError("type octile\nheight 99999\nwidth 99999\nmap\n", "too large");
  expectError("type octile\nsize 2\nmap\n", "line 2");
}

TEST(MovingAiImport, MissingFileIsAnError) {
  auto imported = importMap("/nonexistent/folder/x.map");
  ASSERT_FALSE(imported.ok());
  EXPECT_NE(imported.message().find("/nonexistent/folder/x.map"), std::string::npos);
}

}  // namespace
