#pragma once
// Drawing the level and its NPCs with SDL2's 2D renderer: the world-to-screen mapping
// (world y up, screen y down), the static layers baked once into a texture, and the
// things that move. Uses only the public sgrl runtime headers.
#include <SDL.h>

#include <vector>

#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"

namespace sdl_game {

/// A box the player dropped (drawn by the game; the world knows it as an obstacle).
struct Box {
  sgrl::ObstacleId id;
  sgrl::Vec2 centre{};
  double halfSize = 0.5;
};

/// What the renderer shows of an NPC this frame (interpolated between fixed steps).
struct NpcView {
  sgrl::AgentId id;
  double x = 0.0, y = 0.0, heading = 0.0;
  double radius = 0.3;
  bool selected = false;
  Uint32 flashUntilMs = 0;  ///< highlight after an event (goal reached, stuck)
  SDL_Color flash{255, 255, 255, 255};
};

/// Colours the tests look for in the screenshot.
inline constexpr SDL_Color kNpcColour{230, 80, 30, 255};
inline constexpr SDL_Color kPathColour{40, 110, 230, 255};

class LevelView {
 public:
  /// pixelsPerUnit: screen pixels per world unit.
  LevelView(SDL_Renderer* renderer, const sgrl::NavAsset& level, int pixelsPerUnit);
  ~LevelView();
  LevelView(const LevelView&) = delete;
  LevelView& operator=(const LevelView&) = delete;

  int widthPixels() const { return width_; }
  int heightPixels() const { return height_; }
  SDL_Point toScreen(sgrl::Vec2 world) const;
  sgrl::Vec2 toWorld(int x, int y) const;

  /// The whole frame: map and alert areas, boxes, every NPC's remaining plan, the NPCs.
  void draw(const sgrl::NavWorld& world, const std::vector<Box>& boxes, const std::vector<NpcView>& npcs,
            Uint32 nowMs) const;

 private:
  void drawDisc(sgrl::Vec2 centre, double radius, SDL_Color colour) const;

  SDL_Renderer* renderer_;
  SDL_Texture* background_ = nullptr;  ///< map and alert areas, drawn once
  const sgrl::NavAsset& level_;
  int pixelsPerUnit_;
  int width_ = 0, height_ = 0;
};

}  // namespace sdl_game
