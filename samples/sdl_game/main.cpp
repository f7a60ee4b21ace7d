// A small SDL2 game that embeds sgrl (issue 15; docs/tutorial-game-loop.md walks through
// its loop): it loads a baked level, draws it, and drives NPCs with a NavWorld.
//
//   left click   set the selected NPC's goal (click on an NPC to select it)
//   right click  drop a box; with repair on (R) plans made afterwards go around it
//   N            spawn 10 NPCs with random goals
//   R            toggle re-planning of stuck NPCs and repair of dropped boxes
//   space        pause;  Esc quits
//
// Usage: sdl_game [level.nav] [--frames N --screenshot out.png]
// With --frames the game runs N frames of 1/30 s with scripted input (goals, a box drop,
// a spawn) and no display (SDL's dummy video driver and its software renderer), writes
// the last frame, and prints a log that the tests read.
#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "screenshot.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "view.h"

namespace {

using sdl_game::Box;
using sdl_game::NpcView;

struct Options {
  std::string level = "build/demo/office.nav";
  int frames = 0;  ///< 0: interactive
  std::string screenshot;
};

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--frames" && i + 1 < argc) {
      options.frames = std::atoi(argv[++i]);
      if (options.frames < 1) return false;
    } else if (arg == "--screenshot" && i + 1 < argc) {
      options.screenshot = argv[++i];
    } else if (!arg.empty() && arg[0] != '-') {
      options.level = arg;
    } else {
      return false;
    }
  }
  return true;
}

/// The game's state around the world: its NPCs, boxes and switches.
struct Game {
  std::shared_ptr<const sgrl::NavAsset> level;
  std::unique_ptr<sgrl::NavWorld> world;
  std::vector<NpcView> npcs;
  std::vector<Box> boxes;
  bool replanAndRepair = true;
  bool paused = false;
  std::mt19937_64 rng{7};
  std::size_t arrived = 0, stuck = 0, blockedMoves = 0, overlaps = 0;
};

/// A free point of the planning grid, drawn at random (for spawns and random goals).
sgrl::Vec2 randomFreePoint(Game& game) {
  const sgrl::Grid& planning = game.level->planningGrid();
  for (;;) {
    const int x = static_cast<int>(game.rng() % static_cast<std::uint64_t>(planning.width()));
    const int y = static_cast<int>(game.rng() % static_cast<std::uint64_t>(planning.height()));
    if (!planning.blocked(x, y)) return planning.cellCenter(x, y);
  }
}

void spawnNpc(Game& game, sgrl::Vec2 at, sgrl::Vec2 goal) {
  sgrl::AgentDef def;
  def.pose = {at.x, at.y, 0.0};
  def.replanWhenStuck = game.replanAndRepair;
  def.userData = game.npcs.size();
  const sgrl::Result<sgrl::AgentId> id = game.world->addAgent(def);
  if (!id) {
    std::printf("spawn refused: %s\n", id.message().c_str());
    return;
  }
  NpcView view;
  view.id = *id;
  view.x = at.x;
  view.y = at.y;
  view.radius = def.robot.radius;
  game.npcs.push_back(view);
  (void)game.world->setGoal(*id, goal);
}

void spawnRandomNpcs(Game& game, int count) {
  for (int i = 0; i < count; ++i) spawnNpc(game, randomFreePoint(game), randomFreePoint(game));
}

void dropBox(Game& game, sgrl::Vec2 at) {
  constexpr double kHalfSize = 0.6;
  const sgrl::ObstaclePlanning planning =
      game.replanAndRepair ? sgrl::ObstaclePlanning::Repair : sgrl::ObstaclePlanning::SensedOnly;
  const sgrl::Result<sgrl::ObstacleId> id =
      game.world->addObstacle(sgrl::BoxShape{kHalfSize, kHalfSize}, {at, 0.0}, planning);
  if (!id) {
    std::printf("box refused: %s\n", id.message().c_str());
    return;
  }
  game.boxes.push_back({*id, at, kHalfSize});
  std::printf("box dropped at %.1f,%.1f\n", at.x, at.y);
}

/// A left click: on an NPC selects it, elsewhere sends the selected NPC there.
void click(Game& game, sgrl::Vec2 at) {
  for (NpcView& npc : game.npcs) {
    if (std::hypot(npc.x - at.x, npc.y - at.y) > npc.radius * 1.5) continue;
    for (NpcView& other : game.npcs) other.selected = false;
    npc.selected = true;
    return;
  }
  for (const NpcView& npc : game.npcs)
    if (npc.selected) (void)game.world->setGoal(npc.id, at);
}

