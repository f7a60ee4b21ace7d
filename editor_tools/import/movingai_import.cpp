#include "import/movingai_import.h"

#include <vector>

#include "import/import_text.h"

namespace sgrl::tools {

namespace {

using detail::importError;

struct Line {
  std::string_view text;  // without the line ending
  int number = 0;         // 1-based
};

std::vector<Line> splitLines(std::string_view text) {
  std::vector<Line> lines;
  int number = 1;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, number++});
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::string lineWhere(int number) { return "line " + std::to_string(number); }

}  // namespace

Result<Grid> parseMovingAiMap(std::string_view text, const std::string& source) {
  const std::vector<Line> lines = splitLines(text);
  std::int64_t width = -1, height = -1;
  std::size_t next = 0;
  bool sawMapLine = false;
  // Header: key-value lines until "map".
  for (; next < lines.size(); ++next) {
    const std::string_view line = detail::trim(lines[next].text);
    const std::string where = lineWhere(lines[next].number);
    if (line.empty()) continue;
    if (line == "map") {
      sawMapLine = true;
      ++next;
      break;
    }
    const std::size_t space = line.find_first_of(" \t");
    const std::string_view key = line.substr(0, space);
    const std::string_view value = space == std::string_view::npos ? std::string_view{} : line.substr(space + 1);
    if (key == "type") {
      if (detail::trim(value) != "octile")
        return importError(source, where,
                           "type " + detail::quoted(detail::trim(value)) + " is not supported; expected 'type octile'");
    } else if (key == "height" || key == "width") {
      const auto number = detail::parseInteger(value);
      if (!number || *number <= 0 || *number > detail::kMaxImportCells)
        return importError(
            source, where,
            std::string(key) + " " + detail::quoted(value) + " is not valid; expected a positive integer");
      (key == "height" ? height : width) = *number;
    } else {
      return importError(source, where,
                         "unexpected header line " + detail::quoted(line) +
                             "; expected 'type octile', 'height H', 'width W' or 'map'");
    }
  }
  if (!sawMapLine)
    return importError(source, "header", "no 'map' line; expected 'type octile', 'height H', 'width W', 'map'");
  if (height < 0) return importError(source, "header", "missing 'height H' line before 'map'");
  if (width < 0) return importError(source, "header", "missing 'width W' line before 'map'");
  if (width * height > detail::kMaxImportCells)
    return importError(source, "header",
                       "map of " + std::to_string(width) + " x " + std::to_string(height) + " cells is too large");

  // Rows: exactly `height` rows of `width` characters, then only blank lines.
  const std::size_t rowCount = static_cast<std::size_t>(height);
  if (lines.size() - next < rowCount)
    return importError(source, "line " + std::to_string(lines.empty() ? 1 : lines.back().number),
                       "file ends after " + std::to_string(lines.size() - next) + " map rows; expected height " +
                           std::to_string(height) + " rows");
  for (std::size_t extra = next + rowCount; extra < lines.size(); ++extra)
    if (!detail::trim(lines[extra].text).empty())
      return importError(source, lineWhere(lines[extra].number),
                         "unexpected text after the " + std::to_string(height) + " map rows; expected end of file");

  // Every row's length before the grid exists: a short file must not allocate the
  // width x height its header claims (a 50-byte file could otherwise take 256 MB).
  for (std::size_t r = 0; r < rowCount; ++r) {
    const Line& row = lines[next + r];
    if (row.text.size() != static_cast<std::size_t>(width))
      return importError(
          source, lineWhere(row.number),
          "map row has " + std::to_string(row.text.size()) + " characters; expected width " + std::to_string(width));
  }
  Grid grid(static_cast<int>(width), static_cast<int>(height));
  for (std::size_t r = 0; r < rowCount; ++r) {
    const Line& row = lines[next + r];
    const int y = static_cast<int>(height - 1 - static_cast<std::int64_t>(r));  // top row first in the file
    for (int x = 0; x < static_cast<int>(width); ++x) {
      const char c = row.text[static_cast<std::size_t>(x)];
      switch (c) {
        case '.':
        case 'G':
        case 'S': break;
        case '@':
        case 'O':
        case 'T':
        case 'W': grid.setBlocked(x, y); break;
        default:
          return importError(source, lineWhere(row.number) + ", column " + std::to_string(x + 1),
                             "unknown terrain " +
                                 detail::quoted(std::string_view(&row.text[static_cast<std::size_t>(x)], 1)) +
                                 "; expected one of . G S (passable) or @ O T W (blocked)");
      }
    }
  }
  return grid;
}

Result<ImportedMap> importMovingAiMap(const std::string& path) {
  auto text = detail::readWholeFile(path);
  if (!text) return text.error();
  auto grid = parseMovingAiMap(*text, path);
  if (!grid) return grid.error();
  return ImportedMap{std::move(*grid), path, "movingai", std::nullopt};
}

}  // namespace sgrl::tools
