#pragma once
// The picture of `sgrl run --png` (paper Figures 6 and 7): the map with its alert areas,
// the dropped obstacles (grey), each route's SSG path (blue) and trajectory (black, a green
// start disc and a red bar where it ended), and each goal (red ring).
#include <string>
#include <vector>

#include "scene_run.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// Draws routes (all in one picture, over the boxes of all of them) and writes the PNG
/// atomically. The scale is the automatic one of `sgrl render` (about 1400 px a side).
Status writeScenePng(const NavAsset& asset, const std::vector<const RouteRun*>& routes, const std::string& path);

}  // namespace sgrl::cli
