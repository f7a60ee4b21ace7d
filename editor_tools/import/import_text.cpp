#include "import/import_text.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sgrl::tools::detail {

Result<std::string> readWholeFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return importError(path, "file", "cannot open: no such regular file; check the path");
  std::ifstream in(path, std::ios::binary);
  if (!in) return importError(path, "file", "cannot open for reading; check permissions");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return importError(path, "file", "read failed");
  return bytes.str();
}

Error importError(const std::string& source, const std::string& where, const std::string& what) {
  return Error{source + ": " + where + ": " + what};
}

std::optional<std::int64_t> parseInteger(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end) return std::nullopt;
  return value;
}

std::optional<double> parseReal(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string_view trim(std::string_view text) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::string toLower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return lower;
}

std::string lowerExtension(const std::string& path) {
  return toLower(std::filesystem::path(path).extension().string());
}

std::string parentFolder(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

std::string resolveRelative(const std::string& base, const std::string& relative) {
  const std::filesystem::path rel(relative);
  if (rel.is_absolute() || base.empty()) return rel.string();
  return (std::filesystem::path(base) / rel).string();
}

std::string quoted(std::string_view text) {
  constexpr std::size_t kMaxShown = 40;
  std::string shown = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      shown += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      shown += "\\x";
      shown += hex[c >> 4];
      shown += hex[c & 15];
    }
  }
  if (text.size() > kMaxShown) shown += "...";
  return shown + "'";
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

}  // namespace sgrl::tools::detail
