#pragma once
// Small helpers shared by the importers: reading files, number parsing, error text.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sgrl/result.h"

namespace sgrl::tools::detail {

/// Largest grid an importer accepts (cells); larger sizes are reported as errors
/// before any allocation, so a garbled header cannot exhaust memory.
constexpr std::int64_t kMaxImportCells = std::int64_t{1} << 28;

/// |value| <= limit (limit >= 0) without computing |value|, which overflows for INT64_MIN.
constexpr bool magnitudeAtMost(std::int64_t value, std::int64_t limit) { return value >= -limit && value <= limit; }

/// Whole file as bytes, or an Error naming the file.
Result<std::string> readWholeFile(const std::string& path);

/// "<source>: <where>: <what>" as an Error.
Error importError(const std::string& source, const std::string& where, const std::string& what);

/// Whole-string integer / real parsing (no trailing garbage, no overflow).
std::optional<std::int64_t> parseInteger(std::string_view text);
std::optional<double> parseReal(std::string_view text);

std::string_view trim(std::string_view text);
std::string toLower(std::string_view text);
/// Extension of a path including the dot, lower-case ("" if none).
std::string lowerExtension(const std::string& path);
/// Folder part of a path ("" for a bare file name), for resolving relative references.
std::string parentFolder(const std::string& path);
/// base joined with a relative path; absolute paths are returned unchanged.
std::string resolveRelative(const std::string& base, const std::string& relative);
/// A number for messages and reports: up to 12 significant digits, so a value the user typed
/// reads back as typed (0.1, not 0.10000000000000001; 0.1234567, not 0.123457).
std::string formatNumber(double value);
/// A short, printable excerpt of untrusted text for error messages.
std::string quoted(std::string_view text);

}  // namespace sgrl::tools::detail
