#include "render/canvas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sgrl::tools {
namespace {

constexpr Color kRed{255, 0, 0, 255};

bool isWhite(Color c) { return c == colors::kWhite; }

// Distance from point p to segment ab, written independently of the canvas code.
double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * vx, p.y - a.y - t * vy);
}

TEST(Canvas, WorldYUpMapsToImageRowsDown) {
  Grid grid(4, 3, 0.5, {10.0, -2.0});
  Canvas canvas = Canvas::forGrid(grid, 10.0);
  EXPECT_EQ(canvas.image().width(), 40);
  EXPECT_EQ(canvas.image().height(), 30);
  // Bottom-left world corner -> bottom-left image corner; top-left -> (0, 0).
  EXPECT_EQ(canvas.toPixel({10.0, -2.0}), (Vec2{0.0, 30.0}));
  EXPECT_EQ(canvas.toPixel({10.0, -0.5}), (Vec2{0.0, 0.0}));
  EXPECT_EQ(canvas.toPixel({12.0, -0.5}), (Vec2{40.0, 0.0}));
  const Vec2 world{11.3, -1.1};
  const Vec2 back = canvas.toWorld(canvas.toPixel(world));
  EXPECT_NEAR(back.x, world.x, 1e-12);
  EXPECT_NEAR(back.y, world.y, 1e-12);
}

TEST(Canvas, DrawnCellLandsOnTheFlippedPixelRows) {
  Grid grid(5, 4);
  Canvas canvas = Canvas::forGrid(grid, 10.0);
  drawCell(canvas, grid, Cell{1, 0}, kRed);  // bottom row, second column
  const Image& image = canvas.image();
  for (int py = 0; py < image.height(); ++py)
    for (int px = 0; px < image.width(); ++px) {
      // Cell (1, 0) is the bottom row: image rows 30..39, columns 10..19.
      const bool inCell = px >= 10 && px < 20 && py >= 30 && py < 40;
      ASSERT_EQ(image.pixel(px, py), inCell ? kRed : colors::kWhite) << px << "," << py;
    }
}

TEST(Canvas, FillCellsPaintsEachPixelWithTheCellUnderIt) {
  Grid grid(7, 5, 2.0, {-3.0, 4.0});
  for (int x = 0; x < 7; ++x)
    for (int y = 0; y < 5; ++y) grid.setBlocked(x, y, (x * 3 + y * 5) % 4 == 0);
  const int pixelsPerCell = 6;
  Canvas canvas = Canvas::forGrid(grid, pixelsPerCell);
  canvas.fillCells(grid, [&](int x, int y) { return grid.blocked(x, y) ? colors::kBlack : kRed; });
  for (int py = 0; py < canvas.image().height(); ++py)
    for (int px = 0; px < canvas.image().width(); ++px) {
      const int x = px / pixelsPerCell;
      const int y = grid.height() - 1 - py / pixelsPerCell;
      ASSERT_EQ(canvas.image().pixel(px, py), grid.blocked(x, y) ? colors::kBlack : kRed) << px << "," << py;
    }
}

TEST(Canvas, FillCellsBelowOnePixelPerCellAveragesTheCellsOfEachPixel) {
  Grid grid(30, 20);
  for (int x = 0; x < 30; ++x)
    for (int y = 0; y < 20; ++y) grid.setBlocked(x, y, (x * 7 + y * 3) % 5 < 2);
  Canvas canvas = Canvas::forGrid(grid, 0.5);  // 2 x 2 cells per pixel
  ASSERT_EQ(canvas.image().width(), 15);
  ASSERT_EQ(canvas.image().height(), 10);
  canvas.fillCells(grid, [&](int x, int y) { return grid.blocked(x, y) ? colors::kBlack : colors::kWhite; });
  for (int py = 0; py < 10; ++py)
    for (int px = 0; px < 15; ++px) {
      // Pixel (px, py) covers cell columns 2px, 2px+1 and, flipped, rows 19-2py, 18-2py.
      int freeCells = 0;
      for (int dx = 0; dx < 2; ++dx)
        for (int dy = 0; dy < 2; ++dy) freeCells += grid.free(2 * px + dx, 19 - 2 * py - dy) ? 1 : 0;
      const long expected = std::lround(255.0 * freeCells / 4.0);
      ASSERT_EQ(canvas.image().pixel(px, py).r, expected) << px << "," << py;
    }
}

