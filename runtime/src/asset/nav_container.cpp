#include "asset/nav_container.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "asset/byte_io.h"

namespace sgrl::asset {
namespace {

std::size_t alignUp(std::size_t value, std::size_t alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

// zlib's lengths are 32-bit on some platforms: feed it in chunks.
std::uint32_t crcUpdate(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  uLong value = crc;
  while (size > 0) {
    const std::size_t chunk = std::min<std::size_t>(size, std::size_t{1} << 30);
    value = crc32(value, data, static_cast<uInt>(chunk));
    data += chunk;
    size -= chunk;
  }
  return static_cast<std::uint32_t>(value);
}

std::uint32_t crcCombine(std::uint32_t first, std::uint32_t second, std::size_t secondSize) {
  return static_cast<std::uint32_t>(crc32_combine64(first, second, static_cast<z_off64_t>(secondSize)));
}

bool isPrintableType(const std::uint8_t* type) {
  for (int i = 0; i < 4; ++i)
    if (type[i] < 0x20 || type[i] > 0x7E) return false;
  return true;
}

std::string hex32(std::uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

constexpr const char* kRebake = "bake the level again with sgrl bake";

}  // namespace

std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size) { return crcUpdate(0, data, size); }

std::vector<std::uint8_t> assembleFile(const std::vector<SectionBytes>& sections, std::uint32_t version) {
  std::vector<std::uint64_t> offsets;
  std::size_t end = kHeaderSize + sections.size() * kSectionEntrySize;
  for (const SectionBytes& section : sections) {
    end = alignUp(end, kSectionAlignment);
    offsets.push_back(end);
    end += section.bytes.size();
  }

  ByteWriter header;
  for (std::uint8_t b : kMagic) header.u8(b);
  header.u32(version);
  header.u32(static_cast<std::uint32_t>(kHeaderSize));
  header.u64(end);
  header.u32(static_cast<std::uint32_t>(sections.size()));
  header.u32(static_cast<std::uint32_t>(kHeaderSize));  // section table offset
  header.u32(0);                                        // file CRC, filled in below
  header.u32(0);                                        // flags
  header.padTo(kHeaderSize);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const SectionBytes& section = sections[i];
    for (int c = 0; c < 4; ++c) header.u8(static_cast<std::uint8_t>(section.type[static_cast<std::size_t>(c)]));
    header.u32(section.critical ? kCriticalFlag : 0);
    header.u64(offsets[i]);
    header.u64(section.bytes.size());
    header.u32(crc32Of(section.bytes.data(), section.bytes.size()));
    header.u32(0);
  }

