#include "sgrl/subgoal_clearance.h"

#include <cstdlib>
#include <vector>

#include "sgrl/detail/assert.h"

namespace sgrl {

bool isSubgoalCell(const Grid& grid, int x, int y) {
  if (grid.blocked(x, y)) return false;
  for (int d = 4; d < 8; ++d) {
    const int dx = kDirectionDx[d], dy = kDirectionDy[d];
    if (grid.blocked(x + dx, y + dy) && grid.free(x + dx, y) && grid.free(x, y + dy)) return true;
  }
  return false;
}

SubgoalClearance::SubgoalClearance(const Grid& grid) : width_(grid.width()), height_(grid.height()) {
  SGRL_ASSERT(width_ <= kMaxSide && height_ <= kMaxSide);
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  clearances_.assign(w * h, Clearances{{0, 0, 0, 0}, kFreeCell});
  if (w == 0 || h == 0) return;
  // The occupancy with a blocked border one cell wide, so that neighbour reads need no
  // bounds checks (cells outside the map are blocked, conventions 2). Rebuilding a baked level
  // runs this on every load, so it is written for speed: row pointers, no branches on
  // the border.
  const std::size_t pw = w + 2;
  std::vector<std::uint8_t> stop(pw * (h + 2), 1);
  const std::uint8_t* cells = grid.cells().data();
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) stop[(y + 1) * pw + x + 1] = cells[y * w + x];

  // Definition 1, in id order (row-major from the bottom-left). Row pointers start at
  // the padded rows' first (border) cell: map cell x is entry x + 1.
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* below = stop.data() + y * pw;
    const std::uint8_t* row = below + pw;
    const std::uint8_t* above = row + pw;
    Clearances* out = clearances_.data() + y * w;
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t c = x + 1;
      // Bitwise, not short-circuit: on cluttered maps these tests are coin flips.
      const unsigned free = row[c] ^ 1u, east = row[c + 1] ^ 1u, west = row[c - 1] ^ 1u;
      const unsigned north = above[c] ^ 1u, south = below[c] ^ 1u;
      const unsigned corner = (above[c + 1] & east & north) | (above[c - 1] & west & north) |
                              (below[c - 1] & west & south) | (below[c + 1] & east & south);
      if (!free) {
        out[x].code = kBlockedCell;
      } else if (corner) {
        out[x].code = static_cast<std::uint32_t>(subgoals_.size());
        subgoals_.push_back({static_cast<int>(x), static_cast<int>(y)});
      }
    }
  }
  // Movement stops at blocked cells, the border and subgoals.
  for (const Cell& c : subgoals_) stop[static_cast<std::size_t>(c.y + 1) * pw + static_cast<std::size_t>(c.x) + 1] = 1;

  // One sweep per direction: a cell's clearance toward c is 0 when its neighbour along c
  // stops movement, else that neighbour's clearance + 1.
  const auto step = [](std::uint8_t stops, std::uint16_t next) {  // branch-free: stops is 0 or 1
    return static_cast<std::uint16_t>((next + 1u) & (stops - 1u));
  };
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* row = stop.data() + (y + 1) * pw;  // map cell x is row[x + 1]
    Clearances* out = clearances_.data() + y * w;
    out[w - 1].moves[0] = 0;  // E: the border
    for (std::size_t x = w - 1; x-- > 0;) out[x].moves[0] = step(row[x + 2], out[x + 1].moves[0]);
    out[0].moves[2] = 0;  // W
    for (std::size_t x = 1; x < w; ++x) out[x].moves[2] = step(row[x], out[x - 1].moves[2]);
  }
  for (std::size_t x = 0; x < w; ++x) clearances_[(h - 1) * w + x].moves[1] = 0;  // N
  for (std::size_t y = h - 1; y-- > 0;) {
    const std::uint8_t* above = stop.data() + (y + 2) * pw + 1;
    Clearances* out = clearances_.data() + y * w;
    const Clearances* next = out + w;
    for (std::size_t x = 0; x < w; ++x) out[x].moves[1] = step(above[x], next[x].moves[1]);
  }
  for (std::size_t x = 0; x < w; ++x) clearances_[x].moves[3] = 0;  // S
  for (std::size_t y = 1; y < h; ++y) {
    const std::uint8_t* below = stop.data() + y * pw + 1;
    Clearances* out = clearances_.data() + y * w;
    const Clearances* next = out - w;
    for (std::size_t x = 0; x < w; ++x) out[x].moves[3] = step(below[x], next[x].moves[3]);
  }
}

bool SubgoalClearance::directHReachable(Cell a, Cell b) const {
  if (!free(a.x, a.y) || !free(b.x, b.y)) return false;
  const int dx = b.x - a.x, dy = b.y - a.y;
  const int ax = std::abs(dx), ay = std::abs(dy);
  const int diagonalMoves = ax < ay ? ax : ay;
  const int cardinalMoves = (ax > ay ? ax : ay) - diagonalMoves;
  if (diagonalMoves + cardinalMoves == 0) return true;
  // Cardinal direction of the straight part (if any), index into E, N, W, S.
  const int c = ax > ay ? (dx > 0 ? 0 : 2) : (dy > 0 ? 1 : 3);
  // Reaching b along c from row cell u: cells up to b's predecessor free non-subgoal, b free.
  const auto endsAtB = [&](Cell u) {
    const int k = clearance(u.x, u.y, c);
    return k >= cardinalMoves || (k == cardinalMoves - 1 && isSubgoal(b.x, b.y));
  };
  if (diagonalMoves == 0) return endsAtB(a);
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  Cell u = a;
  for (int i = 0; i < diagonalMoves; ++i) {
    // Rows before the last one must clear the whole width of the parallelogram.
    if (cardinalMoves > 0 && clearance(u.x, u.y, c) < cardinalMoves) return false;
    if (!free(u.x + sx, u.y) || !free(u.x, u.y + sy)) return false;
    u = {u.x + sx, u.y + sy};
    const bool last = i + 1 == diagonalMoves;
    if (last && cardinalMoves == 0) return true;  // u == b, known free
    if (code(u.x, u.y) != kFreeCell) return false;
  }
  return endsAtB(u);
}

std::size_t SubgoalClearance::memoryBytes() const {
  return clearances_.capacity() * sizeof(Clearances) + subgoals_.capacity() * sizeof(Cell);
}

}  // namespace sgrl