TEST(Canvas, FillCellsAtFractionalScaleReadsEveryCellOnce) {
  Grid grid(23, 17, 0.25, {1.0, 2.0});
  Canvas canvas = Canvas::forGrid(grid, 0.37);
  std::vector<int> reads(grid.cellCount(), 0);
  canvas.fillCells(grid, [&](int x, int y) {
    ++reads[grid.index(x, y)];
    return colors::kBlack;
  });
  for (int count : reads) ASSERT_EQ(count, 1);
}

TEST(Canvas, SegmentCoversItsEndpointsAndNothingBeyondItsWidth) {
  Canvas canvas({0.0, 0.0}, {5.0, 5.0}, 10.0);
  canvas.setStrokeWidth(2.0);
  const Vec2 a{1.0, 2.0}, b{4.0, 2.0};
  canvas.drawSegment(a, b, colors::kBlack);
  const Image& image = canvas.image();
  // The segment runs along image y = 30, from x = 10 to x = 40.
  EXPECT_EQ(image.pixel(10, 29), colors::kBlack);
  EXPECT_EQ(image.pixel(39, 30), colors::kBlack);
  EXPECT_EQ(image.pixel(25, 29), colors::kBlack);
  EXPECT_EQ(image.pixel(25, 30), colors::kBlack);
  EXPECT_FALSE(isWhite(image.pixel(40, 30)));  // just past b: partly covered by the round cap
  EXPECT_FALSE(isWhite(image.pixel(9, 29)));
  EXPECT_TRUE(isWhite(image.pixel(42, 30)));
  EXPECT_TRUE(isWhite(image.pixel(7, 30)));
  EXPECT_TRUE(isWhite(image.pixel(25, 27)));
  EXPECT_TRUE(isWhite(image.pixel(25, 32)));
}

TEST(Canvas, DiagonalSegmentMatchesTheGeometricDistanceEverywhere) {
  Canvas canvas({0.0, 0.0}, {6.0, 4.0}, 10.0);
  const double width = 3.0;
  canvas.setStrokeWidth(width);
  const Vec2 a{0.7, 0.3}, b{5.1, 3.6};
  canvas.drawSegment(a, b, colors::kBlack);
  const Vec2 pa = canvas.toPixel(a), pb = canvas.toPixel(b);
  int fullyCovered = 0;
  for (int py = 0; py < canvas.image().height(); ++py)
    for (int px = 0; px < canvas.image().width(); ++px) {
      const double d = pointSegmentDistance({px + 0.5, py + 0.5}, pa, pb);
      const Color c = canvas.image().pixel(px, py);
      if (d <= width / 2 - 0.5) {
        ASSERT_EQ(c, colors::kBlack) << px << "," << py;
        ++fullyCovered;
      } else if (d >= width / 2 + 0.5) {
        ASSERT_TRUE(isWhite(c)) << px << "," << py;
      }
    }
  EXPECT_GT(fullyCovered, 50);
}

TEST(Canvas, FilledCircleHasTheAreaOfTheDisc) {
  Canvas canvas({0.0, 0.0}, {10.0, 10.0}, 8.0);
  const Vec2 centre{4.6, 5.3};
  const double radius = 3.2;
  canvas.drawCircle(centre, radius, colors::kBlack, true);
  const Vec2 c = canvas.toPixel(centre);
  const double r = radius * 8.0;
  double coverage = 0.0;
  for (int py = 0; py < canvas.image().height(); ++py)
    for (int px = 0; px < canvas.image().width(); ++px) {
      const double d = std::hypot(px + 0.5 - c.x, py + 0.5 - c.y);
      const Color pixel = canvas.image().pixel(px, py);
      if (d < r - 1.0) {
        ASSERT_EQ(pixel, colors::kBlack);
      }
      if (d > r + 1.0) {
        ASSERT_TRUE(isWhite(pixel));
      }
      coverage += (255.0 - pixel.r) / 255.0;
    }
  EXPECT_NEAR(coverage, std::numbers::pi * r * r, 0.01 * std::numbers::pi * r * r);
}

