#pragma once
// Test helpers on the raw bytes of a .nav asset, written from the format (the 64-byte
// header, the 32-byte section table entries, sections on 64-byte boundaries, CRC-32 per
// section and for the whole file with the header's CRC field taken as zero), never by
// calling the runtime's own container code. They let tests and the fuzz harness edit a
// file and then reseal it, so that structural checks (not only the CRCs) are exercised.
//
//   header: magic[8] version:u32@8 header_size:u32@12 file_size:u64@16
//           section_count:u32@24 section_table_offset:u32@28 file_crc32:u32@32
//           flags:u32@36 reserved[24]@40
//   entry:  type[4] flags:u32 offset:u64 size:u64 crc32:u32 reserved:u32   (32 bytes)
//   arrays inside sections: u64 count, zero padding to a multiple of 8 (from the
//   section start), then the elements, little-endian.

#include <zlib.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace sgrl::test::nav {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kMagic[8] = {0x89, 'N', 'A', 'V', '\r', '\n', 0x1A, '\n'};
inline constexpr std::size_t kHeaderSize = 64;
inline constexpr std::size_t kEntrySize = 32;
inline constexpr std::size_t kAlignment = 64;
inline constexpr std::size_t kVersionOffset = 8;
inline constexpr std::size_t kFileSizeOffset = 16;
inline constexpr std::size_t kSectionCountOffset = 24;
inline constexpr std::size_t kFileCrcOffset = 32;
inline constexpr std::uint32_t kCritical = 1;

// ----------------------------------------------------------------- little-endian access

inline std::uint64_t getLE(const Bytes& b, std::size_t at, int width) {
  std::uint64_t v = 0;
  for (int i = 0; i < width; ++i) v |= static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}
inline void putLE(Bytes& b, std::size_t at, std::uint64_t v, int width) {
  for (int i = 0; i < width; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint32_t getU32(const Bytes& b, std::size_t at) { return static_cast<std::uint32_t>(getLE(b, at, 4)); }
inline std::uint64_t getU64(const Bytes& b, std::size_t at) { return getLE(b, at, 8); }
inline void putU32(Bytes& b, std::size_t at, std::uint32_t v) { putLE(b, at, v, 4); }
inline void putU64(Bytes& b, std::size_t at, std::uint64_t v) { putLE(b, at, v, 8); }
inline double getF64(const Bytes& b, std::size_t at) {
  const std::uint64_t raw = getU64(b, at);
  double d;
  std::memcpy(&d, &raw, 8);
  return d;
}
inline void putF64(Bytes& b, std::size_t at, double d) {
  std::uint64_t raw;
  std::memcpy(&raw, &d, 8);
  putU64(b, at, raw);
}

/// zlib's CRC-32 of a byte range (chunked: zlib lengths are 32-bit).
inline std::uint32_t crc32Range(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
  uLong value = crc;
  while (size > 0) {
    const std::size_t chunk = std::min<std::size_t>(size, std::size_t{1} << 30);
    value = ::crc32(value, data, static_cast<uInt>(chunk));
    data += chunk;
    size -= chunk;
  }
  return static_cast<std::uint32_t>(value);
}

// ----------------------------------------------------------------- the section table

struct SectionEntry {
  std::string type;
  std::uint32_t flags = 0;
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  std::uint32_t crc = 0;
  std::size_t entryAt = 0;  ///< where the entry starts in the file
  bool critical() const { return (flags & kCritical) != 0; }
};

inline std::uint32_t sectionCount(const Bytes& b) { return getU32(b, kSectionCountOffset); }

/// The table as stored, or nullopt when the header is too short or the table (as its
/// section_count says, at most 4096 entries) does not fit in the file. Entries are not
/// checked against the file.
inline std::optional<std::vector<SectionEntry>> readTable(const Bytes& b) {
  if (b.size() < kHeaderSize) return std::nullopt;
  const std::uint32_t count = sectionCount(b);
  if (count > 4096 || kHeaderSize + std::size_t{count} * kEntrySize > b.size()) return std::nullopt;
  std::vector<SectionEntry> table;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t at = kHeaderSize + std::size_t{i} * kEntrySize;
    SectionEntry e;
    e.type.assign(reinterpret_cast<const char*>(b.data() + at), 4);
    e.flags = getU32(b, at + 4);
    e.offset = getU64(b, at + 8);
    e.size = getU64(b, at + 16);
    e.crc = getU32(b, at + 24);
    e.entryAt = at;
    table.push_back(e);
  }
  return table;
}

/// The entry of the first section of type, or nullopt.
inline std::optional<SectionEntry> findSection(const Bytes& b, const std::string& type) {
  const auto table = readTable(b);
  if (!table) return std::nullopt;
  for (const SectionEntry& e : *table)
    if (e.type == type) return e;
  return std::nullopt;
}

/// The whole-file CRC as the format defines it: every byte, the CRC field as zero.
inline std::uint32_t fileCrc(const Bytes& b) {
  static constexpr std::uint8_t kZero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crc32Range(b.data(), kFileCrcOffset);
  crc = crc32Range(kZero, 4, crc);
  return crc32Range(b.data() + kFileCrcOffset + 4, b.size() - kFileCrcOffset - 4, crc);
}

/// Recomputes every section CRC (of sections that lie inside the file) and then the
/// whole-file CRC. False (bytes unchanged) when the header or table cannot be read.
inline bool reseal(Bytes& b) {
  const auto table = readTable(b);
  if (!table) return false;
  for (const SectionEntry& e : *table)
    if (e.offset <= b.size() && e.size <= b.size() - e.offset)
      putU32(b, e.entryAt + 24, crc32Range(b.data() + e.offset, static_cast<std::size_t>(e.size)));
  putU32(b, kFileCrcOffset, fileCrc(b));
  return true;
}

// ----------------------------------------------------------------- rebuilding files

struct RawSection {
  std::string type;  ///< four characters
  bool critical = true;
  Bytes bytes;
};

/// The sections of a well-formed file, in table order.
inline std::vector<RawSection> splitSections(const Bytes& b) {
  std::vector<RawSection> out;
  const auto table = readTable(b);
  if (!table) return out;
  for (const SectionEntry& e : *table) {
    RawSection s{e.type, e.critical(), {}};
    if (e.offset <= b.size() && e.size <= b.size() - e.offset)
      s.bytes.assign(b.begin() + static_cast<std::ptrdiff_t>(e.offset),
                     b.begin() + static_cast<std::ptrdiff_t>(e.offset + e.size));
    out.push_back(std::move(s));
  }
  return out;
}

/// Lays sections out as the format says (header, table, each section at the next
/// 64-byte boundary, zero padding) with correct sizes, offsets and CRCs.
inline Bytes assemble(const std::vector<RawSection>& sections, std::uint32_t version = 1) {
  const auto alignUp = [](std::size_t v) { return (v + kAlignment - 1) / kAlignment * kAlignment; };
  std::size_t end = kHeaderSize + sections.size() * kEntrySize;
  std::vector<std::size_t> offsets;
  for (const RawSection& s : sections) {
    end = alignUp(end);
    offsets.push_back(end);
    end += s.bytes.size();
  }
  Bytes b(end, 0);
  std::memcpy(b.data(), kMagic, 8);
  putU32(b, kVersionOffset, version);
  putU32(b, 12, static_cast<std::uint32_t>(kHeaderSize));
  putU64(b, kFileSizeOffset, end);
  putU32(b, kSectionCountOffset, static_cast<std::uint32_t>(sections.size()));
  putU32(b, 28, static_cast<std::uint32_t>(kHeaderSize));
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const std::size_t at = kHeaderSize + i * kEntrySize;
    for (std::size_t c = 0; c < 4; ++c)
      b[at + c] = c < sections[i].type.size() ? static_cast<std::uint8_t>(sections[i].type[c]) : ' ';
    putU32(b, at + 4, sections[i].critical ? kCritical : 0);
    putU64(b, at + 8, offsets[i]);
    putU64(b, at + 16, sections[i].bytes.size());
    if (!sections[i].bytes.empty())
      std::memcpy(b.data() + offsets[i], sections[i].bytes.data(), sections[i].bytes.size());
  }
  reseal(b);
  return b;
}

