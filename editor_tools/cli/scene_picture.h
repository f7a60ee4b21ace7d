#pragma once
// The picture of `sgrl run --png` (paper Figures 6 and 7): the map with its alert areas,
// the dropped obstacles (grey), each route's SSG path (blue) and trajectory (black, a green
// start disc and a red bar where it ended), and each goal (red ring).
#include <optional>
#include <string>
#include <vector>

#include "scene_run.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// A world rectangle to draw instead of the whole map.
struct SceneView {
  Vec2 min{};
  Vec2 max{};
};

/// "X0,Y0,X1,Y1" with X0 < X1 and Y0 < Y1, all finite; nullopt otherwise.
std::optional<SceneView> parseSceneView(const std::string& text);

/// Draws routes (all in one picture, over the boxes of all of them) and writes the PNG
/// atomically. The whole map at the automatic scale of `sgrl render` (about 1400 px a
/// side), or `view` with its long side about as many pixels.
Status writeScenePng(const NavAsset& asset, const std::vector<const RouteRun*>& routes, const std::string& path,
                     const std::optional<SceneView>& view = std::nullopt);

}  // namespace sgrl::cli