/// Whether an NPC's disk overlaps a wall, a box or another NPC, by the game's own
/// geometry (a check the tests read from the log; the world promises it never happens).
bool overlapsSomething(const Game& game, const NpcView& npc) {
  constexpr double kSlack = 1e-3;
  const sgrl::Grid& grid = game.level->grid();
  const double s = grid.cellSize();
  const sgrl::Vec2 o = grid.origin();
  const int cx = static_cast<int>(std::floor((npc.x - o.x) / s)), cy = static_cast<int>(std::floor((npc.y - o.y) / s));
  const int reach = static_cast<int>(std::ceil(npc.radius / s)) + 1;
  for (int y = cy - reach; y <= cy + reach; ++y)
    for (int x = cx - reach; x <= cx + reach; ++x) {
      if (!grid.blocked(x, y)) continue;  // outside the grid counts as blocked
      const double ex = std::max({o.x + x * s - npc.x, 0.0, npc.x - (o.x + (x + 1) * s)});
      const double ey = std::max({o.y + y * s - npc.y, 0.0, npc.y - (o.y + (y + 1) * s)});
      if (std::hypot(ex, ey) < npc.radius - kSlack) return true;
    }
  for (const Box& box : game.boxes) {
    const double ex = std::max(std::abs(npc.x - box.centre.x) - box.halfSize, 0.0);
    const double ey = std::max(std::abs(npc.y - box.centre.y) - box.halfSize, 0.0);
    if (std::hypot(ex, ey) < npc.radius - kSlack) return true;
  }
  for (const NpcView& other : game.npcs)
    if (&other != &npc && std::hypot(other.x - npc.x, other.y - npc.y) < npc.radius + other.radius - kSlack)
      return true;
  return false;
}

/// The scripted input of a --frames run, by frame number: four NPCs with goals in the
/// office (the first one near), a box on the third one's way, then four more NPCs.
void scriptedInput(Game& game, int frame) {
  if (frame == 0) {
    spawnNpc(game, {3.5, 3.5}, {12.5, 3.5});
    spawnNpc(game, {44.5, 24.5}, {5.5, 24.5});
    spawnNpc(game, {25.5, 45.5}, {25.5, 3.5});
    spawnNpc(game, {12.5, 30.5}, {40.5, 10.5});
  }
  if (frame == 90) dropBox(game, {25.5, 30.0});
  if (frame == 300) spawnRandomNpcs(game, 4);
}

void handleEvent(Game& game, const SDL_Event& event, const sdl_game::LevelView& view, bool& quit) {
  if (event.type == SDL_QUIT) quit = true;
  if (event.type == SDL_MOUSEBUTTONDOWN) {
    const sgrl::Vec2 at = view.toWorld(event.button.x, event.button.y);
    if (event.button.button == SDL_BUTTON_LEFT) click(game, at);
    if (event.button.button == SDL_BUTTON_RIGHT) dropBox(game, at);
  }
  if (event.type != SDL_KEYDOWN) return;
  switch (event.key.keysym.sym) {
    case SDLK_ESCAPE: quit = true; break;
    case SDLK_SPACE: game.paused = !game.paused; break;
    case SDLK_r:
      game.replanAndRepair = !game.replanAndRepair;
      std::printf("re-planning and repair %s\n", game.replanAndRepair ? "on" : "off");
      break;
    case SDLK_n: spawnRandomNpcs(game, 10); break;
    default: break;
  }
}

