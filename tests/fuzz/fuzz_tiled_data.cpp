// Fuzzes Tiled layer-data decoding (decodeTiledData: CSV, base64, zlib, gzip, zstd)
// directly, which reaches the decompressors faster than whole maps do.
// Input layout: byte 0 picks the encoding, byte 1 the compression, bytes 2-3 the tile
// count (1..4096, little-endian modulo 4096 plus 1), the rest is the layer text.
// Contract: exactly `count` GIDs with the flip flags cleared, or an error naming the source.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "import/tiled_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgrl::fuzz;
  if (size < 4) return 0;
  static const char* const encodings[] = {"csv", "base64", "xml"};
  static const char* const compressions[] = {"", "zlib", "gzip", "zstd", "lzma"};
  sgrl::tools::detail::TiledEncoding encoding;
  encoding.encoding = encodings[data[0] % 3];
  encoding.compression = compressions[data[1] % 5];
  const std::int64_t count = 1 + ((data[2] | (data[3] << 8)) % 4096);
  const std::string source = "fuzz-input.tmj";
  const auto result =
      sgrl::tools::detail::decodeTiledData(asText(data + 4, size - 4), encoding, count, source, "fuzz layer");
  checkOkOrNamedError(result, source);
  if (!result.ok()) return 0;
  check(encoding.encoding != "xml" && encoding.compression != "lzma", "an unsupported encoding was accepted");
  check(encoding.encoding != "csv" || encoding.compression.empty(), "csv with compression was accepted");
  check(static_cast<std::int64_t>(result->size()) == count, "decoded GID count differs from the tile count");
  for (std::uint32_t gid : *result) check(gid <= sgrl::tools::detail::kTiledGidMask, "a GID kept its flip flags");
  return 0;
}
