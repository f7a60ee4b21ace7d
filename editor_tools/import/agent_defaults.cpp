#include "import/agent_defaults.h"

namespace sgrl::tools {

bool isTileSizedByDefault(const std::string& format) {
  return format == "ldtk" || format == "tiled-json" || format == "tiled-tmx";
}

AgentDefaults agentDefaults(AgentSizing sizing, const std::string& format, std::optional<AgentSizing> declared,
                            double tileSize) {
  std::string reason = "--agent-size";
  if (sizing == AgentSizing::ByMapKind) {
    if (declared && *declared != AgentSizing::ByMapKind) {
      sizing = *declared;
      reason = std::string("map property ") + kAgentSizeProperty;
    } else {
      const bool tilemap = isTileSizedByDefault(format);
      sizing = tilemap ? AgentSizing::Tile : AgentSizing::Paper;
      reason = tilemap ? "tilemap" : "map kind";
    }
  }
  if (sizing == AgentSizing::Paper) return {kPaperRobotRadius, kPaperSafetyDistance, AgentSizing::Paper, reason};
  return {kTileRadiusShare * tileSize, kTileSafetyShare * tileSize, AgentSizing::Tile, reason};
}

const char* agentSizingName(AgentSizing sizing) {
  switch (sizing) {
    case AgentSizing::ByMapKind: return "auto";
    case AgentSizing::Tile: return "tile";
    case AgentSizing::Paper: return "paper";
  }
  return "auto";
}

std::optional<AgentSizing> parseAgentSizing(const std::string& name) {
  for (AgentSizing sizing : {AgentSizing::ByMapKind, AgentSizing::Tile, AgentSizing::Paper})
    if (name == agentSizingName(sizing)) return sizing;
  return std::nullopt;
}

}  // namespace sgrl::tools
