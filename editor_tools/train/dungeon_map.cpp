#include "train/dungeon_map.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace sgrl::tools {

namespace {

struct Room {
  int x = 0, y = 0, width = 0, height = 0;  // lower-left tile and size
  int centreX() const { return x + width / 2; }
  int centreY() const { return y + height / 2; }
  /// Where a corridor `band` tiles wide leaves the room: at its centre, moved back so
  /// that the whole band lies inside the room (and so inside the map's border).
  int anchorX(int band) const { return std::min(centreX(), x + width - band); }
  int anchorY(int band) const { return std::min(centreY(), y + height - band); }
};

/// Uniform-enough integer in [low, high] from the generator, the same on every library.
int draw(std::mt19937_64& rng, int low, int high) {
  return low + static_cast<int>(rng() % static_cast<std::uint64_t>(high - low + 1));
}

/// A draw in [0, 1) from the top 53 bits.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool apart(const Room& a, const Room& b, int gap) {
  return a.x + a.width + gap <= b.x || b.x + b.width + gap <= a.x || a.y + a.height + gap <= b.y ||
         b.y + b.height + gap <= a.y;
}

void carve(Grid& grid, int x0, int y0, int x1, int y1) {  // inclusive, clipped inside the border
  for (int y = std::max(1, std::min(y0, y1)); y <= std::min(grid.height() - 2, std::max(y0, y1)); ++y)
    for (int x = std::max(1, std::min(x0, x1)); x <= std::min(grid.width() - 2, std::max(x0, x1)); ++x)
      grid.setBlocked(x, y, false);
}

/// An L-shaped corridor `width` tiles wide from a's centre to b's, horizontal leg first
/// or vertical leg first.
void corridor(Grid& grid, const Room& a, const Room& b, int width, bool horizontalFirst) {
  const int ax = a.anchorX(width), ay = a.anchorY(width), bx = b.anchorX(width), by = b.anchorY(width);
  const int w = width - 1;
  if (horizontalFirst) {
    carve(grid, ax, ay, bx + w, ay + w);
    carve(grid, bx, ay, bx + w, by + w);
  } else {
    carve(grid, ax, ay, ax + w, by + w);
    carve(grid, ax, by, bx + w, by + w);
  }
}

Status outOfRange(const char* field, double value, const std::string& limits) {
  return Error{std::string("dungeon map: ") + field + " is " + std::to_string(value) + "; expected " + limits};
}

}  // namespace

Status DungeonMapSettings::validate() const {
  if (width < 16 || width > 4096) return outOfRange("width", width, "16 to 4096 tiles");
  if (height < 16 || height > 4096) return outOfRange("height", height, "16 to 4096 tiles");
  if (rooms < 2 || rooms > 4096) return outOfRange("rooms", rooms, "2 to 4096");
  if (minRoomSide < 2) return outOfRange("minRoomSide", minRoomSide, "at least 2 tiles");
  if (maxRoomSide < minRoomSide || maxRoomSide > std::min(width, height) - 2)
    return outOfRange("maxRoomSide", maxRoomSide, "minRoomSide to the map's smaller side minus 2 tiles");
  if (corridorWidth < 1 || corridorWidth > minRoomSide)
    return outOfRange("corridorWidth", corridorWidth, "1 to minRoomSide tiles");
  if (!(loopShare >= 0.0 && loopShare <= 1.0)) return outOfRange("loopShare", loopShare, "a share in [0, 1]");
  return {};
}

Result<Grid> dungeonMap(const DungeonMapSettings& settings, std::uint64_t seed) {
  if (Status s = settings.validate(); !s) return s.error();
  std::mt19937_64 rng(seed);
  Grid grid(settings.width, settings.height);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) grid.setBlocked(x, y);
  std::vector<Room> rooms;
  constexpr int kTriesPerRoom = 50;
  constexpr int kWallBetweenRooms = 2;
  for (int tries = 0; tries < settings.rooms * kTriesPerRoom && static_cast<int>(rooms.size()) < settings.rooms;
       ++tries) {
    Room room;
    room.width = draw(rng, settings.minRoomSide, settings.maxRoomSide);
    room.height = draw(rng, settings.minRoomSide, settings.maxRoomSide);
    room.x = draw(rng, 1, settings.width - 1 - room.width);
    room.y = draw(rng, 1, settings.height - 1 - room.height);
    if (std::all_of(rooms.begin(), rooms.end(), [&](const Room& other) { return apart(room, other, kWallBetweenRooms); }))
      rooms.push_back(room);
  }
  if (rooms.size() < 2)
    return Error{"dungeon map: only " + std::to_string(rooms.size()) + " room fits in " + std::to_string(settings.width) +
                 " x " + std::to_string(settings.height) + " tiles; make the map larger or maxRoomSide smaller"};
  for (const Room& room : rooms) carve(grid, room.x, room.y, room.x + room.width - 1, room.y + room.height - 1);
  const auto distance2 = [](const Room& a, const Room& b) {
    const long dx = a.centreX() - b.centreX(), dy = a.centreY() - b.centreY();
    return dx * dx + dy * dy;
  };
  for (std::size_t i = 1; i < rooms.size(); ++i) {
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < i; ++j)
      if (distance2(rooms[i], rooms[j]) < distance2(rooms[i], rooms[nearest])) nearest = j;
    corridor(grid, rooms[i], rooms[nearest], settings.corridorWidth, (rng() & 1u) != 0);
  }
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (unit(rng) >= settings.loopShare) continue;
    const std::size_t other = static_cast<std::size_t>(draw(rng, 0, static_cast<int>(rooms.size()) - 1));
    if (other != i) corridor(grid, rooms[i], rooms[other], settings.corridorWidth, (rng() & 1u) != 0);
  }
  return grid;
}

}  // namespace sgrl::tools
