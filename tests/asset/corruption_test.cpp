// Damaged files: truncation, byte flips, bad magic and versions, unknown and duplicate
// sections, padding, file size. Every one is an error naming the file (never a crash);
// an unknown optional section is skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nav_test_support.h"
#include "sgrl/hooks.h"
#include "test_paths.h"

namespace sgrl::test {
namespace {

using nav::Bytes;

class NavAssetCorruption : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bytes_ = new Bytes(smallAssetBytes(NavGraphKind::Hierarchy, HierarchySearch::DistanceTable));
  }
  static void TearDownTestSuite() {
    delete bytes_;
    bytes_ = nullptr;
  }
  static const Bytes& good() { return *bytes_; }
  static Bytes* bytes_;
};
Bytes* NavAssetCorruption::bytes_ = nullptr;

TEST_F(NavAssetCorruption, TheUntouchedFileLoadsAndHasTheExpectedSections) {
  Result<NavAsset> loaded = loadBytes(good());
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  std::vector<std::string> types;
  for (const NavSectionInfo& s : loaded->sections()) types.push_back(s.type);
  EXPECT_EQ(types, (std::vector<std::string>{"GRID", "DIST", "ALRT", "TLSG", "SGHI", "SAPL", "OAPL", "BAKE"}));
  // The helper reads the same table as the loader.
  const auto table = nav::readTable(good());
  ASSERT_TRUE(table.has_value());
  ASSERT_EQ(table->size(), loaded->sections().size());
  for (std::size_t i = 0; i < table->size(); ++i) {
    EXPECT_EQ((*table)[i].offset, loaded->sections()[i].offset);
    EXPECT_EQ((*table)[i].size, loaded->sections()[i].size);
    EXPECT_EQ((*table)[i].crc, loaded->sections()[i].crc32);
    EXPECT_EQ((*table)[i].critical(), loaded->sections()[i].critical);
    EXPECT_TRUE(loaded->sections()[i].known);
    EXPECT_EQ(loaded->sections()[i].offset % 64, 0u);
  }
  EXPECT_FALSE(loaded->sections().back().critical);  // BAKE is optional
  // Resealing an untouched file changes nothing; assembling its sections again neither.
  Bytes copy = good();
  ASSERT_TRUE(nav::reseal(copy));
  EXPECT_EQ(copy, good());
  EXPECT_EQ(nav::assemble(nav::splitSections(good())), good());
}

TEST_F(NavAssetCorruption, EveryTruncationIsAnErrorNamingTheFile) {
  const Bytes& file = good();
  ASSERT_LT(file.size(), 64u * 1024);
  for (std::size_t length = 0; length < file.size(); ++length) {
    const Bytes prefix(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(length));
    Result<NavAsset> loaded = NavAsset::load(prefix.empty() ? nullptr : prefix.data(), prefix.size(), "cut.nav");
    ASSERT_FALSE(loaded.ok()) << "prefix of " << length << " bytes loaded";
    ASSERT_NE(loaded.message().find("cut.nav"), std::string::npos) << loaded.message();
    if (length >= 8 && length < 64) {
      ASSERT_NE(loaded.message().find("truncated"), std::string::npos) << loaded.message();
    }
    if (length >= 64) {
      ASSERT_NE(loaded.message().find("file_size"), std::string::npos) << loaded.message();
    }
  }
}

TEST_F(NavAssetCorruption, EveryFlipInTheHeaderAndTableIsRejected) {
  const Bytes& file = good();
  const std::size_t tableEnd = nav::kHeaderSize + nav::sectionCount(file) * nav::kEntrySize;
  for (std::size_t at = 0; at < tableEnd; ++at)
    for (std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
      Bytes damaged = file;
      damaged[at] ^= mask;
      ASSERT_TRUE(rejects(damaged, {})) << "byte " << at << " ^ " << int(mask);
    }
}

