#pragma once
// The container of a .nav file (docs/asset-format.md): a 64-byte header, the section
// table, and the sections on 64-byte boundaries, each with its own CRC-32, the whole
// file with one more. Knows nothing of what the sections hold.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sgrl/nav_asset.h"
#include "sgrl/result.h"

namespace sgrl::asset {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'N', 'A', 'V', '\r', '\n', 0x1A, '\n'};
inline constexpr std::size_t kHeaderSize = 64;
inline constexpr std::size_t kSectionEntrySize = 32;
inline constexpr std::size_t kSectionAlignment = 64;
inline constexpr std::size_t kFileCrcOffset = 32;  ///< the header's CRC field, taken as zero when computing it
inline constexpr std::uint32_t kCriticalFlag = 1;
/// Sections a file may hold at most (a bound on the table a reader accepts).
inline constexpr std::uint32_t kMaxSections = 256;

struct SectionBytes {
  std::string type;  ///< four characters
  bool critical = true;
  std::vector<std::uint8_t> bytes;
};

/// Lays out header, table and sections (zero padding between them) with all CRCs.
std::vector<std::uint8_t> assembleFile(const std::vector<SectionBytes>& sections, std::uint32_t version);

struct ParsedSection {
  NavSectionInfo info;
  const std::uint8_t* data = nullptr;  ///< info.size bytes inside the parsed buffer
};

struct ParsedContainer {
  std::uint32_t version = 0;
  std::vector<ParsedSection> sections;  ///< in table order
};

/// Checks magic, version, sizes, the table (bounds, alignment, order, no overlap, zero
/// padding and reserved fields, unique types) and every CRC. source names the file.
Result<ParsedContainer> parseContainer(const std::uint8_t* data, std::size_t size, const std::string& source);

/// CRC-32 (ISO-HDLC, as zlib and PNG) of bytes.
std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size);

}  // namespace sgrl::asset
