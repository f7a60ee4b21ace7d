#include "physics/free_space_index.h"

#include <algorithm>
#include <cmath>

namespace sgrl::physics {

namespace {

// Box2D keeps coordinates as floats (about 1.2e-7 relative) and its GJK distance adds a
// few ulps more. The margin is far beyond that: an absolute part for coordinates near 0,
// and a part relative to the coordinates' size (80 float ulps).
constexpr double kAbsoluteMargin = 1e-3;
constexpr double kRelativeMargin = 1e-5;

// The map's clearance codes: the squared gap, in cells, from a cell to the nearest blocked
// cell (or the outside) within two cells; 4 when there is none that near.
constexpr int kWindow = 2;
constexpr std::uint8_t kFarCode = 4;

double distanceToBounds(Vec2 p, const Bounds& b) {
  const double dx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
  const double dy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

FreeSpaceIndex::FreeSpaceIndex(const Grid& grid)
    : width_(grid.width()), height_(grid.height()), cellSize_(grid.cellSize()), origin_(grid.origin()) {
  if (grid.cellCount() == 0) return;
  clearanceCode_.assign(grid.cellCount(), kFarCode);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      std::uint8_t code = kFarCode;
      for (int dy = -kWindow; dy <= kWindow && code > 0; ++dy)
        for (int dx = -kWindow; dx <= kWindow; ++dx) {
          if (!grid.blocked(x + dx, y + dy)) continue;  // outside the grid counts as blocked
          const int gx = std::max(std::abs(dx) - 1, 0), gy = std::max(std::abs(dy) - 1, 0);
          code = std::min(code, static_cast<std::uint8_t>(gx * gx + gy * gy));
        }
      clearanceCode_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] =
          code;
    }
  // Buckets of at least two world units (and two cells), at most about 65536 of them.
  const double sideX = width_ * cellSize_, sideY = height_ * cellSize_;
  bucketSide_ = std::max({2.0, 2.0 * cellSize_, std::sqrt(sideX * sideY / 65536.0)});
  bucketsX_ = std::max(1, static_cast<int>(std::ceil(sideX / bucketSide_)));
  bucketsY_ = std::max(1, static_cast<int>(std::ceil(sideY / bucketSide_)));
  bucketHead_.assign(static_cast<std::size_t>(bucketsX_) * static_cast<std::size_t>(bucketsY_), -1);
}

FreeSpaceIndex::Entry& FreeSpaceIndex::entry(std::uint32_t slot) {
  if (slot >= entries_.size()) entries_.resize(slot + 1);
  return entries_[slot];
}

int FreeSpaceIndex::bucketX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x) / bucketSide_)), 0, bucketsX_ - 1);
}
int FreeSpaceIndex::bucketY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y) / bucketSide_)), 0, bucketsY_ - 1);
}

void FreeSpaceIndex::unlinkAgent(std::uint32_t slot) {
  Entry& e = entries_[slot];
  if (e.prev >= 0)
    entries_[static_cast<std::size_t>(e.prev)].next = e.next;
  else
    bucketHead_[static_cast<std::size_t>(e.bucket)] = e.next;
  if (e.next >= 0) entries_[static_cast<std::size_t>(e.next)].prev = e.prev;
  e.prev = e.next = e.bucket = -1;
}

void FreeSpaceIndex::placeAgent(std::uint32_t slot, Vec2 centre, double radius) {
  if (bucketHead_.empty()) return;
  Entry& e = entry(slot);
  if (e.kind == Entry::Kind::Obstacle) remove(slot);
  const int bucket = bucketY(centre.y) * bucketsX_ + bucketX(centre.x);
  Entry& agent = entries_[slot];
  if (agent.kind == Entry::Kind::Agent && agent.bucket != bucket) unlinkAgent(slot);
  if (agent.kind != Entry::Kind::Agent || agent.bucket != bucket) {
    agent.bucket = bucket;
    agent.prev = -1;
    agent.next = bucketHead_[static_cast<std::size_t>(bucket)];
    if (agent.next >= 0) entries_[static_cast<std::size_t>(agent.next)].prev = static_cast<std::int32_t>(slot);
    bucketHead_[static_cast<std::size_t>(bucket)] = static_cast<std::int32_t>(slot);
  }
  agent.kind = Entry::Kind::Agent;
  agent.centre = centre;
  agent.radius = radius;
  maxAgentRadius_ = std::max(maxAgentRadius_, radius);
}

