#pragma once
// Lower envelope of parabolas p_i(x) = (x - position_i)^2 + value_i, the row step of
// the separable Euclidean distance transform (Felzenszwalb-Huttenlocher), in exact
// integer arithmetic: value_i is the squared distance from (position_i, row) to the
// nearest blocked cell in column position_i, so the envelope at x is the exact squared
// distance from (x, row) to the nearest blocked cell.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sgrl::distance_detail {

/// Column distance of a column with no blocked cell at all (no parabola).
/// Column distances are stored as int16 (they are at most DistanceMap::kMaxSide + 1).
using ColumnDistance = std::int16_t;
constexpr std::int32_t kNoColumnSite = 32767;

class ParabolaEnvelope {
 public:
  /// positions/values: caller-owned storage for at least as many parabolas as added.
  ParabolaEnvelope(std::int32_t* positions, std::int32_t* values) : positions_(positions), values_(values) {}

  /// Adds a parabola; positions must be strictly increasing across calls.
  void add(std::int32_t position, std::int32_t value) {
    while (count_ >= 2 && middleHidden(count_ - 2, count_ - 1, position, value)) --count_;
    positions_[count_] = position;
    values_[count_] = value;
    ++count_;
  }
  /// Adds the parabola of column position if that column has a blocked cell.
  void addColumn(std::int32_t position, std::int32_t columnDistance) {
    if (columnDistance < kNoColumnSite) add(position, columnDistance * columnDistance);
  }
  bool empty() const { return count_ == 0; }

  /// out[x] = envelope at x for x in [x0, x1); noSite if there is no parabola.
  void evaluate(int x0, int x1, std::int32_t* out, std::int32_t noSite) const {
    if (count_ == 0) {
      for (int x = x0; x < x1; ++x) out[x] = noSite;
      return;
    }
    // Parabola k is lowest from the first integer at or right of its intersection
    // with parabola k - 1 (intersections increase with k once hidden ones are gone).
    int x = x0;
    for (int k = 0; k < count_ && x < x1; ++k) {
      int end = x1;
      if (k + 1 < count_) end = std::clamp(firstIntegerAtOrRightOfIntersection(k, k + 1), x, x1);
      const std::int32_t position = positions_[k], value = values_[k];
      for (; x < end; ++x) out[x] = (x - position) * (x - position) + value;
    }
  }

 private:
  // ceil of the abscissa where parabolas a < b are equal. The quotient of two exact
  // integers is correctly rounded, so it is exact when integral and otherwise at least
  // 1/denominator away from an integer, far above rounding error, for all abscissas
  // within +-2^20 of the row; beyond that the result is clamped by the caller.
  int firstIntegerAtOrRightOfIntersection(int a, int b) const {
    const std::int64_t pa = positions_[a], pb = positions_[b];
    const std::int64_t numerator = values_[b] - values_[a] + (pb - pa) * (pb + pa);
    const double crossing = static_cast<double>(numerator) / static_cast<double>(2 * (pb - pa));
    return static_cast<int>(std::clamp(std::ceil(crossing), -1e9, 1e9));
  }
  std::int64_t at(int k, int x) const {
    const std::int64_t dx = x - positions_[k];
    return dx * dx + values_[k];
  }
  // Parabola b (between a and the new one c) is never strictly lowest iff the a/b
  // intersection lies at or right of the b/c intersection (cross-multiplied, exact).
  bool middleHidden(int a, int b, std::int64_t c, std::int64_t fc) const {
    const std::int64_t pa = positions_[a], pb = positions_[b];
    const std::int64_t fa = values_[a], fb = values_[b];
    const std::int64_t left = (fb - fa + (pb - pa) * (pb + pa)) * (c - pb);
    const std::int64_t right = (fc - fb + (c - pb) * (c + pb)) * (pb - pa);
    return left >= right;
  }

  std::int32_t* positions_;
  std::int32_t* values_;
  int count_ = 0;
};

}  // namespace sgrl::distance_detail
