#include "import/raster_size_check.h"

#include <cstdint>
#include <cstdlib>
#include <limits>

namespace sgrl::tools::detail {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::optional<std::string> pnmProblem(std::string_view bytes) {
  const int channels = bytes[1] == '5' ? 1 : 3;
  std::size_t pos = 2;
  std::int64_t values[3] = {0, 0, 0};  // width, height, maxval
  for (std::int64_t& value : values) {
    while (pos < bytes.size() && (isSpace(bytes[pos]) || bytes[pos] == '#')) {
      if (bytes[pos] == '#')
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      else
        ++pos;
    }
    const std::size_t digitsStart = pos;
    while (pos < bytes.size() && bytes[pos] >= '0' && bytes[pos] <= '9' && value < (std::int64_t{1} << 32))
      value = value * 10 + (bytes[pos++] - '0');
    if (pos == digitsStart) return std::string("PNM header is incomplete; expected width, height and maxval");
  }
  if (pos >= bytes.size() || !isSpace(bytes[pos])) return std::string("PNM header has no whitespace before the raster");
  ++pos;
  const std::int64_t sampleBytes = values[2] < 256 ? 1 : 2;
  const auto available = static_cast<std::int64_t>(bytes.size() - pos);
  // Each value is below 2^36, so width * height could overflow int64: such a raster is truncated.
  const std::int64_t rowBytes = values[0] * channels * sampleBytes;
  if (rowBytes > 0 && values[1] > std::numeric_limits<std::int64_t>::max() / rowBytes)
    return "PNM raster is truncated: " + std::to_string(available) + " bytes, expected " + std::to_string(values[0]) +
           " x " + std::to_string(values[1]) + " pixels of " + std::to_string(channels * sampleBytes) + " bytes";
  const std::int64_t needed = rowBytes * values[1];
  if (available < needed)
    return "PNM raster is truncated: " + std::to_string(available) + " bytes, expected " + std::to_string(needed);
  return std::nullopt;
}

std::uint32_t readU32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

std::uint16_t readU16(std::string_view bytes, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(bytes[at]) |
                                    (static_cast<unsigned char>(bytes[at + 1]) << 8));
}

std::optional<std::string> bmpProblem(std::string_view bytes) {
  if (bytes.size() < 26) return std::string("BMP header is truncated");
  const std::uint32_t rasterOffset = readU32(bytes, 10);
  const std::uint32_t infoSize = readU32(bytes, 14);
  std::int64_t width = 0, height = 0, bitsPerPixel = 0, compression = 0;
  if (infoSize == 12) {
    width = readU16(bytes, 18);
    height = readU16(bytes, 20);
    bitsPerPixel = readU16(bytes, 24);
  } else {
    if (bytes.size() < 34) return std::string("BMP header is truncated");
    width = static_cast<std::int32_t>(readU32(bytes, 18));
    height = static_cast<std::int32_t>(readU32(bytes, 22));
    bitsPerPixel = readU16(bytes, 28);
    compression = readU32(bytes, 30);
  }
  if (compression != 0 && compression != 3) return std::nullopt;  // run-length data: stb checks as it decodes
  const std::int64_t stride = ((std::llabs(width) * bitsPerPixel + 31) / 32) * 4;
  // stride reaches 2^44 and height 2^31, so the size could overflow int64: such a raster is truncated.
  if (stride > 0 && std::llabs(height) > (std::numeric_limits<std::int64_t>::max() - rasterOffset) / stride)
    return "BMP raster is truncated: file has " + std::to_string(bytes.size()) + " bytes, expected " +
           std::to_string(std::llabs(height)) + " rows of " + std::to_string(stride) + " bytes";
  const std::int64_t needed = static_cast<std::int64_t>(rasterOffset) + stride * std::llabs(height);
  if (static_cast<std::int64_t>(bytes.size()) < needed)
    return "BMP raster is truncated: file has " + std::to_string(bytes.size()) + " bytes, expected " +
           std::to_string(needed);
  return std::nullopt;
}

}  // namespace

std::optional<std::string> truncatedRasterProblem(std::string_view bytes) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '6')) return pnmProblem(bytes);
  if (bytes.size() >= 2 && bytes[0] == 'B' && bytes[1] == 'M') return bmpProblem(bytes);
  return std::nullopt;
}

}  // namespace sgrl::tools::detail