void FreeSpaceIndex::placeObstacle(std::uint32_t slot, Bounds bounds) {
  if (bucketHead_.empty()) return;
  Entry& e = entry(slot);
  if (e.kind == Entry::Kind::Agent) remove(slot);
  Entry& obstacle = entries_[slot];
  if (obstacle.kind != Entry::Kind::Obstacle) {
    obstacle.kind = Entry::Kind::Obstacle;
    obstacle.listIndex = static_cast<std::uint32_t>(obstacles_.size());
    obstacles_.push_back({slot, bounds});
  } else {
    obstacles_[obstacle.listIndex].bounds = bounds;
  }
}

void FreeSpaceIndex::remove(std::uint32_t slot) {
  if (slot >= entries_.size()) return;
  Entry& e = entries_[slot];
  if (e.kind == Entry::Kind::Agent) unlinkAgent(slot);
  if (e.kind == Entry::Kind::Obstacle) {
    // Swap-remove: the order of the list does not matter to a yes/no answer.
    const ListedObstacle last = obstacles_.back();
    obstacles_[e.listIndex] = last;
    entries_[last.slot].listIndex = e.listIndex;
    obstacles_.pop_back();
  }
  e = Entry{};
}

double FreeSpaceIndex::cellClearance(Vec2 p) const {
  const double fx = std::floor((p.x - origin_.x) / cellSize_), fy = std::floor((p.y - origin_.y) / cellSize_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return 0.0;  // outside (or NaN)
  static constexpr double kRootOfCode[] = {0.0, 1.0, 1.4142135623730951, 0.0, 2.0};
  const auto index = static_cast<std::size_t>(fy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(fx);
  // Rounded down by the margin the callers add; sqrt 2 is within 1e-16 of its double.
  return kRootOfCode[clearanceCode_[index]] * cellSize_;
}

bool FreeSpaceIndex::surelyFree(Vec2 centre, double radius, std::int64_t ignoreSlot) const {
  if (bucketHead_.empty() || obstacles_.size() > kMaxListedObstacles) return false;
  const double margin = kAbsoluteMargin + kRelativeMargin * std::max({std::abs(centre.x), std::abs(centre.y), radius});
  const double reach = radius + margin;
  if (cellClearance(centre) <= reach) return false;
  for (const ListedObstacle& o : obstacles_)
    if (static_cast<std::int64_t>(o.slot) != ignoreSlot && distanceToBounds(centre, o.bounds) <= reach) return false;
  const double q = reach + maxAgentRadius_;
  const int x0 = bucketX(centre.x - q), x1 = bucketX(centre.x + q);
  const int y0 = bucketY(centre.y - q), y1 = bucketY(centre.y + q);
  for (int by = y0; by <= y1; ++by)
    for (int bx = x0; bx <= x1; ++bx)
      for (std::int32_t s = bucketHead_[static_cast<std::size_t>(by) * static_cast<std::size_t>(bucketsX_) +
                                        static_cast<std::size_t>(bx)];
           s >= 0;) {
        const Entry& e = entries_[static_cast<std::size_t>(s)];
        if (s != ignoreSlot) {
          const double dx = e.centre.x - centre.x, dy = e.centre.y - centre.y;
          const double limit = reach + e.radius;
          if (dx * dx + dy * dy <= limit * limit) return false;
        }
        s = e.next;
      }
  return true;
}

}  // namespace sgrl::physics
