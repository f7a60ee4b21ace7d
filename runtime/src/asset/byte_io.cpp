#include "asset/byte_io.h"

#include <bit>
#include <cstring>

namespace sgrl::asset {
namespace {

// Elements are stored little-endian; on a big-endian host each one is reversed.
void toLittleEndian(std::uint8_t* bytes, std::size_t count, std::size_t elementSize) {
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < count; ++i) {
      std::uint8_t* e = bytes + i * elementSize;
      for (std::size_t a = 0, b = elementSize - 1; a < b; ++a, --b) std::swap(e[a], e[b]);
    }
  } else {
    (void)bytes, (void)count, (void)elementSize;
  }
}

std::size_t padding(std::size_t position, std::size_t alignment) {
  return (alignment - position % alignment) % alignment;
}

}  // namespace

void ByteWriter::u16(std::uint16_t value) {
  for (int i = 0; i < 2; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void ByteWriter::u32(std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void ByteWriter::u64(std::uint64_t value) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void ByteWriter::f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }

void ByteWriter::string(const std::string& text) {
  u32(static_cast<std::uint32_t>(text.size()));
  bytes_.insert(bytes_.end(), text.begin(), text.end());
}

void ByteWriter::padTo(std::size_t alignment) { bytes_.resize(bytes_.size() + padding(bytes_.size(), alignment), 0); }

void ByteWriter::arrayHeader(std::size_t count) {
  u64(count);
  padTo(8);
}

void ByteWriter::appendElements(const void* data, std::size_t count, std::size_t elementSize) {
  const std::size_t at = bytes_.size();
  bytes_.resize(at + count * elementSize);
  if (count != 0) std::memcpy(bytes_.data() + at, data, count * elementSize);
  toLittleEndian(bytes_.data() + at, count, elementSize);
}

bool ByteReader::fail(const char* field, const std::string& problem) {
  if (error_.empty()) error_ = where_ + ", field '" + field + "': " + problem;
  return false;
}

bool ByteReader::take(const char* field, std::size_t count) {
  if (failed()) return false;
  if (count > remaining())
    return fail(field, "the section ends " + std::to_string(count - remaining()) +
                           " bytes too early (the file is truncated or damaged)");
  return true;
}

std::uint8_t ByteReader::u8(const char* field) {
  if (!take(field, 1)) return 0;
  return data_[position_++];
}
std::uint16_t ByteReader::u16(const char* field) {
  if (!take(field, 2)) return 0;
  std::uint16_t value = 0;
  for (int i = 0; i < 2; ++i) value = static_cast<std::uint16_t>(value | data_[position_++] << (8 * i));
  return value;
}
std::uint32_t ByteReader::u32(const char* field) {
  if (!take(field, 4)) return 0;
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value |= static_cast<std::uint32_t>(data_[position_++]) << (8 * i);
  return value;
}
std::uint64_t ByteReader::u64(const char* field) {
  if (!take(field, 8)) return 0;
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value |= static_cast<std::uint64_t>(data_[position_++]) << (8 * i);
  return value;
}
double ByteReader::f64(const char* field) { return std::bit_cast<double>(u64(field)); }

std::string ByteReader::string(const char* field, std::size_t maxLength) {
  const std::uint32_t length = u32(field);
  if (failed()) return {};
  if (length > maxLength) {
    fail(field, "a text of " + std::to_string(length) + " bytes is longer than the " + std::to_string(maxLength) +
                    " allowed (the file is damaged)");
    return {};
  }
  if (!take(field, length)) return {};
  std::string text(reinterpret_cast<const char*>(data_ + position_), length);
  position_ += length;
  return text;
}

bool ByteReader::arrayHeader(const char* field, std::size_t elementSize, std::uint64_t expectedCount,
                             std::size_t& count) {
  const std::uint64_t stored = u64(field);
  if (failed()) return false;
  const std::size_t pad = padding(position_, 8);
  if (!take(field, pad)) return false;
  for (std::size_t i = 0; i < pad; ++i)
    if (data_[position_ + i] != 0) return fail(field, "padding bytes are not zero (the file is damaged)");
  position_ += pad;
  if (expectedCount != kAnyCount && stored != expectedCount)
    return fail(field, "holds " + std::to_string(stored) + " entries, expected " + std::to_string(expectedCount));
  // Checked against the bytes present before anything is allocated.
  if (stored > remaining() / elementSize)
    return fail(field, "claims " + std::to_string(stored) + " entries of " + std::to_string(elementSize) +
                           " bytes but only " + std::to_string(remaining()) +
                           " bytes remain (the file is truncated or damaged)");
  count = static_cast<std::size_t>(stored);
  return true;
}

void ByteReader::readElements(void* out, std::size_t count, std::size_t elementSize) {
  if (count != 0) std::memcpy(out, data_ + position_, count * elementSize);
  toLittleEndian(static_cast<std::uint8_t*>(out), count, elementSize);
  position_ += count * elementSize;
}

bool ByteReader::expectEnd() {
  if (failed()) return false;
  if (remaining() != 0)
    return fail("(end)", std::to_string(remaining()) +
                             " bytes follow the last field (the layout does not match "
                             "this format version)");
  return true;
}

}  // namespace sgrl::asset
