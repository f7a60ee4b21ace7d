// `sgrl generate dungeon -o FILE.map`: a seeded dungeon tilemap (rooms, corridors and
// doors corridorWidth tiles wide; train/dungeon_map.h) written as a MovingAI .map, which
// every map command reads. For measuring and training NPCs at tile scale (issue 16).
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "render/atomic_file.h"
#include "train/dungeon_map.h"

namespace sgrl::cli {
namespace {

struct GenerateOptions {
  std::string kind;
  std::string output;
  std::uint64_t seed = 1;
  tools::DungeonMapSettings dungeon;
};

/// MovingAI octile text: '@' blocked, '.' free, the top row first.
std::string movingAiText(const Grid& grid) {
  std::string text = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                     std::to_string(grid.width()) + "\nmap\n";
  for (int y = grid.height() - 1; y >= 0; --y) {
    for (int x = 0; x < grid.width(); ++x) text += grid.blocked(x, y) ? '@' : '.';
    text += '\n';
  }
  return text;
}

int run(const GenerateOptions& options) {
  if (options.kind != "dungeon") return badInput("unknown map kind '" + options.kind + "' (expected: dungeon)");
  Result<Grid> grid = tools::dungeonMap(options.dungeon, options.seed);
  if (!grid) return badInput(grid.message());
  if (Status s = tools::writeFileAtomically(options.output, movingAiText(*grid)); !s) return badInput(s.message());
  std::size_t free = 0;
  for (int y = 0; y < grid->height(); ++y)
    for (int x = 0; x < grid->width(); ++x) free += !grid->blocked(x, y);
  std::printf("wrote %s: %d x %d tiles, %zu free (seed %llu)\n", options.output.c_str(), grid->width(),
              grid->height(), free, static_cast<unsigned long long>(options.seed));
  return kExitOk;
}

const CommandRegistration registration{
    "generate", "Generate a seeded test map (a dungeon of rooms and corridors) as a MovingAI .map",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<GenerateOptions>();
      sub.add_option("kind", options->kind, "Kind of map: dungeon")->required();
      sub.add_option("-o,--output", options->output, "MovingAI .map file to write (replaced atomically)")->required();
      sub.add_option("--seed", options->seed, "Seed of the map (std::mt19937_64)")->capture_default_str();
      sub.add_option("--width", options->dungeon.width, "Tiles across, 16 to 4096")->capture_default_str();
      sub.add_option("--height", options->dungeon.height, "Tiles high, 16 to 4096")->capture_default_str();
      sub.add_option("--rooms", options->dungeon.rooms, "Rooms to place (fewer when the map is full)")
          ->capture_default_str();
      sub.add_option("--min-room-side", options->dungeon.minRoomSide, "Tiles, at least 2")->capture_default_str();
      sub.add_option("--max-room-side", options->dungeon.maxRoomSide, "Tiles, at least --min-room-side")
          ->capture_default_str();
      sub.add_option("--corridor-width", options->dungeon.corridorWidth,
                     "Tiles; also the width of every door, 1 to --min-room-side")
          ->capture_default_str();
      sub.add_option("--loop-share", options->dungeon.loopShare,
                     "Share of rooms given a second corridor to a random room (loops), 0 to 1")
          ->capture_default_str();
      sub.footer("Example: sgrl generate dungeon --seed 3 -o dungeon.map && sgrl bake dungeon.map --robot-radius 0.35 "
                 "--safety 0.1 --clearance faces -o dungeon.nav");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
