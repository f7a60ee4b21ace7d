#include "route_pairs.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "import/import_text.h"
#include "sgrl/octile.h"
#include "sgrl/portable_math.h"

namespace sgrl::cli {

std::vector<Cell> cellsThatFit(const std::vector<Cell>& component, const DistanceMap& distances, double radius) {
  const double needed = radius + distances.grid().cellSize() * 0.70710678118654757;
  std::vector<Cell> out;
  for (const Cell& c : component)
    if (distances.distance(c.x, c.y) >= needed) out.push_back(c);
  return out;
}

std::vector<Cell> largestComponent(const Grid& planning) {
  constexpr std::uint32_t kUnlabelled = 0;
  std::vector<std::uint32_t> label(planning.cellCount(), kUnlabelled);
  std::vector<Cell> best, current, frontier;
  std::uint32_t next = 0;
  for (int y = 0; y < planning.height(); ++y)
    for (int x = 0; x < planning.width(); ++x) {
      if (planning.blocked(x, y) || label[planning.index(x, y)] != kUnlabelled) continue;
      ++next;
      current.clear();
      frontier.assign(1, Cell{x, y});
      label[planning.index(x, y)] = next;
      while (!frontier.empty()) {
        const Cell c = frontier.back();
        frontier.pop_back();
        current.push_back(c);
        for (int d = 0; d < 8; ++d) {
          const int dx = kDirectionDx[d], dy = kDirectionDy[d];
          if (!moveAllowed(planning, c.x, c.y, dx, dy)) continue;
          std::uint32_t& seen = label[planning.index(c.x + dx, c.y + dy)];
          if (seen != kUnlabelled) continue;
          seen = next;
          frontier.push_back({c.x + dx, c.y + dy});
        }
      }
      if (current.size() > best.size()) best.swap(current);
    }
  std::sort(best.begin(), best.end(), [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return best;
}

RoutePairDraws::RoutePairDraws(const Grid& planning, std::vector<Cell> component, double minLength, std::uint64_t seed)
    : planning_(planning), component_(std::move(component)), minLength_(minLength), rng_(seed) {
  if (component_.empty()) return;
  Cell lo = component_.front(), hi = lo;
  for (Cell c : component_) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  span_ = portableHypot(hi.x - lo.x, hi.y - lo.y) * planning_.cellSize();
}

Result<RoutePair> RoutePairDraws::next() {
  if (component_.empty()) return Error{"the level has no free planning cell to start from"};
  constexpr int kStartDraws = 100;
  std::vector<Cell> goals;
  for (int draw = 0; draw < kStartDraws; ++draw) {
    const Cell start = component_[rng_() % component_.size()];
    const Vec2 from = planning_.cellCenter(start.x, start.y);
    goals.clear();
    for (Cell c : component_) {
      const Vec2 p = planning_.cellCenter(c.x, c.y);
      if (portableHypot(p.x - from.x, p.y - from.y) >= minLength_) goals.push_back(c);
    }
    if (goals.empty()) continue;
    const Cell goal = goals[rng_() % goals.size()];
    return RoutePair{from, planning_.cellCenter(goal.x, goal.y)};
  }
  return Error{"--min-length " + tools::detail::formatNumber(minLength_) + ": " + std::to_string(kStartDraws) +
               " random starts had no goal that far in the level's largest connected region (" +
               std::to_string(component_.size()) + " planning cells, spanning " + tools::detail::formatNumber(span_) +
               " world units); lower --min-length"};
}

}  // namespace sgrl::cli
