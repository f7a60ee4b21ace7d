// The game's start-up: load baked levels with the runtime alone and plan one path in each
// (corner to corner), printing what it found.
#include <cstdio>

#include "sgrl/nav_asset.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: game level.nav...\n");
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    sgrl::Result<sgrl::NavAsset> level = sgrl::NavAsset::loadFile(argv[i]);
    if (!level) {
      std::fprintf(stderr, "error: %s\n", level.message().c_str());
      return 2;
    }
    const sgrl::Grid& grid = level->planningGrid();
    sgrl::NavQueryWorkspace workspace;
    sgrl::GridPath path;
    level->findPath(sgrl::Cell{3, 3}, sgrl::Cell{grid.width() - 4, grid.height() - 4}, workspace, path);
    std::printf("level %d x %d, %s, %zu subgoals; path %s, %zu waypoints, length %.17g\n", grid.width(), grid.height(),
                level->graphDescription().c_str(), level->subgoalCount(), path.found() ? "found" : "not found",
                path.waypoints.size(), path.length);
    if (!path.found()) return 1;
  }
  return 0;
}
