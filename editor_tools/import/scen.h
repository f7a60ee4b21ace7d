#pragma once
// MovingAI scenario files (.map.scen): one start/goal query per line with its optimal
// length under conventions 2. See /work/shared/maps/README.md for the three printings met.
//
//   version 1            (or "version 1.0")
//   bucket  map  width  height  startX  startY  goalX  goalY  optimalLength
//
// Fields are separated by tabs or spaces; CRLF line endings are accepted. Coordinates
// are (column, row from the TOP); convert with scenToGridCell (conventions 1).

#include <string>
#include <string_view>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/result.h"

namespace sgrl::tools {

struct ScenQuery {
  int bucket = 0;
  std::string mapName;  ///< as written, may carry a folder prefix; match by file name only
  int mapWidth = 0;
  int mapHeight = 0;
  Cell start;                  ///< as in the file: column, row from the top
  Cell goal;                   ///< as in the file: column, row from the top
  double optimalLength = 0.0;  ///< cells; 0 with start != goal marks an unreachable query
  /// Allowed |ours - optimalLength| implied by how this row prints its length: 1e-5 for
  /// 8 decimals (computed with sqrt(2) = 1.414213562), max(1e-3, 1e-5 x length) for 6
  /// significant digits, 0.005 for 2 decimals; never above 0.005.
  double tolerance = 0.005;
  int line = 0;  ///< 1-based line number in the file
  bool unreachable() const { return optimalLength == 0.0 && !(start == goal); }
};

struct ScenFile {
  std::string path;
  std::string version;  ///< "1" or "1.0"
  std::vector<ScenQuery> queries;
};

/// Parses scenario text; sourceName is used in error messages.
Result<ScenFile> parseScen(std::string_view text, const std::string& sourceName);
/// Reads and parses a .scen file.
Result<ScenFile> loadScen(const std::string& path);

/// Checks that every query names mapPath's file name (folders ignored) and the
/// map's size; the error names the scen file, the line and what differed.
Status checkScenMatchesMap(const ScenFile& scen, const std::string& mapPath, int mapWidth, int mapHeight);

/// conventions 1: a .scen cell (column, row from the top) to a grid cell (row 0 at the
/// bottom): y' = height - 1 - y. The map is the same both ways round, so
/// gridToScenCell is the same formula.
inline Cell scenToGridCell(Cell scenCell, int mapHeight) { return {scenCell.x, mapHeight - 1 - scenCell.y}; }
inline Cell gridToScenCell(Cell gridCell, int mapHeight) { return {gridCell.x, mapHeight - 1 - gridCell.y}; }

}  // namespace sgrl::tools
