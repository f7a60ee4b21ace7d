#include "render/layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sgrl::tools {
namespace {

constexpr int kPixelsPerCell = 8;

// Colour of the pixel at the centre of cell (x, y), with the row flip done here.
Color cellPixel(const Canvas& canvas, const Grid& grid, int x, int y) {
  return canvas.image().pixel(x * kPixelsPerCell + kPixelsPerCell / 2,
                              (grid.height() - 1 - y) * kPixelsPerCell + kPixelsPerCell / 2);
}

Grid roomWithPillar() {
  Grid grid(9, 7);
  for (int x = 0; x < 9; ++x) {
    grid.setBlocked(x, 0);
    grid.setBlocked(x, 6);
  }
  grid.setBlocked(4, 3);
  grid.setBlocked(5, 3);
  return grid;
}

// Brute-force Euclidean distance from each cell centre to the nearest blocked
// cell centre, in world units (outside the map is blocked).
std::vector<double> bruteForceDistances(const Grid& grid) {
  std::vector<double> distances(grid.cellCount());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (int by = -1; by <= grid.height(); ++by)
        for (int bx = -1; bx <= grid.width(); ++bx)
          if (grid.blocked(bx, by)) best = std::min(best, std::hypot(bx - x, by - y) * grid.cellSize());
      distances[grid.index(x, y)] = best;
    }
  return distances;
}

TEST(Layers, GridLayerIsBlackOnBlockedAndWhiteOnFree) {
  const Grid grid = roomWithPillar();
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell, Color{1, 2, 3, 255});
  drawGridLayer(canvas, grid);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      EXPECT_EQ(cellPixel(canvas, grid, x, y), grid.blocked(x, y) ? palette::kBlocked : palette::kFree)
          << x << "," << y;
  // Row y = 3 holds the pillar: it must appear in image row band 3 (from the top: 6 - 3 = 3).
  EXPECT_EQ(canvas.image().pixel(4 * kPixelsPerCell + 1, 3 * kPixelsPerCell + 1), palette::kBlocked);
}

TEST(Layers, DistanceBrightnessGrowsWithDistanceAndPeaksWhite) {
  const Grid grid = roomWithPillar();
  const std::vector<double> distances = bruteForceDistances(grid);
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell);
  drawDistanceLayer(canvas, grid, distances);
  double maxDistance = 0.0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.free(x, y)) maxDistance = std::max(maxDistance, distances[grid.index(x, y)]);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const Color c = cellPixel(canvas, grid, x, y);
      if (grid.blocked(x, y)) {
        EXPECT_EQ(c, palette::kBlocked);
        continue;
      }
      EXPECT_EQ(c.r, c.g);
      EXPECT_EQ(c.g, c.b);
      EXPECT_GT(c.r, 0) << "free cells must stay distinguishable from obstacles";
      if (distances[grid.index(x, y)] == maxDistance) {
        EXPECT_EQ(c.r, 255);
      }
      // Brightness is monotonic: compare against every other free cell.
      for (int y2 = 0; y2 < grid.height(); ++y2)
        for (int x2 = 0; x2 < grid.width(); ++x2)
          if (grid.free(x2, y2) && distances[grid.index(x2, y2)] > distances[grid.index(x, y)]) {
            EXPECT_LE(c.r, cellPixel(canvas, grid, x2, y2).r);
          }
    }
}

TEST(Layers, DistanceLayerIgnoresTooShortInput) {
  const Grid grid = roomWithPillar();
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell);
  const std::vector<double> tooShort(5, 1.0);
  drawDistanceLayer(canvas, grid, tooShort);
  for (Color pixel : canvas.image().pixels()) ASSERT_EQ(pixel, colors::kWhite);
}

