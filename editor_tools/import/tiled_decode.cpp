// Layer data decoding for both Tiled formats: CSV, base64, zlib/gzip/zstd.
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

#include "import/import_text.h"
#include "import/tiled_common.h"

namespace sgrl::tools::detail {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Strict standard base64; whitespace anywhere is ignored (TMX indents it).
Result<std::string> decodeBase64(std::string_view text, const std::string& source, const std::string& where) {
  std::string symbols;
  symbols.reserve(text.size());
  for (char c : text)
    if (!isSpace(c)) symbols += c;
  if (symbols.size() % 4 != 0)
    return importError(source, where,
                       "base64 data has " + std::to_string(symbols.size()) + " characters; expected a multiple of 4");
  std::size_t padding = 0;
  while (padding < 2 && padding < symbols.size() && symbols[symbols.size() - 1 - padding] == '=') ++padding;
  std::string bytes;
  bytes.reserve(symbols.size() / 4 * 3);
  std::uint32_t accumulator = 0;
  int bits = 0;
  for (std::size_t i = 0; i < symbols.size() - padding; ++i) {
    const int value = base64Value(symbols[i]);
    if (value < 0)
      return importError(source, where,
                         "invalid base64 character " + quoted(std::string_view(&symbols[i], 1)) + " at symbol " +
                             std::to_string(i) + "; expected A-Z a-z 0-9 + / =");
    accumulator = (accumulator << 6) | static_cast<std::uint32_t>(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((accumulator >> bits) & 0xFFu);
    }
  }
  return bytes;
}

// Grows the output towards `expected` bytes; one byte more than expected means "too large".
Result<std::string> inflateBytes(std::string_view input, bool gzip, std::size_t expected, const std::string& source,
                                 const std::string& where) {
  z_stream stream{};
  if (inflateInit2(&stream, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK)
    return importError(source, where, "zlib initialisation failed");
  const auto cleanup = std::unique_ptr<z_stream, int (*)(z_stream*)>(&stream, inflateEnd);
  std::string output(std::min<std::size_t>(expected + 1, 1 << 16), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(input.data()));
  stream.avail_in = static_cast<uInt>(input.size());
  const char* name = gzip ? "gzip" : "zlib";
  while (true) {
    if (stream.total_out == output.size()) {
      if (output.size() > expected) break;
      output.resize(std::min<std::size_t>(expected + 1, output.size() * 2));
    }
    stream.next_out = reinterpret_cast<Bytef*>(output.data() + stream.total_out);
    stream.avail_out = static_cast<uInt>(output.size() - stream.total_out);
    const int status = inflate(&stream, Z_NO_FLUSH);
    if (status == Z_STREAM_END) break;
    if (status == Z_BUF_ERROR && stream.avail_in == 0)
      return importError(source, where, std::string(name) + " data is truncated");
    if (status != Z_OK && status != Z_BUF_ERROR)
      return importError(source, where,
                         std::string(name) + " data is corrupt (" +
                             (stream.msg ? stream.msg : "error " + std::to_string(status)) + ")");
  }
  if (stream.total_out != expected)
    return importError(
        source, where,
        std::string(name) + " data decompresses to " +
            (stream.total_out > expected ? "more than " + std::to_string(expected) : std::to_string(stream.total_out)) +
            " bytes; expected " + std::to_string(expected) + " (4 per tile)");
  output.resize(expected);
  return output;
}

Result<std::string> zstdBytes(std::string_view input, std::size_t expected, const std::string& source,
                              const std::string& where) {
  const auto context = std::unique_ptr<ZSTD_DCtx, std::size_t (*)(ZSTD_DCtx*)>(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!context) return importError(source, where, "zstd initialisation failed");
  std::string output(std::min<std::size_t>(expected + 1, 1 << 16), '\0');
  ZSTD_inBuffer in{input.data(), input.size(), 0};
  ZSTD_outBuffer out{output.data(), output.size(), 0};
  while (true) {
    if (out.pos == out.size) {
      if (out.size > expected) break;
      output.resize(std::min<std::size_t>(expected + 1, output.size() * 2));
      out.dst = output.data();
      out.size = output.size();
    }
    const std::size_t status = ZSTD_decompressStream(context.get(), &out, &in);
    if (ZSTD_isError(status))
      return importError(source, where, std::string("zstd data is corrupt (") + ZSTD_getErrorName(status) + ")");
    if (status == 0 && in.pos == in.size) break;  // frame(s) complete, input consumed
    // Output room left and no input left: everything decodable has been flushed.
    if (in.pos == in.size && out.pos < out.size) return importError(source, where, "zstd data is truncated");
  }
  if (out.pos != expected)
    return importError(source, where,
                       "zstd data decompresses to " +
                           (out.pos > expected ? "more than " + std::to_string(expected) : std::to_string(out.pos)) +
                           " bytes; expected " + std::to_string(expected) + " (4 per tile)");
  output.resize(expected);
  return output;
}

Result<std::vector<std::uint32_t>> decodeCsv(std::string_view text, std::int64_t count, const std::string& source,
                                             const std::string& where) {
  std::vector<std::uint32_t> gids;
  gids.reserve(static_cast<std::size_t>(std::min<std::int64_t>(count, static_cast<std::int64_t>(text.size()) / 2 + 1)));
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    const std::string_view field = trim(text.substr(pos, comma == std::string_view::npos ? comma : comma - pos));
    const bool last = comma == std::string_view::npos;
    if (field.empty() && last && !gids.empty()) break;  // a trailing comma
    const auto value = parseInteger(field);
    if (!value || *value < 0 || *value > 0xFFFFFFFFll)
      return importError(source, where,
                         "CSV item " + std::to_string(gids.size() + 1) + " " + quoted(field) +
                             " is not a tile GID; expected an unsigned 32-bit integer");
    gids.push_back(static_cast<std::uint32_t>(*value));
    if (static_cast<std::int64_t>(gids.size()) > count) break;
    if (last) break;
    pos = comma + 1;
  }
  if (static_cast<std::int64_t>(gids.size()) != count)
    return importError(source, where,
                       "CSV data has " +
                           (static_cast<std::int64_t>(gids.size()) > count ? "more than " + std::to_string(count)
                                                                           : std::to_string(gids.size())) +
                           " tiles; expected width x height = " + std::to_string(count));
  return gids;
}

}  // namespace