TEST(Canvas, CircleOutlineLeavesTheInsideUntouched) {
  Canvas canvas({0.0, 0.0}, {10.0, 10.0}, 8.0);
  canvas.setStrokeWidth(2.0);
  canvas.drawCircle({5.0, 5.0}, 3.0, colors::kBlack, false);
  EXPECT_TRUE(isWhite(canvas.image().pixel(40, 40)));  // centre
  // The ring has radius 24 px around pixel corner (40, 40).
  EXPECT_EQ(canvas.image().pixel(63, 39), colors::kBlack);  // right
  EXPECT_EQ(canvas.image().pixel(39, 16), colors::kBlack);  // top
  EXPECT_TRUE(isWhite(canvas.image().pixel(66, 39)));       // beyond the ring
}

TEST(Canvas, FilledPolygonCoverageSumsToItsArea) {
  Canvas canvas({0.0, 0.0}, {10.0, 10.0}, 10.0);
  const Vec2 triangle[3] = {{1.0, 1.0}, {8.3, 2.2}, {3.1, 9.0}};
  canvas.drawPolygon(triangle, colors::kBlack, true);
  double coverage = 0.0;
  for (Color pixel : canvas.image().pixels()) coverage += (255.0 - pixel.r) / 255.0;
  // Shoelace area in world units^2, times 100 px^2 per unit^2.
  const double area = 0.5 * std::abs((8.3 - 1.0) * (9.0 - 1.0) - (3.1 - 1.0) * (2.2 - 1.0)) * 100.0;
  EXPECT_NEAR(coverage, area, 0.01 * area);
}

TEST(Canvas, HalfTransparentColourBlendsHalfway) {
  Canvas canvas({0.0, 0.0}, {1.0, 1.0}, 4.0);
  const Vec2 square[4] = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  canvas.drawPolygon(square, colors::kBlack.withAlpha(128), true);
  const Color c = canvas.image().pixel(2, 2);
  EXPECT_NEAR(c.r, 127, 1);
  EXPECT_EQ(c.a, 255);
}

TEST(Canvas, DegenerateAndNonFiniteInputDrawsSafely) {
  Canvas canvas({0.0, 0.0}, {2.0, 2.0}, 10.0);
  canvas.drawSegment({1.0, 1.0}, {1.0, 1.0}, colors::kBlack);  // a dot
  EXPECT_FALSE(isWhite(canvas.image().pixel(10, 10)));
  Canvas untouched({0.0, 0.0}, {2.0, 2.0}, 10.0);
  untouched.drawSegment({NAN, 0.0}, {1.0, 1.0}, colors::kBlack);
  untouched.drawCircle({1.0, 1.0}, -1.0, colors::kBlack, true);
  untouched.drawCircle({1.0, 1.0}, INFINITY, colors::kBlack, true);
  untouched.drawPolygon({}, colors::kBlack, true);
  untouched.drawSegment({-1e300, -1e300}, {-1e299, -1e300}, colors::kBlack);
  for (Color pixel : untouched.image().pixels()) ASSERT_TRUE(isWhite(pixel));
  // A huge segment across the canvas is clipped, not rasterised over its full length.
  untouched.drawSegment({-1e12, 1.0}, {1e12, 1.0}, colors::kBlack);
  EXPECT_FALSE(isWhite(untouched.image().pixel(0, 10)));
  EXPECT_FALSE(isWhite(untouched.image().pixel(19, 9)));
}

}  // namespace
}  // namespace sgrl::tools
