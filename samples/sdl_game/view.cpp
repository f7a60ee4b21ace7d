#include "view.h"

#include <algorithm>
#include <cmath>

namespace sdl_game {

LevelView::LevelView(SDL_Renderer* renderer, const sgrl::NavAsset& level, int pixelsPerUnit)
    : renderer_(renderer), level_(level), pixelsPerUnit_(pixelsPerUnit) {
  const sgrl::Grid& grid = level.grid();
  const sgrl::Vec2 size = grid.worldSize();
  width_ = static_cast<int>(std::lround(size.x * pixelsPerUnit));
  height_ = static_cast<int>(std::lround(size.y * pixelsPerUnit));
  // The static layers never change: draw them once into a texture.
  background_ = SDL_CreateTexture(renderer, SDL_PIXELFORMAT_RGBA8888, SDL_TEXTUREACCESS_TARGET, width_, height_);
  SDL_SetRenderTarget(renderer, background_);
  SDL_SetRenderDrawColor(renderer, 250, 250, 245, 255);
  SDL_RenderClear(renderer);
  const sgrl::Grid& planning = level.planningGrid();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.blocked(x, y)) {
        SDL_SetRenderDrawColor(renderer, 30, 30, 35, 255);
      } else if (planning.blocked(x, y)) {
        SDL_SetRenderDrawColor(renderer, 250, 232, 150, 255);  // alert area
      } else {
        continue;
      }
      const sgrl::Vec2 corner = grid.cellCenter(x, y);
      const double half = grid.cellSize() / 2.0;
      const SDL_Point a = toScreen({corner.x - half, corner.y + half});
      const SDL_Point b = toScreen({corner.x + half, corner.y - half});
      const SDL_Rect cell{a.x, a.y, b.x - a.x, b.y - a.y};
      SDL_RenderFillRect(renderer, &cell);
    }
  SDL_SetRenderTarget(renderer, nullptr);
}

LevelView::~LevelView() {
  if (background_) SDL_DestroyTexture(background_);
}

SDL_Point LevelView::toScreen(sgrl::Vec2 world) const {
  const sgrl::Vec2 origin = level_.grid().origin();
  return {static_cast<int>(std::lround((world.x - origin.x) * pixelsPerUnit_)),
          height_ - static_cast<int>(std::lround((world.y - origin.y) * pixelsPerUnit_))};
}

sgrl::Vec2 LevelView::toWorld(int x, int y) const {
  const sgrl::Vec2 origin = level_.grid().origin();
  return {origin.x + (x + 0.5) / pixelsPerUnit_, origin.y + (height_ - y - 0.5) / pixelsPerUnit_};
}

void LevelView::drawDisc(sgrl::Vec2 centre, double radius, SDL_Color colour) const {
  SDL_SetRenderDrawColor(renderer_, colour.r, colour.g, colour.b, colour.a);
  const SDL_Point c = toScreen(centre);
  const int r = std::max(2, static_cast<int>(std::lround(radius * pixelsPerUnit_)));
  for (int dy = -r; dy <= r; ++dy) {
    const int dx = static_cast<int>(std::sqrt(static_cast<double>(r * r - dy * dy)));
    SDL_RenderDrawLine(renderer_, c.x - dx, c.y + dy, c.x + dx, c.y + dy);
  }
}

void LevelView::draw(const sgrl::NavWorld& world, const std::vector<Box>& boxes, const std::vector<NpcView>& npcs,
                     Uint32 nowMs) const {
  SDL_RenderCopy(renderer_, background_, nullptr, nullptr);
  for (const Box& box : boxes) {
    const SDL_Point a = toScreen({box.centre.x - box.halfSize, box.centre.y + box.halfSize});
    const SDL_Point b = toScreen({box.centre.x + box.halfSize, box.centre.y - box.halfSize});
    const SDL_Rect rect{a.x, a.y, b.x - a.x, b.y - a.y};
    SDL_SetRenderDrawColor(renderer_, 120, 120, 120, 255);
    SDL_RenderFillRect(renderer_, &rect);
  }
  for (const NpcView& npc : npcs) {
    const sgrl::Result<sgrl::AgentState> state = world.agent(npc.id);
    if (!state || state->status != sgrl::AgentStatus::Moving) continue;
    // The rest of the plan: from the NPC through its remaining subgoals.
    SDL_SetRenderDrawColor(renderer_, kPathColour.r, kPathColour.g, kPathColour.b, 255);
    SDL_Point from = toScreen({npc.x, npc.y});
    for (std::size_t i = state->subgoalIndex; i < state->subgoals.size(); ++i) {
      const SDL_Point to = toScreen(state->subgoals[i]);
      for (int offset = -1; offset <= 1; ++offset)  // three pixels wide
        SDL_RenderDrawLine(renderer_, from.x + offset, from.y, to.x + offset, to.y);
      from = to;
    }
  }
  for (const NpcView& npc : npcs) {
    const bool flashing = nowMs < npc.flashUntilMs;
    if (npc.selected) drawDisc({npc.x, npc.y}, npc.radius * 1.5, SDL_Color{60, 200, 90, 255});
    drawDisc({npc.x, npc.y}, npc.radius, flashing ? npc.flash : kNpcColour);
    // The heading: a short dark line from the centre to the rim.
    const SDL_Point c = toScreen({npc.x, npc.y});
    const SDL_Point rim =
        toScreen({npc.x + std::cos(npc.heading) * npc.radius, npc.y + std::sin(npc.heading) * npc.radius});
    SDL_SetRenderDrawColor(renderer_, 20, 20, 20, 255);
    SDL_RenderDrawLine(renderer_, c.x, c.y, rim.x, rim.y);
  }
}

}  // namespace sdl_game