TEST_F(NavAssetCorruption, FlipsInsideEverySectionFailItsCrc) {
  const Bytes& file = good();
  const auto table = nav::readTable(file);
  ASSERT_TRUE(table.has_value());
  for (const nav::SectionEntry& section : *table) {
    ASSERT_GT(section.size, 0u);
    const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(section.size) / 97);
    for (std::size_t i = 0; i < section.size; i += step) {
      Bytes damaged = file;
      damaged[static_cast<std::size_t>(section.offset) + i] ^= 0x10;
      ASSERT_TRUE(rejects(damaged, {"section " + section.type, "CRC-32"})) << section.type << " byte " << i;
    }
  }
  // The file CRC alone: a flip compensated in the section CRC but not in the file's.
  Bytes damaged = file;
  const nav::SectionEntry grid = table->front();
  damaged[static_cast<std::size_t>(grid.offset) + 1] ^= 0x04;
  nav::putU32(damaged, grid.entryAt + 24,
              nav::crc32Range(damaged.data() + grid.offset, static_cast<std::size_t>(grid.size)));
  EXPECT_TRUE(rejects(damaged, {"file_crc32"}));
}

TEST_F(NavAssetCorruption, WrongMagicIsNotANavAsset) {
  Bytes damaged = good();
  damaged[1] = 'X';
  EXPECT_TRUE(rejects(damaged, {"not a .nav asset"}));
  Bytes text = good();
  text[4] = '\n';  // the CR of the magic, as a text-mode copy would leave it
  EXPECT_TRUE(rejects(text, {"magic"}));
  const std::string png = "\x89PNG\r\n\x1a\n and more bytes";
  EXPECT_TRUE(rejects(Bytes(png.begin(), png.end()), {"not a .nav asset"}));
}

TEST_F(NavAssetCorruption, UnsupportedVersionsAreNamed) {
  for (std::uint32_t version : {0u, 2u, 0xFFFFFFFFu}) {
    Bytes damaged = good();
    nav::putU32(damaged, nav::kVersionOffset, version);
    ASSERT_TRUE(nav::reseal(damaged));
    EXPECT_TRUE(rejects(damaged, {"'version' is " + std::to_string(version)})) << version;
  }
  Bytes newer = good();
  nav::putU32(newer, nav::kVersionOffset, 2);
  nav::reseal(newer);
  EXPECT_TRUE(rejects(newer, {"newer"}));
}

TEST_F(NavAssetCorruption, AnUnknownCriticalSectionIsRejectedByType) {
  const Bytes crafted = nav::insertSection(good(), 3, "ZQXW", true, Bytes{1, 2, 3, 4, 5});
  EXPECT_TRUE(rejects(crafted, {"critical section ZQXW", "unknown"}));
}

std::vector<std::string> warnings;
void recordWarning(LogLevel level, const char* message) {
  if (level == LogLevel::Warning) warnings.emplace_back(message);
}

TEST_F(NavAssetCorruption, AnUnknownOptionalSectionIsSkipped) {
  const Bytes crafted = nav::insertSection(good(), 2, "XTRA", false, Bytes(100, 0x5A));
  warnings.clear();
  setLogHandler(&recordWarning);
  Result<NavAsset> loaded = loadBytes(crafted);
  setLogHandler(nullptr);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  // The host hears of the skip through its log handler, naming the file and the section.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("skipped the optional section XTRA"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(" unknown to this runtime"), std::string::npos) << warnings[0];
  EXPECT_EQ(warnings[0].rfind("test.nav: ", 0), 0u) << warnings[0];
  ASSERT_EQ(loaded->sections().size(), 9u);
  const NavSectionInfo& extra = loaded->sections()[2];
  EXPECT_EQ(extra.type, "XTRA");
  EXPECT_FALSE(extra.known);
  EXPECT_FALSE(extra.critical);
  EXPECT_EQ(extra.size, 100u);
  for (const NavSectionInfo& s : loaded->sections())
    if (s.type != "XTRA") {
      EXPECT_TRUE(s.known) << s.type;
    }
  Result<NavAsset> plain = loadBytes(good());
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(loaded->serialize(), plain->serialize());  // skipped, not kept
  // An empty optional section at the very end too.
  Result<NavAsset> atEnd = loadBytes(nav::appendSection(good(), "NOTE", false, {}));
  ASSERT_TRUE(atEnd.ok()) << atEnd.message();
  EXPECT_FALSE(atEnd->sections().back().known);
}

