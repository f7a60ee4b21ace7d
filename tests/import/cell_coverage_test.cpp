// Cell coverage by polygon clipping (import/cell_coverage.h) against exact areas computed
// here: rectangle overlaps, and triangle areas from the cross product.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "import/cell_coverage.h"

namespace {

using sgrl::tools::detail::CellWindow;
using sgrl::tools::detail::forEachCoveredCell;
using sgrl::tools::detail::PlanePoint;

std::map<std::pair<std::int64_t, std::int64_t>, double> coverage(const std::vector<PlanePoint>& polygon,
                                                                 const CellWindow& window) {
  std::map<std::pair<std::int64_t, std::int64_t>, double> cells;
  forEachCoveredCell(polygon, window, [&](std::int64_t column, std::int64_t row, double area) {
    EXPECT_TRUE(cells.emplace(std::make_pair(column, row), area).second) << "cell visited twice";
  });
  return cells;
}

TEST(CellCoverage, RectanglesMatchTheOverlapFormula) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coordinate(-3.0, 9.0);
  const CellWindow window{-2, -2, 8, 8};
  for (int trial = 0; trial < 300; ++trial) {
    double x0 = coordinate(rng), x1 = coordinate(rng), y0 = coordinate(rng), y1 = coordinate(rng);
    if (trial % 3 == 0) x0 = std::round(x0), x1 = std::round(x1);  // sides on cell borders
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const std::vector<PlanePoint> rect =
        trial % 2 ? std::vector<PlanePoint>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}   // counter-clockwise
                  : std::vector<PlanePoint>{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};  // clockwise
    const auto cells = coverage(rect, window);
    for (std::int64_t row = window.y0; row < window.y1; ++row)
      for (std::int64_t column = window.x0; column < window.x1; ++column) {
        const double exact = std::max(0.0, std::min(x1, column + 1.0) - std::max(x0, double(column))) *
                             std::max(0.0, std::min(y1, row + 1.0) - std::max(y0, double(row)));
        const auto it = cells.find({column, row});
        const double got = it == cells.end() ? 0.0 : it->second;
        EXPECT_NEAR(got, exact, 1e-12) << "trial " << trial << " cell " << column << ", " << row;
        if (exact == 0.0) {
          EXPECT_LE(got, 1e-12) << "a side on a border must not cover the next cell";
        }
      }
  }
}

TEST(CellCoverage, TrianglesAndAConcavePolygonSumToTheirArea) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(0.0, 12.0);
  const CellWindow window{0, 0, 12, 12};
  for (int trial = 0; trial < 200; ++trial) {
    const PlanePoint a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)},
        c{coordinate(rng), coordinate(rng)};
    const double exact = std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2.0;
    double sum = 0.0;
    for (const auto& [cell, area] : coverage({a, b, c}, window)) {
      EXPECT_GT(area, 0.0);
      EXPECT_LE(area, 1.0);
      sum += area;
    }
    EXPECT_NEAR(sum, exact, 1e-9) << "trial " << trial;
  }
  // An L of three unit cells drawn with a notch: the notch cell (1, 1) stays uncovered.
  const auto l = coverage({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, window);
  EXPECT_EQ(l.size(), 3u);
  EXPECT_EQ(l.count({1, 1}), 0u);
  for (const auto& [cell, area] : l) EXPECT_NEAR(area, 1.0, 1e-15);
}

TEST(CellCoverage, PartsOutsideTheWindowAreIgnored) {
  const auto cells = coverage({{-1e12, -1e12}, {1e12, -1e12}, {1e12, 1e12}, {-1e12, 1e12}}, {0, 0, 3, 2});
  EXPECT_EQ(cells.size(), 6u);
  for (const auto& [cell, area] : cells) EXPECT_NEAR(area, 1.0, 1e-9);
}

}  // namespace
