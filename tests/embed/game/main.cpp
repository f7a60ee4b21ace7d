// The game's start-up: load a baked level with the runtime alone and plan one path.
#include <cstdio>

#include "sgrl/nav_asset.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: game level.nav\n");
    return 2;
  }
  sgrl::Result<sgrl::NavAsset> level = sgrl::NavAsset::loadFile(argv[1]);
  if (!level) {
    std::fprintf(stderr, "error: %s\n", level.message().c_str());
    return 2;
  }
  const sgrl::Grid& grid = level->planningGrid();
  sgrl::NavQueryWorkspace workspace;
  sgrl::GridPath path;
  level->findPath(sgrl::Cell{3, 3}, sgrl::Cell{grid.width() - 4, grid.height() - 4}, workspace, path);
  std::printf("level %d x %d, %zu subgoals; path %s, %zu waypoints, length %.6f\n", grid.width(), grid.height(),
              level->subgoalCount(), path.found() ? "found" : "not found", path.waypoints.size(), path.length);
  return path.found() ? 0 : 1;
}