TEST_F(NavAssetCorruption, NonzeroPaddingIsRejected) {
  const auto table = nav::readTable(good());
  ASSERT_TRUE(table.has_value());
  int gaps = 0;
  std::size_t previousEnd = nav::kHeaderSize + table->size() * nav::kEntrySize;
  for (const nav::SectionEntry& section : *table) {
    if (section.offset > previousEnd) {
      Bytes damaged = good();
      damaged[section.offset - 1] = 0x01;
      ASSERT_TRUE(nav::reseal(damaged));
      EXPECT_TRUE(rejects(damaged, {"padding before section " + section.type})) << section.type;
      ++gaps;
    }
    previousEnd = static_cast<std::size_t>(section.offset + section.size);
  }
  EXPECT_GE(gaps, 3);
}

TEST_F(NavAssetCorruption, DuplicateSectionsAreRejected) {
  for (const char* type : {"BAKE", "GRID", "SAPL"}) {
    const auto sections = nav::splitSections(good());
    Bytes copy;
    bool critical = true;
    for (const auto& s : sections)
      if (s.type == type) copy = s.bytes, critical = s.critical;
    const Bytes crafted = nav::appendSection(good(), type, critical, copy);
    EXPECT_TRUE(rejects(crafted, {std::string("section ") + type + " appears twice"})) << type;
  }
}

TEST_F(NavAssetCorruption, AFileSizeMismatchIsRejected) {
  Bytes longer = good();
  nav::putU64(longer, nav::kFileSizeOffset, good().size() + 64);
  nav::reseal(longer);
  EXPECT_TRUE(rejects(longer, {"file_size", "truncated"}));
  Bytes shorter = good();
  nav::putU64(shorter, nav::kFileSizeOffset, good().size() - 1);
  nav::reseal(shorter);
  EXPECT_TRUE(rejects(shorter, {"file_size"}));
  // Bytes appended after the last section (file_size adjusted, CRCs valid).
  Bytes appended = good();
  appended.insert(appended.end(), 64, 0);
  nav::putU64(appended, nav::kFileSizeOffset, appended.size());
  nav::reseal(appended);
  EXPECT_TRUE(rejects(appended, {"follow the last section"}));
}

TEST_F(NavAssetCorruption, MissingRequiredSectionsAndGraphsAreRejected) {
  for (const char* type : {"GRID", "DIST", "ALRT", "SAPL", "OAPL", "TLSG"}) {
    auto sections = nav::splitSections(good());
    std::erase_if(sections, [&](const nav::RawSection& s) { return s.type == type; });
    EXPECT_TRUE(rejects(nav::assemble(sections), {})) << type;
  }
  auto sections = nav::splitSections(good());
  std::erase_if(sections, [](const nav::RawSection& s) { return s.type == "GRID"; });
  EXPECT_TRUE(rejects(nav::assemble(sections), {"required section GRID"}));
  // BAKE is optional: without it the asset loads with no bake info.
  auto noBake = nav::splitSections(good());
  std::erase_if(noBake, [](const nav::RawSection& s) { return s.type == "BAKE"; });
  Result<NavAsset> loaded = loadBytes(nav::assemble(noBake));
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  EXPECT_TRUE(loaded->bakeInfo().empty());
}

