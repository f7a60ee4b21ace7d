// The level's cells for C: enough to draw the map (walls) and the planning grid (walls,
// alert cells and repaired obstacles), as a game or a viewer does.
#include <cstdint>
#include <string>

#include "buffers.h"
#include "errors.h"
#include "world_state.h"

extern "C" {

sgrl_status sgrl_world_get_map_info(const sgrl_world* world, sgrl_map_info* out) {
  constexpr const char* call = "sgrl_world_get_map_info";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, out);
    const sgrl::Grid& grid = world->world.asset().grid();
    *out = sgrl_map_info{grid.width(), grid.height(), grid.cellSize(), grid.origin().x, grid.origin().y};
    return SGRL_OK;
  });
}

sgrl_status sgrl_world_get_map_cells(const sgrl_world* world, int32_t layer, uint8_t* cells, size_t capacity,
                                     size_t* count) {
  constexpr const char* call = "sgrl_world_get_map_cells";
  return sgrl::plugin::guarded(call, [&] {
    SGRL_REQUIRE_POINTER(call, world);
    SGRL_REQUIRE_POINTER(call, count);
    if (layer != SGRL_MAP_BLOCKED && layer != SGRL_MAP_PLANNING)
      return sgrl::plugin::fail(SGRL_ERROR_INVALID_ARGUMENT,
                                std::string(call) + ": layer " + std::to_string(layer) +
                                    " is not valid; pass SGRL_MAP_BLOCKED (0) or SGRL_MAP_PLANNING (1)");
    const sgrl::Grid& grid = layer == SGRL_MAP_BLOCKED ? world->world.asset().grid() : world->world.planningGrid();
    return sgrl::plugin::handBack(call, cells, capacity, count, grid.cellCount(), [&](uint8_t* out) {
      for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x) *out++ = grid.blocked(x, y) ? 1 : 0;
    });
  });
}

}  // extern "C"