/// The file with one more section at table position index (clamped to the end).
inline Bytes insertSection(const Bytes& b, std::size_t index, const std::string& type, bool critical, Bytes payload) {
  std::vector<RawSection> sections = splitSections(b);
  index = std::min(index, sections.size());
  sections.insert(sections.begin() + static_cast<std::ptrdiff_t>(index),
                  RawSection{type, critical, std::move(payload)});
  return assemble(sections, getU32(b, kVersionOffset));
}
inline Bytes appendSection(const Bytes& b, const std::string& type, bool critical, Bytes payload) {
  return insertSection(b, ~std::size_t{0}, type, critical, std::move(payload));
}

/// The file with the payload of section type replaced (size, offsets and CRCs redone).
inline Bytes replaceSection(const Bytes& b, const std::string& type, Bytes payload) {
  std::vector<RawSection> sections = splitSections(b);
  for (RawSection& s : sections)
    if (s.type == type) s.bytes = std::move(payload);
  return assemble(sections, getU32(b, kVersionOffset));
}

// ----------------------------------------------------------------- walking a section

/// Reads the fields of one section in order, recording where each lies in the file, so
/// that a test can edit a named field. Positions are file offsets; padding before an
/// array is computed from the section start, as the format says.
class SectionCursor {
 public:
  SectionCursor(const Bytes& file, const SectionEntry& section)
      : file_(file), start_(static_cast<std::size_t>(section.offset)), position_(start_) {}
  /// File offset of the next field.
  std::size_t at() const { return position_; }
  std::size_t u32() { return advance(4); }
  std::size_t u64() { return advance(8); }
  std::size_t f64() { return advance(8); }
  /// A string: u32 length then the bytes; returns the offset of the length.
  std::size_t string() {
    const std::size_t at = advance(4);
    position_ += getU32(file_, at);
    return at;
  }
  struct Array {
    std::size_t countAt = 0;     ///< file offset of the u64 count
    std::size_t elementsAt = 0;  ///< file offset of element 0
    std::uint64_t count = 0;
    std::size_t elementSize = 0;
    std::size_t element(std::size_t i) const { return elementsAt + i * elementSize; }
  };
  Array array(std::size_t elementSize) {
    Array a;
    a.countAt = advance(8);
    a.count = getU64(file_, a.countAt);
    position_ += (8 - (position_ - start_) % 8) % 8;
    a.elementsAt = position_;
    a.elementSize = elementSize;
    position_ += static_cast<std::size_t>(a.count) * elementSize;
    return a;
  }

 private:
  std::size_t advance(std::size_t n) {
    const std::size_t at = position_;
    position_ += n;
    return at;
  }
  const Bytes& file_;
  std::size_t start_;
  std::size_t position_;
};

}  // namespace sgrl::test::nav
