#include "run_replay.h"

#include <algorithm>

#include "render/atomic_file.h"
#include "serve/level_json.h"
#include "serve/replay.h"
#include "serve/viewer_page.h"

namespace sgrl::cli {

Status writeRunReplay(const NavAsset& asset, const std::vector<const RouteRun*>& routes, bool replannedBoxes,
                      const std::string& path, const std::string& title) {
  std::size_t frameCount = 0;
  for (const RouteRun* run : routes) frameCount = std::max(frameCount, run->poses.size());
  nlohmann::json boxes = nlohmann::json::array();
  std::int64_t boxId = static_cast<std::int64_t>(routes.size()) + 1;  // ids after the agents'
  for (const RouteRun* run : routes)
    for (const tools::DroppedBox& box : run->boxes)
      boxes.push_back(serve::boxRow(boxId++, box.centre, {box.halfWidth, box.halfHeight}, replannedBoxes));
  const double fixedStep = NavWorldDef{}.fixedStepSeconds;
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t k = 0; k < frameCount; ++k) {
    nlohmann::json agents = nlohmann::json::array();
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const RouteRun& run = *routes[i];
      if (run.poses.empty()) continue;
      const bool last = k + 1 >= run.poses.size();
      // Moving until its last pose, then how the run ended; which policy acted is not kept.
      agents.push_back(serve::agentRow(static_cast<std::int64_t>(i) + 1, run.poses[std::min(k, run.poses.size() - 1)],
                                       last ? run.final.status : AgentStatus::Moving, std::nullopt));
    }
    nlohmann::json frame{
        {"t", serve::compact(static_cast<double>(k) * fixedStep)}, {"a", std::move(agents)}, {"o", boxes}};
    if (k == 0) {
      nlohmann::json plans = nlohmann::json::object();
      for (std::size_t i = 0; i < routes.size(); ++i)
        plans[std::to_string(i + 1)] = serve::flatPoints(routes[i]->planPoints);
      frame["p"] = std::move(plans);
    }
    frames.push_back(std::move(frame));
  }
  const nlohmann::json replay = serve::replayDocument(serve::levelJson(asset, asset.planningGrid(), title),
                                                      std::move(frames), fixedStep, title + " (sgrl run)");
  return tools::writeFileAtomically(path, serve::replayPageHtml(replay));
}

}  // namespace sgrl::cli