Result<std::vector<std::uint32_t>> decodeTiledGids(std::string_view text, const TiledEncoding& encoding,
                                                   std::int64_t count, const std::string& source,
                                                   const std::string& where) {
  if (encoding.encoding == "csv") {
    if (!encoding.compression.empty())
      return importError(
          source, where,
          "compression " + quoted(encoding.compression) + " is not allowed with csv encoding; expected none");
    return decodeCsv(text, count, source, where);
  }
  if (encoding.encoding != "base64")
    return importError(source, where,
                       "encoding " + quoted(encoding.encoding) + " is not supported; expected csv or base64");
  auto bytes = decodeBase64(text, source, where);
  if (!bytes) return bytes.error();
  const auto expected = static_cast<std::size_t>(count) * 4;
  std::string raw;
  if (encoding.compression.empty()) {
    if (bytes->size() != expected)
      return importError(source, where,
                         "base64 data holds " + std::to_string(bytes->size()) + " bytes; expected " +
                             std::to_string(expected) + " (4 per tile)");
    raw = std::move(*bytes);
  } else if (encoding.compression == "zlib" || encoding.compression == "gzip") {
    auto inflated = inflateBytes(*bytes, encoding.compression == "gzip", expected, source, where);
    if (!inflated) return inflated.error();
    raw = std::move(*inflated);
  } else if (encoding.compression == "zstd") {
    auto decompressed = zstdBytes(*bytes, expected, source, where);
    if (!decompressed) return decompressed.error();
    raw = std::move(*decompressed);
  } else {
    return importError(
        source, where,
        "compression " + quoted(encoding.compression) + " is not supported; expected none, zlib, gzip or zstd");
  }
  std::vector<std::uint32_t> gids(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < gids.size(); ++i) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + 4 * i);
    const std::uint32_t gid = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                              (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    gids[i] = gid;
  }
  return gids;
}

Result<std::vector<std::uint32_t>> decodeTiledData(std::string_view text, const TiledEncoding& encoding,
                                                   std::int64_t count, const std::string& source,
                                                   const std::string& where) {
  auto gids = decodeTiledGids(text, encoding, count, source, where);
  if (!gids) return gids;
  for (std::uint32_t& gid : *gids) gid &= kTiledGidMask;
  return gids;
}

}  // namespace sgrl::tools::detail