  std::vector<std::uint8_t> file = std::move(header.bytes());
  file.resize(end, 0);
  for (std::size_t i = 0; i < sections.size(); ++i)
    if (!sections[i].bytes.empty())
      std::memcpy(file.data() + offsets[i], sections[i].bytes.data(), sections[i].bytes.size());
  const std::uint32_t crc = crc32Of(file.data(), file.size());  // the CRC field is still zero
  for (int i = 0; i < 4; ++i)
    file[kFileCrcOffset + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  return file;
}

Result<ParsedContainer> parseContainer(const std::uint8_t* data, std::size_t size, const std::string& source) {
  const auto error = [&](const std::string& what) { return Error{source + ": " + what, ErrorCode::BadAsset}; };
  if (size < kHeaderSize) {
    if (size >= 4 && std::memcmp(data, kMagic, 4) != 0)
      return error("not a .nav asset (it does not start with the .nav magic bytes); bake one with sgrl bake");
    return error("is " + std::to_string(size) +
                 " bytes, shorter than the 64-byte .nav header (the file is truncated); " + kRebake);
  }
  if (std::memcmp(data, kMagic, sizeof kMagic) != 0) {
    if (std::memcmp(data + 1, kMagic + 1, 3) == 0)
      return error(
          "the header's magic bytes are damaged (line-end or text-mode conversion?); copy the file as binary "
          "or " +
          std::string(kRebake));
    return error("not a .nav asset (it does not start with the .nav magic bytes); bake one with sgrl bake");
  }
  ByteReader header(data + sizeof kMagic, kHeaderSize - sizeof kMagic, source + ": header");
  ParsedContainer parsed;
  parsed.version = header.u32("version");
  const std::uint32_t headerSize = header.u32("header_size");
  const std::uint64_t fileSize = header.u64("file_size");
  const std::uint32_t sectionCount = header.u32("section_count");
  const std::uint32_t tableOffset = header.u32("section_table_offset");
  const std::uint32_t fileCrc = header.u32("file_crc32");
  const std::uint32_t flags = header.u32("flags");
  if (parsed.version == 0 || parsed.version > NavAsset::kFormatVersion)
    return error("header field 'version' is " + std::to_string(parsed.version) +
                 "; this runtime reads format versions 1.." + std::to_string(NavAsset::kFormatVersion) +
                 (parsed.version > NavAsset::kFormatVersion
                      ? " (the asset was baked by a newer sgrl): update the runtime or bake it with this sgrl's tools"
                      : ": " + std::string(kRebake)));
  if (headerSize != kHeaderSize || tableOffset != kHeaderSize)
    return error("header fields 'header_size' / 'section_table_offset' are " + std::to_string(headerSize) + " / " +
                 std::to_string(tableOffset) + ", expected 64 / 64 in version 1 (the file is damaged); " + kRebake);
  if (fileSize != size)
    return error("header field 'file_size' says " + std::to_string(fileSize) + " bytes but the file has " +
                 std::to_string(size) +
                 (fileSize > size ? " (the file is truncated); " : " (bytes were added or the file is damaged); ") +
                 kRebake);
  if (flags != 0)
    return error("header field 'flags' is " + hex32(flags) + "; version 1 defines none (the file is damaged); " +
                 kRebake);
  for (std::size_t i = 40; i < kHeaderSize; ++i)
    if (data[i] != 0)
      return error("the header's reserved bytes are not zero (the file is damaged); " + std::string(kRebake));
  if (sectionCount == 0 || sectionCount > kMaxSections)
    return error("header field 'section_count' is " + std::to_string(sectionCount) + ", expected 1.." +
                 std::to_string(kMaxSections) + " (the file is damaged); " + kRebake);
  const std::size_t tableEnd = kHeaderSize + std::size_t{sectionCount} * kSectionEntrySize;
  if (tableEnd > size)
    return error("the section table of " + std::to_string(sectionCount) + " entries runs past the end of the file " +
                 "(the file is truncated); " + kRebake);

  // Whole-file CRC: header with its CRC field as zero, then the rest, one pass over the
  // bytes; each section's own CRC is computed on the way and combined in.
  static constexpr std::uint8_t kZero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crcUpdate(0, data, kFileCrcOffset);
  crc = crcUpdate(crc, kZero, 4);
  crc = crcUpdate(crc, data + kFileCrcOffset + 4, tableEnd - kFileCrcOffset - 4);
  std::size_t position = tableEnd;
  for (std::uint32_t i = 0; i < sectionCount; ++i) {
    const std::uint8_t* entry = data + kHeaderSize + std::size_t{i} * kSectionEntrySize;
    const std::string label = "section table entry " + std::to_string(i);
    ByteReader reader(entry + 4, kSectionEntrySize - 4, source + ": " + label);
    ParsedSection section;
    if (!isPrintableType(entry))
      return error(label + ": field 'type' is not four printable characters (the file is damaged); " + kRebake);
    section.info.type.assign(reinterpret_cast<const char*>(entry), 4);
    const std::uint32_t sectionFlags = reader.u32("flags");
    section.info.offset = reader.u64("offset");
    section.info.size = reader.u64("size");
    section.info.crc32 = reader.u32("crc32");
    const std::uint32_t reserved = reader.u32("reserved");
    const std::string name = "section " + section.info.type;
    if (sectionFlags & ~kCriticalFlag)
      return error(name + ": field 'flags' is " + hex32(sectionFlags) + "; version 1 defines only bit 0 (critical) " +
                   "(the file is damaged); " + kRebake);
    if (reserved != 0) return error(name + ": field 'reserved' is not zero (the file is damaged); " + kRebake);
    section.info.critical = (sectionFlags & kCriticalFlag) != 0;
    for (const ParsedSection& earlier : parsed.sections)
      if (earlier.info.type == section.info.type)
        return error(name + " appears twice in the section table (the file is damaged); " + kRebake);
    if (section.info.offset % kSectionAlignment != 0 || section.info.offset < position || section.info.offset > size ||
        section.info.size > size - section.info.offset)
      return error(name + ": offset " + std::to_string(section.info.offset) + " and size " +
                   std::to_string(section.info.size) + " do not lie on a 64-byte boundary after the previous section " +
                   "and inside the file of " + std::to_string(size) + " bytes (the file is truncated or damaged); " +
                   kRebake);
    const std::size_t offset = static_cast<std::size_t>(section.info.offset);
    const std::size_t length = static_cast<std::size_t>(section.info.size);
    for (std::size_t p = position; p < offset; ++p)
      if (data[p] != 0)
        return error("the padding before " + name + " is not zero (the file is damaged); " + std::string(kRebake));
    crc = crcUpdate(crc, data + position, offset - position);
    const std::uint32_t sectionCrc = crcUpdate(0, data + offset, length);
    if (sectionCrc != section.info.crc32)
      return error(name + ": CRC-32 is " + hex32(sectionCrc) + " but the table says " + hex32(section.info.crc32) +
                   " (the section is damaged); " + kRebake);
    crc = crcCombine(crc, sectionCrc, length);
    section.data = data + offset;
    position = offset + length;
    parsed.sections.push_back(section);
  }
  if (position != size)
    return error(std::to_string(size - position) + " bytes follow the last section (the file is damaged); " +
                 std::string(kRebake));
  if (crc != fileCrc)
    return error("header field 'file_crc32' is " + hex32(fileCrc) + " but the file's CRC-32 is " + hex32(crc) +
                 " (the file is damaged); " + kRebake);
  return parsed;
}

}  // namespace sgrl::asset
