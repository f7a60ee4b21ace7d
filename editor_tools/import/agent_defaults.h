#pragma once
// The agent a level is baked for when --robot-radius and --safety are not given: sized for
// the kind of map (docs/tutorial-baking.md, "The agent's default size"). A tilemap's NPC is
// about a third of a tile wide and its doors are one tile wide, so the paper's robot
// (radius 0.3, safety 0.9 world units: 1.2 cells of clearance) would close every door.

#include <optional>
#include <string>

namespace sgrl::tools {

enum class AgentSizing {
  ByMapKind,  ///< what the map declares (kAgentSizeProperty), else Tile for tilemaps (isTileSizedByDefault), else Paper
  Tile,       ///< radius kTileRadiusShare, safety kTileSafetyShare of a tile
  Paper,      ///< the paper's robot: kPaperRobotRadius and kPaperSafetyDistance world units
};

inline constexpr double kPaperRobotRadius = 0.3;       ///< world units (metres on ROS maps, cells otherwise)
inline constexpr double kPaperSafetyDistance = 0.9;    ///< world units
inline constexpr double kTileRadiusShare = 1.0 / 3.0;  ///< of a tile: an NPC about a third of a tile wide
inline constexpr double kTileSafetyShare = 0.1;        ///< of a tile

/// A Tiled map's own custom property (string "tile" or "paper") that chooses the default agent, as
/// --agent-size would: a map drawn at the paper's scale (the bundled office) declares "paper".
inline constexpr const char* kAgentSizeProperty = "sgrl_agent_size";

/// The size chosen, and which rule chose it.
struct AgentDefaults {
  double robotRadius = kPaperRobotRadius;
  double safetyDistance = kPaperSafetyDistance;
  AgentSizing rule = AgentSizing::Paper;  ///< Tile or Paper (never ByMapKind)
  /// Why, for reports: "--agent-size", "map property sgrl_agent_size", "tilemap" or "map kind".
  std::string reason = "map kind";
};

/// True for the importer formats whose levels get the tile-sized agent under ByMapKind when the
/// map declares nothing: the tilemaps ("tiled-json", "tiled-tmx", "ldtk"). MovingAI maps (in
/// cells, the paper's scale), ROS maps (metres) and images keep the paper's agent.
bool isTileSizedByDefault(const std::string& format);

/// The defaults for a map of importer `format` whose tile (source cell) is `tileSize` world
/// units of the level (> 0); `declared` is what the map asks for (ImportedMap::declaredAgentSize),
/// which ByMapKind follows first.
AgentDefaults agentDefaults(AgentSizing sizing, const std::string& format, std::optional<AgentSizing> declared,
                            double tileSize);

/// "auto", "tile", "paper".
const char* agentSizingName(AgentSizing sizing);
/// The inverse of agentSizingName; nullopt for other text.
std::optional<AgentSizing> parseAgentSizing(const std::string& name);

}  // namespace sgrl::tools