TEST_F(NavAssetCorruption, TwoGraphsOrAHierarchyWithoutItsTwoLevelGraphAreRejected) {
  const Bytes simple = smallAssetBytes(NavGraphKind::Simple);
  nav::Bytes ssgr;
  for (const auto& s : nav::splitSections(simple))
    if (s.type == "SSGR") ssgr = s.bytes;
  ASSERT_FALSE(ssgr.empty());
  EXPECT_TRUE(rejects(nav::insertSection(good(), 3, "SSGR", true, ssgr), {"one graph"}));
  auto noTwoLevel = nav::splitSections(good());
  std::erase_if(noTwoLevel, [](const nav::RawSection& s) { return s.type == "TLSG"; });
  EXPECT_TRUE(rejects(nav::assemble(noTwoLevel), {"one graph"}));
  auto sghiOnSimple = nav::splitSections(simple);
  for (const auto& s : nav::splitSections(good()))
    if (s.type == "SGHI") sghiOnSimple.insert(sghiOnSimple.begin() + 4, s);
  EXPECT_TRUE(rejects(nav::assemble(sghiOnSimple), {"one graph"}));
}

TEST_F(NavAssetCorruption, UnknownFlagsAndReservedFieldsAreRejected) {
  const auto table = nav::readTable(good());
  ASSERT_TRUE(table.has_value());
  Bytes flags = good();
  nav::putU32(flags, (*table)[1].entryAt + 4, 3);
  nav::reseal(flags);
  EXPECT_TRUE(rejects(flags, {"section DIST", "'flags'"}));
  Bytes reserved = good();
  nav::putU32(reserved, (*table)[1].entryAt + 28, 1);
  nav::reseal(reserved);
  EXPECT_TRUE(rejects(reserved, {"section DIST", "'reserved'"}));
  Bytes header = good();
  header[50] = 1;
  nav::reseal(header);
  EXPECT_TRUE(rejects(header, {"reserved bytes"}));
  Bytes fileFlags = good();
  nav::putU32(fileFlags, 36, 1);
  nav::reseal(fileFlags);
  EXPECT_TRUE(rejects(fileFlags, {"'flags'"}));
  Bytes misaligned = good();
  nav::putU64(misaligned, (*table)[2].entryAt + 8, (*table)[2].offset + 8);
  nav::reseal(misaligned);
  EXPECT_TRUE(rejects(misaligned, {"section ALRT", "64-byte boundary"}));
  Bytes zeroCount = good();
  nav::putU32(zeroCount, nav::kSectionCountOffset, 0);
  nav::reseal(zeroCount);
  EXPECT_TRUE(rejects(zeroCount, {"section_count"}));
}

TEST(NavAssetLoadErrors, NullMissingAndFolder) {
  Result<NavAsset> none = NavAsset::load(nullptr, 0, "empty.nav");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("empty.nav"), std::string::npos) << none.message();
  Result<NavAsset> nullWithSize = NavAsset::load(nullptr, 100, "null.nav");
  ASSERT_FALSE(nullWithSize.ok());
  EXPECT_NE(nullWithSize.message().find("null.nav"), std::string::npos);

  const std::string dir = scratchDir("nav_asset_load_errors");
  const std::string missing = dir + "/missing.nav";
  Result<NavAsset> absent = NavAsset::loadFile(missing);
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.message().find(missing), std::string::npos) << absent.message();

  const Bytes good = smallAssetBytes();
  const std::string path = dir + "/good.nav";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(good.data()), static_cast<std::streamsize>(good.size()));
  }
  Result<NavAsset> fromFile = NavAsset::loadFile(path);
  ASSERT_TRUE(fromFile.ok()) << fromFile.message();
  EXPECT_EQ(fromFile->serialize(), good);
  std::filesystem::resize_file(path, good.size() - 10);
  Result<NavAsset> cut = NavAsset::loadFile(path);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.message().find(path), std::string::npos) << cut.message();
}

// Kept separate: on ext4 an ifstream opens a folder, and its end offset is huge.
TEST(NavAssetLoadErrors, AFolderIsAnErrorNotAnException) {
  const std::string dir = scratchDir("nav_asset_folder");
  Result<NavAsset> folder = Error{"not run"};
  try {
    folder = NavAsset::loadFile(dir);
  } catch (const std::exception& e) {
    FAIL() << "BUG: NavAsset::loadFile(folder) threw " << typeid(e).name() << ": " << e.what();
  }
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.message().find(dir), std::string::npos) << folder.message();
}

}  // namespace
}  // namespace sgrl::test