/// After a step: react to what happened in it (valid until the next step).
void readEvents(Game& game, Uint32 nowMs) {
  for (const sgrl::NavEvent& event : game.world->events()) {
    NpcView& npc = game.npcs[event.userData];
    switch (event.kind) {
      case sgrl::NavEventKind::GoalReached:
        ++game.arrived;
        npc.flash = {60, 200, 90, 255};
        npc.flashUntilMs = nowMs + 500;
        std::printf("t=%.1f npc %llu reached its goal\n", game.world->simulatedSeconds(),
                    static_cast<unsigned long long>(event.userData));
        break;
      case sgrl::NavEventKind::Stuck:
        ++game.stuck;
        npc.flash = {200, 40, 200, 255};
        npc.flashUntilMs = nowMs + 500;
        std::printf("t=%.1f npc %llu is stuck\n", game.world->simulatedSeconds(),
                    static_cast<unsigned long long>(event.userData));
        break;
      case sgrl::NavEventKind::BlockedMove: ++game.blockedMoves; break;
      default: break;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    std::fprintf(stderr, "usage: %s [level.nav] [--frames N --screenshot out.png]\n", argv[0]);
    return 2;
  }
  const bool headless = options.frames > 0;
  // Headless runs need no display: SDL's dummy video driver and its software renderer.
  if (headless) SDL_SetHint(SDL_HINT_VIDEODRIVER, "dummy");
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::fprintf(stderr, "error: SDL_Init: %s\n", SDL_GetError());
    return 1;
  }

  // 1. The level, loaded once; the world runs on it.
  Game game;
  sgrl::Result<sgrl::NavAsset> loaded = sgrl::NavAsset::loadFile(options.level);
  if (!loaded) {
    std::fprintf(stderr, "error: %s\n", loaded.message().c_str());
    return 1;
  }
  game.level = std::make_shared<const sgrl::NavAsset>(std::move(*loaded));
  sgrl::Result<sgrl::NavWorld> made = sgrl::NavWorld::create(game.level);
  if (!made) {
    std::fprintf(stderr, "error: %s\n", made.message().c_str());
    return 1;
  }
  game.world = std::make_unique<sgrl::NavWorld>(std::move(*made));

  // 2. A window and a renderer; the map drawn once into a texture.
  const int pixelsPerUnit = std::max(2, static_cast<int>(800.0 / game.level->grid().worldSize().x));
  const int width = static_cast<int>(std::lround(game.level->grid().worldSize().x * pixelsPerUnit));
  const int height = static_cast<int>(std::lround(game.level->grid().worldSize().y * pixelsPerUnit));
  SDL_Window* window = SDL_CreateWindow("sgrl", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, 0);
  SDL_Renderer* renderer =
      window ? SDL_CreateRenderer(window, -1, headless ? SDL_RENDERER_SOFTWARE : SDL_RENDERER_ACCELERATED) : nullptr;
  if (!renderer && window) renderer = SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE);
  if (!renderer) {
    std::fprintf(stderr, "error: no SDL window or renderer: %s\n", SDL_GetError());
    return 1;
  }
  int status = 0;
  {
    const sdl_game::LevelView view(renderer, *game.level, pixelsPerUnit);

    // 3. The loop: frame time in, whole fixed steps out, the rest drawn with alpha.
    Uint64 last = SDL_GetPerformanceCounter();
    bool quit = false;
    for (int frame = 0; !quit && (!headless || frame < options.frames); ++frame) {
      const Uint64 now = SDL_GetPerformanceCounter();
      const double frameSeconds =
          headless ? 1.0 / 30.0 : static_cast<double>(now - last) / static_cast<double>(SDL_GetPerformanceFrequency());
      last = now;
      const Uint32 nowMs = headless ? static_cast<Uint32>(frame * 1000 / 30) : SDL_GetTicks();

      SDL_Event event;
      while (SDL_PollEvent(&event)) handleEvent(game, event, view, quit);
      if (headless) scriptedInput(game, frame);

      double alpha = 0.0;
      if (!game.paused) {
        const sgrl::Result<sgrl::NavStepInfo> stepped = game.world->step(frameSeconds);
        if (!stepped) {
          std::fprintf(stderr, "error: %s\n", stepped.message().c_str());
          return 1;
        }
        alpha = stepped->alpha;
        readEvents(game, nowMs);
      }
      // Where to draw each NPC: between its last two fixed-step poses.
      for (NpcView& npc : game.npcs) {
        const sgrl::Result<sgrl::AgentState> s = game.world->agent(npc.id);
        if (!s) continue;
        npc.x = s->previousPose.x + alpha * (s->pose.x - s->previousPose.x);
        npc.y = s->previousPose.y + alpha * (s->pose.y - s->previousPose.y);
        const double turn = std::remainder(s->pose.theta - s->previousPose.theta, 2.0 * M_PI);
        npc.heading = s->previousPose.theta + alpha * turn;
      }
      for (const NpcView& npc : game.npcs) game.overlaps += overlapsSomething(game, npc);

      view.draw(*game.world, game.boxes, game.npcs, nowMs);
      if (headless && frame + 1 == options.frames && !options.screenshot.empty()) {
        if (!sdl_game::writeScreenshot(renderer, width, height, options.screenshot)) status = 1;
      }
      SDL_RenderPresent(renderer);
    }
  }
  std::printf("npcs %zu, arrived %zu, stuck %zu, blocked moves %zu, overlaps %zu, %.1f s simulated\n", game.npcs.size(),
              game.arrived, game.stuck, game.blockedMoves, game.overlaps, game.world->simulatedSeconds());
  SDL_DestroyRenderer(renderer);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return status;
}
