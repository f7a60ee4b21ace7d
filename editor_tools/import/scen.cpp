#include "import/scen.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "import/import_text.h"

namespace sgrl::tools {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

bool parseInt(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc{} && end == text.data() + text.size();
}

bool parseDouble(std::string_view text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
}

int decimalsOf(std::string_view number) {
  const auto dot = number.find('.');
  return dot == std::string_view::npos ? 0 : static_cast<int>(number.size() - dot - 1);
}

double toleranceFor(std::string_view lengthText, double length, bool twoDecimalFile) {
  constexpr double kLoosest = 0.005;
  if (twoDecimalFile) return kLoosest;
  if (decimalsOf(lengthText) >= 7) return 1e-5;
  return std::min(kLoosest, std::max(1e-3, 1e-5 * length));
}

std::string fileName(std::string_view path) { return std::filesystem::path(std::string(path)).filename().string(); }

}  // namespace

Result<ScenFile> parseScen(std::string_view text, const std::string& sourceName) {
  ScenFile scen;
  scen.path = sourceName;
  int lineNumber = 0;
  bool sawVersion = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto fields = splitFields(line);
    if (fields.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const auto where = sourceName + ":" + std::to_string(lineNumber) + ": ";
    if (!sawVersion) {
      if (fields.size() != 2 || fields[0] != "version" || (fields[1] != "1" && fields[1] != "1.0"))
        return Error{where + "expected the header line \"version 1\" or \"version 1.0\""};
      scen.version = std::string(fields[1]);
      sawVersion = true;
      continue;
    }
    if (fields.size() != 9)
      return Error{where +
                   "expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal y, "
                   "optimal length), found " +
                   std::to_string(fields.size())};
    ScenQuery query;
    query.line = lineNumber;
    query.mapName = std::string(fields[1]);
    int* const ints[] = {&query.bucket,  nullptr,        &query.mapWidth, &query.mapHeight,
                         &query.start.x, &query.start.y, &query.goal.x,   &query.goal.y};
    static const char* const names[] = {"bucket", "map", "width", "height", "start x", "start y", "goal x", "goal y"};
    for (int f = 0; f < 8; ++f) {
      if (ints[f] == nullptr) continue;
      if (!parseInt(fields[f], *ints[f]))
        return Error{where + "field " + std::to_string(f + 1) + " (" + names[f] + ") must be an integer, got " +
                     detail::quoted(fields[f])};
    }
    if (query.mapWidth <= 0 || query.mapHeight <= 0) return Error{where + "map width and height must be positive"};
    const auto outside = [&](Cell c) { return c.x < 0 || c.y < 0 || c.x >= query.mapWidth || c.y >= query.mapHeight; };
    if (outside(query.start) || outside(query.goal))
      return Error{where + "start or goal lies outside the " + std::to_string(query.mapWidth) + " x " +
                   std::to_string(query.mapHeight) + " map"};
    if (!parseDouble(fields[8], query.optimalLength) || query.optimalLength < 0.0)
      return Error{where + "field 9 (optimal length) must be a non-negative number, got " + detail::quoted(fields[8])};
    query.tolerance = toleranceFor(fields[8], query.optimalLength, scen.version == "1.0");
    scen.queries.push_back(std::move(query));
    if (end == text.size()) break;
  }
  if (!sawVersion) return Error{sourceName + ": empty file; expected the header line \"version 1\""};
  return scen;
}

Result<ScenFile> loadScen(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the scenario file; check the path"};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseScen(buffer.str(), path);
}

Status checkScenMatchesMap(const ScenFile& scen, const std::string& mapPath, int mapWidth, int mapHeight) {
  const std::string expected = fileName(mapPath);
  for (const ScenQuery& q : scen.queries) {
    const auto where = scen.path + ":" + std::to_string(q.line) + ": ";
    if (fileName(q.mapName) != expected)
      return Error{where + "query is for map " + detail::quoted(q.mapName) + ", not " + expected +
                   "; pass the scenario file that belongs to this map"};
    if (q.mapWidth != mapWidth || q.mapHeight != mapHeight)
      return Error{where + "query expects a " + std::to_string(q.mapWidth) + " x " + std::to_string(q.mapHeight) +
                   " map, but " + expected + " is " + std::to_string(mapWidth) + " x " + std::to_string(mapHeight)};
  }
  return Status::success();
}

}  // namespace sgrl::tools
