#pragma once
// `sgrl run --html out.html`: the run as a self-contained replay page (the viewer of
// `sgrl serve` with the frames embedded; docs/viewer.md). Every route of --pairs or
// --agents plays at once from time 0, as --png draws them all in one picture.
#include <string>
#include <vector>

#include "scene_run.h"
#include "sgrl/nav_asset.h"
#include "sgrl/result.h"

namespace sgrl::cli {

/// Writes the replay of routes (their poses after every fixed step) to path, atomically.
/// replannedBoxes: the dropped boxes were written into planning (--replan on).
Status writeRunReplay(const NavAsset& asset, const std::vector<const RouteRun*>& routes, bool replannedBoxes,
                      const std::string& path, const std::string& title);

}  // namespace sgrl::cli
