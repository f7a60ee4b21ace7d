// Full build: exact separable Euclidean distance transform in two passes.
//  1. Column pass: distance from each cell to the nearest blocked cell in its own
//     column (a forward and a backward sweep over whole rows, so memory is read in
//     order and the inner loops vectorise).
//  2. Row pass: per row, the lower envelope of the parabolas (x - i)^2 + column(i)^2
//     gives the exact squared distance (Felzenszwalb-Huttenlocher, integer form).
//     Each run of free cells is bounded by blocked cells, so it is solved on its own.
// The outside of the map is a virtual blocked border: row -1 and row height in the
// column pass, columns -1 and width (whole blocked columns) in the row pass.
#include "sgrl/distance_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "distance/parabola_envelope.h"
#include "sgrl/detail/portability.h"

namespace sgrl {

using distance_detail::kNoColumnSite;
using distance_detail::ParabolaEnvelope;

Result<DistanceMap> DistanceMap::build(const Grid& grid, bool outsideIsBlocked) {
  DistanceMap map;
  if (Status built = map.rebuild(grid, outsideIsBlocked); !built) return built.error();
  return map;
}

Status DistanceMap::rebuild(const Grid& grid, bool outsideIsBlocked) {
  // Larger sides would overflow the int16 column distances and int32 squared distances.
  if (grid.width() > kMaxSide || grid.height() > kMaxSide)
    return Error{"distance map: the grid of " + std::to_string(grid.width()) + " x " + std::to_string(grid.height()) +
                     " cells exceeds the limit of " + std::to_string(kMaxSide) +
                     " cells a side (DistanceMap::kMaxSide); downsample the map or split it into smaller levels",
                 ErrorCode::BadArgument};
  grid_ = grid;
  outsideIsBlocked_ = outsideIsBlocked;
  stats_ = {};
  // Every entry is overwritten below, so resize (which keeps old values) suffices.
  const std::size_t cells = grid_.cellCount();
  squared_.resize(cells);
  columnDistance_.resize(cells);
  envelopePositions_.resize(static_cast<std::size_t>(grid_.width()) + 2);
  envelopeValues_.resize(static_cast<std::size_t>(grid_.width()) + 2);
  rowScratch_.resize(static_cast<std::size_t>(grid_.width()));
  // Update scratch (stamps, spans) is sized by the next update if the shape changed.
  if (spanMin_.size() != static_cast<std::size_t>(grid_.height()) || stamp_.size() != cells) stamp_.clear();
  buildColumnDistances();
  buildAllRows();
  return Status::success();
}

namespace {

// Row kernels of the column pass on whole rows. Fixed-size chunks let -O2 (whose
// cost model only vectorises loops without a scalar remainder) use SIMD.
constexpr int kChunk = 16;

// Free cell: one more than the cell below (capped); blocked cell: 0. blocked is 0 or
// 1, so (blocked - 1) is an all-ones mask on free cells and 0 on blocked ones.
inline std::int16_t upwardValue(std::uint8_t blocked, std::int16_t below) {
  const std::int32_t up = below + 1;
  return static_cast<std::int16_t>((up < kNoColumnSite ? up : kNoColumnSite) &
                                   (static_cast<std::int32_t>(blocked) - 1));
}

inline std::int16_t downwardValue(std::int16_t own, std::int16_t above) {
  return static_cast<std::int16_t>(own < above + 1 ? own : above + 1);
}

void upwardRow(const std::uint8_t* SGRL_RESTRICT blocked, const std::int16_t* SGRL_RESTRICT below,
               std::int16_t* SGRL_RESTRICT row, int width) {
  int x = 0;
  for (; x + kChunk <= width; x += kChunk)
    for (int i = 0; i < kChunk; ++i) row[x + i] = upwardValue(blocked[x + i], below[x + i]);
  for (; x < width; ++x) row[x] = upwardValue(blocked[x], below[x]);
}

void downwardRow(const std::int16_t* SGRL_RESTRICT above, std::int16_t* SGRL_RESTRICT row, int width) {
  int x = 0;
  for (; x + kChunk <= width; x += kChunk)
    for (int i = 0; i < kChunk; ++i) row[x + i] = downwardValue(row[x + i], above[x + i]);
  for (; x < width; ++x) row[x] = downwardValue(row[x], above[x]);
}

}  // namespace

void DistanceMap::buildColumnDistances() {
  const int width = grid_.width(), height = grid_.height();
  if (width == 0 || height == 0) return;
  const std::uint8_t* blocked = grid_.cells().data();
  std::int16_t* column = columnDistance_.data();
  const std::int16_t belowMap = outsideIsBlocked_ ? 1 : kNoColumnSite;
  for (int x = 0; x < width; ++x) column[x] = blocked[x] ? 0 : belowMap;
  // Upward sweep: distance to the nearest blocked cell at or below.
  for (int y = 1; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    upwardRow(blocked + row, column + row - width, column + row, width);
  }
  // Downward sweep: also consider blocked cells above (and the border above the map).
  std::int16_t* top = column + static_cast<std::size_t>(height - 1) * width;
  if (outsideIsBlocked_)
    for (int x = 0; x < width; ++x) top[x] = std::min<std::int16_t>(top[x], 1);
  for (int y = height - 2; y >= 0; --y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    downwardRow(column + row + width, column + row, width);
  }
}

void DistanceMap::evaluateFreeRun(int y, int x0, int x1) {
  const int width = grid_.width();
  const std::int16_t* column = columnDistance_.data() + static_cast<std::size_t>(y) * width;
  std::int32_t* squared = squared_.data() + static_cast<std::size_t>(y) * width;
  // Cells x0 - 1 and x1 are blocked (or the virtual border): no column beyond them
  // can be nearer than they are, so the run is solved on its own.
  const bool leftEnd = x0 > 0 || outsideIsBlocked_;
  const bool rightEnd = x1 < width || outsideIsBlocked_;
  ParabolaEnvelope envelope(envelopePositions_.data(), envelopeValues_.data());
  if (leftEnd && rightEnd) {
    // Column x (h = x - (x0 - 1) from the left end, k = x1 - x from the right end) is
    // strictly below both ends' parabolas somewhere only if column(x)^2 < h * k
    // (equate the two crossing points); otherwise it is never nearest.
    envelope.add(x0 - 1, 0);
    for (int x = x0; x < x1; ++x) {
      const std::int32_t value = std::int32_t{column[x]} * column[x];
      if (value < (x - x0 + 1) * (x1 - x)) envelope.add(x, value);
    }
    envelope.add(x1, 0);
  } else {
    // At most one end (outside not blocked): a column whose own distance reaches the
    // largest distance to that end is never strictly nearer than it.
    const std::int32_t bound = leftEnd || rightEnd ? x1 - x0 : kNoColumnSite;
    if (leftEnd) envelope.add(x0 - 1, 0);
    for (int x = x0; x < x1; ++x)
      if (column[x] < bound) envelope.add(x, std::int32_t{column[x]} * column[x]);
    if (rightEnd) envelope.add(x1, 0);
  }
  envelope.evaluate(x0, x1, squared, kNoObstacle);
}

void DistanceMap::buildAllRows() {
  const int width = grid_.width(), height = grid_.height();
  for (int y = 0; y < height; ++y) {
    const std::int16_t* column = columnDistance_.data() + static_cast<std::size_t>(y) * width;
    std::int32_t* squared = squared_.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width;) {
      if (column[x] == 0) {
        squared[x++] = 0;
        continue;
      }
      const int runStart = x;
      while (x < width && column[x] != 0) ++x;
      evaluateFreeRun(y, runStart, x);
    }
  }
  maxDistanceCache_ = -1.0;
}

double DistanceMap::distance(int x, int y) const {
  const std::int32_t squared = squaredCellDistance(x, y);
  if (squared == kNoObstacle) return std::numeric_limits<double>::infinity();
  return std::sqrt(static_cast<double>(squared)) * grid_.cellSize();
}

double DistanceMap::maxDistance() const {
  if (maxDistanceCache_ < 0.0) {
    const std::int32_t largest = squared_.empty() ? 0 : *std::max_element(squared_.begin(), squared_.end());
    maxDistanceCache_ = largest == kNoObstacle ? std::numeric_limits<double>::infinity()
                                               : std::sqrt(static_cast<double>(largest)) * grid_.cellSize();
  }
  return maxDistanceCache_;
}

}  // namespace sgrl