TEST(Layers, AlertLayerColoursAlertCellsYellowAndObstaclesBlack) {
  const Grid obstacles = roomWithPillar();
  Grid planning = obstacles;
  planning.setBlocked(3, 3);
  planning.setBlocked(6, 3);
  planning.setBlocked(2, 1);
  Canvas canvas = Canvas::forGrid(obstacles, kPixelsPerCell);
  drawAlertLayer(canvas, obstacles, planning);
  for (int y = 0; y < obstacles.height(); ++y)
    for (int x = 0; x < obstacles.width(); ++x) {
      const Color expected = obstacles.blocked(x, y)  ? palette::kBlocked
                             : planning.blocked(x, y) ? palette::kAlert
                                                      : palette::kFree;
      EXPECT_EQ(cellPixel(canvas, obstacles, x, y), expected) << x << "," << y;
    }
}

TEST(Layers, SubgoalsFillTheirCellsAndEdgesJoinTheirCentres) {
  const Grid grid(10, 10);
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell);
  const Cell subgoals[2] = {{1, 1}, {8, 6}};
  drawSubgoalLayer(canvas, grid, subgoals);
  EXPECT_EQ(cellPixel(canvas, grid, 1, 1), palette::kSubgoal);
  EXPECT_EQ(cellPixel(canvas, grid, 8, 6), palette::kSubgoal);
  EXPECT_EQ(cellPixel(canvas, grid, 1, 8), colors::kWhite);  // the unflipped row is untouched

  const CellEdge edges[1] = {{{1, 5}, {7, 5}}};
  drawEdgeLayer(canvas, grid, edges);
  // Horizontal edge along the centre of row 5 (image y = (9 - 5) * 8 + 4 = 36).
  const Image& image = canvas.image();
  EXPECT_EQ(image.pixel(4 * kPixelsPerCell, 36), palette::kEdge);
  EXPECT_EQ(image.pixel(4 * kPixelsPerCell, 35), palette::kEdge);
  EXPECT_EQ(image.pixel(4 * kPixelsPerCell, 40), colors::kWhite);
  EXPECT_EQ(image.pixel(9 * kPixelsPerCell + 4, 36), colors::kWhite);  // past the end cell
}

TEST(Layers, TrajectoryHasAStartMarkerAndAFinishLine) {
  const Grid grid(20, 20);
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell);
  const Vec2 points[3] = {{2.5, 2.5}, {10.5, 2.5}, {10.5, 15.5}};
  drawTrajectoryLayer(canvas, points);
  const Image& image = canvas.image();
  const Vec2 start = canvas.toPixel(points[0]);
  EXPECT_EQ(image.pixel(static_cast<int>(start.x), static_cast<int>(start.y)), palette::kStart);
  // Middle of the first leg is black.
  const Vec2 middle = canvas.toPixel({6.5, 2.5});
  EXPECT_EQ(image.pixel(static_cast<int>(middle.x), static_cast<int>(middle.y)), palette::kTrajectory);
  // The last leg heads up (+y), so the finish line runs along x through the end.
  const Vec2 end = canvas.toPixel(points[2]);
  EXPECT_EQ(image.pixel(static_cast<int>(end.x) + 4, static_cast<int>(end.y)), palette::kFinish);
  EXPECT_EQ(image.pixel(static_cast<int>(end.x) - 5, static_cast<int>(end.y)), palette::kFinish);
}

TEST(Layers, PathIsABluePolyline) {
  const Grid grid(10, 10);
  Canvas canvas = Canvas::forGrid(grid, kPixelsPerCell);
  const Vec2 points[2] = {{0.5, 9.5}, {9.5, 0.5}};
  drawPathLayer(canvas, points);
  // The anti-diagonal of the image: pixel (k, k) centres lie on the line.
  for (int k = 8; k < 72; k += 7) EXPECT_EQ(canvas.image().pixel(k, k), palette::kPath) << k;
  EXPECT_EQ(canvas.image().pixel(70, 10), colors::kWhite);
}

}  // namespace
}  // namespace sgrl::tools
