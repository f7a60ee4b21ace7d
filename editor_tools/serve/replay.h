#pragma once
// The data of a viewer replay: the level, then one frame per fixed step. The page plays it
// with the same drawing code as the live view (viewer_page.h embeds it in the HTML).
//   frame: {"t": seconds, "a": [agent row...], "o": [box row...], "p": {"id": [x, y, ...]}}
//   agent row: [id, x, y, heading, status, policy]; status: the AgentStatus index (0 idle,
//   1 moving, 2 arrived, 3 unreachable, 4 stuck); policy: 0 SA, 1 OA, -1 none yet.
//   box row: [id, centre x, centre y, half width, half height, repair (0 or 1)].
//   "p" (optional): the plans (start, subgoals, goal) set at that frame, by agent id.
// Positions are rounded to 1/1000 of a world unit: enough to draw, and compact.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sgrl/mdp.h"
#include "sgrl/nav_world.h"

namespace sgrl::serve {

/// value rounded to 1/1000.
double compact(double value);

nlohmann::json agentRow(std::int64_t id, const RobotPose& pose, AgentStatus status, std::optional<MdpKind> policy);
nlohmann::json boxRow(std::int64_t id, Vec2 centre, Vec2 half, bool repair);
/// [x0, y0, x1, y1, ...] of points.
nlohmann::json flatPoints(const std::vector<Vec2>& points);

/// {"replay": {...level, frames, fixed step, title}}: what viewer_page's replayHtml embeds.
nlohmann::json replayDocument(nlohmann::json level, nlohmann::json frames, double fixedStepSeconds,
                              const std::string& title);

}  // namespace sgrl::serve
