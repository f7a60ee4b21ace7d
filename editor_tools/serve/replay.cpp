#include "serve/replay.h"

#include <cmath>

namespace sgrl::serve {

double compact(double value) { return std::round(value * 1000.0) / 1000.0; }

nlohmann::json agentRow(std::int64_t id, const RobotPose& pose, AgentStatus status, std::optional<MdpKind> policy) {
  const int policyIndex = !policy ? -1 : (*policy == MdpKind::ObstacleAvoiding ? 1 : 0);
  return nlohmann::json::array(
      {id, compact(pose.x), compact(pose.y), compact(pose.theta), static_cast<int>(status), policyIndex});
}

nlohmann::json boxRow(std::int64_t id, Vec2 centre, Vec2 half, bool repair) {
  return nlohmann::json::array(
      {id, compact(centre.x), compact(centre.y), compact(half.x), compact(half.y), repair ? 1 : 0});
}

nlohmann::json flatPoints(const std::vector<Vec2>& points) {
  nlohmann::json flat = nlohmann::json::array();
  for (const Vec2 p : points) {
    flat.push_back(compact(p.x));
    flat.push_back(compact(p.y));
  }
  return flat;
}

nlohmann::json replayDocument(nlohmann::json level, nlohmann::json frames, double fixedStepSeconds,
                              const std::string& title) {
  return {
      {"level", std::move(level)}, {"frames", std::move(frames)}, {"fixedStep", fixedStepSeconds}, {"title", title}};
}

}  // namespace sgrl::serve
