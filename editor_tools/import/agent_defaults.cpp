#include "import/agent_defaults.h"

namespace sgrl::tools {

bool isTileSizedByDefault(const std::string& format) { return format == "ldtk"; }

AgentDefaults agentDefaults(AgentSizing sizing, const std::string& format, double tileSize) {
  const bool tile = sizing == AgentSizing::Tile || (sizing == AgentSizing::ByMapKind && isTileSizedByDefault(format));
  if (!tile) return {};
  return {kTileRadiusShare * tileSize, kTileSafetyShare * tileSize, AgentSizing::Tile};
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
