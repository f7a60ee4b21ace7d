// `sgrl generate dungeon|random -o FILE.map [--scen FILE.map.scen]`: a seeded test map
// written as a MovingAI .map, which every map command reads. dungeon: rooms, corridors
// and doors corridorWidth tiles wide (train/dungeon_map.h), for measuring and training
// NPCs at tile scale (issue 16). random: a share of cells blocked at random
// (train/random_map.h), the cluttered maps of the subgoal benchmarks (issue 14). --scen
// also writes a scenario whose optimal lengths come from our own grid Dijkstra
// (import/scen_make.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "command.h"
#include "import/scen_make.h"
#include "render/atomic_file.h"
#include "train/dungeon_map.h"
#include "train/random_map.h"

namespace sgrl::cli {
namespace {

struct GenerateOptions {
  std::string kind;
  std::string output;
  std::uint64_t seed = 1;
  tools::DungeonMapSettings dungeon;  // its width and height serve both kinds
  double obstacles = 0.2;             // random: blocked share
  std::string scenOutput;             // empty: no scenario
  tools::RandomScenSettings scen;
};

/// MovingAI octile text: '@' blocked, '.' free, the top row first.
std::string movingAiText(const Grid& grid) {
  std::string text =
      "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " + std::to_string(grid.width()) + "\nmap\n";
  for (int y = grid.height() - 1; y >= 0; --y) {
    for (int x = 0; x < grid.width(); ++x) text += grid.blocked(x, y) ? '@' : '.';
    text += '\n';
  }
  return text;
}

int run(const GenerateOptions& options) {
  if (options.kind != "dungeon" && options.kind != "random")
    return badInput("unknown map kind '" + options.kind + "' (expected: dungeon or random)");
  if (options.kind == "random" && !(options.obstacles >= 0.0 && options.obstacles < 1.0))
    return badInput("--obstacles " + std::to_string(options.obstacles) + " is not valid; expected 0 <= share < 1");
  Result<Grid> grid =
      options.kind == "dungeon"
          ? tools::dungeonMap(options.dungeon, options.seed)
          : tools::randomObstacleMap({options.dungeon.width, options.dungeon.height, options.obstacles}, options.seed);
  if (!grid) return badInput(grid.message());
  std::string scenText;
  if (!options.scenOutput.empty()) {
    tools::RandomScenSettings scen = options.scen;
    scen.mapName = std::filesystem::path(options.output).filename().string();
    std::fprintf(stderr, "scenario: %d Dijkstra runs over %d x %d cells...\n", scen.starts, grid->width(),
                 grid->height());
    Result<std::string> text = tools::randomScenText(*grid, scen, options.seed);
    if (!text) return badInput(text.message());
    scenText = std::move(*text);
  }
  if (Status s = tools::writeFileAtomically(options.output, movingAiText(*grid)); !s) return badInput(s.message());
  if (!options.scenOutput.empty())
    if (Status s = tools::writeFileAtomically(options.scenOutput, scenText); !s) return badInput(s.message());
  std::size_t free = 0;
  for (int y = 0; y < grid->height(); ++y)
    for (int x = 0; x < grid->width(); ++x) free += !grid->blocked(x, y);
  std::printf("wrote %s: %d x %d tiles, %zu free (seed %llu)\n", options.output.c_str(), grid->width(), grid->height(),
              free, static_cast<unsigned long long>(options.seed));
  if (!options.scenOutput.empty())
    std::printf("wrote %s: %d queries\n", options.scenOutput.c_str(), options.scen.starts * options.scen.goalsPerStart);
  return kExitOk;
}

const CommandRegistration registration{
    "generate", "Generate a seeded test map (a dungeon, or random obstacle cells) as a MovingAI .map",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<GenerateOptions>();
      sub.add_option("kind", options->kind, "Kind of map: dungeon or random")->required();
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
      sub.add_option("--obstacles", options->obstacles, "random: share of cells blocked, 0 <= share < 1")
          ->capture_default_str();
      sub.add_option("--scen", options->scenOutput,
                     "Also write a .map.scen of random reachable pairs with lengths from a grid Dijkstra");
      sub.add_option("--scen-starts", options->scen.starts, "Scenario: random starts (one Dijkstra each), 1 to 100000")
          ->capture_default_str();
      sub.add_option("--goals-per-start", options->scen.goalsPerStart, "Scenario: queries per start, 1 to 1000")
          ->capture_default_str();
      sub.footer(
          "Example: sgrl generate random --width 512 --height 512 --obstacles 0.25 --seed 1 -o random25.map "
          "--scen random25.map.scen; sgrl generate dungeon --seed 3 -o dungeon.map && sgrl bake dungeon.map "
          "--robot-radius 0.35 "
          "--safety 0.1 --clearance faces -o dungeon.nav");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli
