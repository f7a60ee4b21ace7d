#pragma once
// Little-endian byte encoding of the .nav asset (docs/asset-format.md): explicit widths,
// never a raw struct dump. Arrays are a u64 element count, zero padding up to the next
// multiple of 8 bytes (from the start of the section, which is 64-byte aligned in the
// file), then the elements; so every array can be read in place from a mapped file.
//
// ByteReader checks every read against the bytes that remain before it touches or
// allocates anything, and keeps the first error (the field that failed) so that a
// section is parsed straight through and checked once at the end.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sgrl::asset {

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(value); }
  void u16(std::uint16_t value);
  void u32(std::uint32_t value);
  void u64(std::uint64_t value);
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
  void f64(double value);
  /// u32 byte length, then the bytes (no terminator, no padding).
  void string(const std::string& text);
  /// u64 count, padding to 8, then the elements little-endian.
  template <class T>
  void array(const std::vector<T>& values) {
    arrayHeader(values.size());
    appendElements(values.data(), values.size(), sizeof(T));
  }
  /// Zero bytes up to the next multiple of `alignment` (a power of two).
  void padTo(std::size_t alignment);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  void arrayHeader(std::size_t count);
  void appendElements(const void* data, std::size_t count, std::size_t elementSize);
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  /// where: "<file>: section GRID", the prefix of every error message.
  ByteReader(const std::uint8_t* data, std::size_t size, std::string where)
      : data_(data), size_(size), where_(std::move(where)) {}

  std::uint8_t u8(const char* field);
  std::uint16_t u16(const char* field);
  std::uint32_t u32(const char* field);
  std::uint64_t u64(const char* field);
  std::int32_t i32(const char* field) { return static_cast<std::int32_t>(u32(field)); }
  double f64(const char* field);
  /// A string of at most maxLength bytes.
  std::string string(const char* field, std::size_t maxLength = 4096);
  /// An array whose count must equal expectedCount (kAnyCount: any count that fits the
  /// remaining bytes). Elements of 1, 2, 4 or 8 bytes.
  static constexpr std::uint64_t kAnyCount = ~std::uint64_t{0};
  template <class T>
  bool array(const char* field, std::vector<T>& out, std::uint64_t expectedCount = kAnyCount) {
    std::size_t count = 0;
    if (!arrayHeader(field, sizeof(T), expectedCount, count)) return false;
    out.resize(count);
    readElements(out.data(), count, sizeof(T));
    return true;
  }

  /// Records an error for field unless one is recorded already; returns false.
  bool fail(const char* field, const std::string& problem);
  bool failed() const { return !error_.empty(); }
  /// "<where>, field '<field>': <problem>" of the first failure.
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return size_ - position_; }
  /// Fails unless every byte was read (trailing bytes mean a different layout).
  bool expectEnd();

 private:
  bool take(const char* field, std::size_t count);
  bool arrayHeader(const char* field, std::size_t elementSize, std::uint64_t expectedCount, std::size_t& count);
  void readElements(void* out, std::size_t count, std::size_t elementSize);

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
  std::string where_;
  std::string error_;
};

}  // namespace sgrl::asset
