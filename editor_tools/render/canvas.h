#pragma once
// Canvas: an Image that shows a rectangle of the world, with the DebugDraw
// primitives implemented as anti-aliased coverage rendering.
//
// Mapping: world x grows to the right, world y UP; image rows run DOWN. The world
// point (worldMin.x, worldMax.y) is the image's top-left corner (pixel coordinates
// (0, 0)), and pixel (i, j) covers the continuous square [i, i+1) x [j, j+1).

#include <functional>
#include <span>

#include "render/image.h"
#include "sgrl/debug_draw.h"
#include "sgrl/grid.h"

namespace sgrl::tools {

class Canvas final : public DebugDraw {
 public:
  /// Shows world rectangle [worldMin, worldMax] at pixelsPerUnit (> 0) pixels per
  /// world unit; the image is ceil(extent * pixelsPerUnit) pixels each way.
  Canvas(Vec2 worldMin, Vec2 worldMax, double pixelsPerUnit, Color background = colors::kWhite);
  /// Shows exactly the area of `grid` at pixelsPerCell (> 0) pixels per cell.
  static Canvas forGrid(const Grid& grid, double pixelsPerCell, Color background = colors::kWhite);

  Image& image() { return image_; }
  const Image& image() const { return image_; }
  double pixelsPerUnit() const { return pixelsPerUnit_; }

  /// Continuous pixel coordinates of a world point (y flipped).
  Vec2 toPixel(Vec2 world) const;
  /// World point at continuous pixel coordinates (inverse of toPixel).
  Vec2 toWorld(Vec2 pixel) const;

  /// Width in pixels (> 0) of segments and outlines drawn from now on.
  void setStrokeWidth(double pixels);
  double strokeWidth() const { return strokeWidth_; }

  // DebugDraw, in world coordinates. Non-finite coordinates draw nothing.
  void drawSegment(Vec2 a, Vec2 b, Color color) override;
  void drawCircle(Vec2 centre, double radius, Color color, bool filled) override;
  void drawPolygon(Span<const Vec2> vertices, Color color, bool filled) override;

  /// Raster fast path for whole-map layers. At one pixel per cell or more, every
  /// pixel whose centre lies in an in-bounds cell (x, y) of `grid` is blended with
  /// colorOf(x, y); below that, each pixel gets the mean colour of the cells whose
  /// centres it contains. A transparent colour leaves the pixel as it is.
  void fillCells(const Grid& grid, const std::function<Color(int x, int y)>& colorOf);

 private:
  /// Blends `color` into the pixels of the pixel-space box [lo, hi] with the
  /// coverage returned by coverageAt(pixel centre).
  void fillCellsAveraged(const Grid& grid, const std::function<Color(int x, int y)>& colorOf);
  void rasterize(Vec2 lo, Vec2 hi, Color color, const std::function<double(Vec2)>& coverageAt);

  Image image_;
  Vec2 worldMin_;
  Vec2 worldMax_;
  double pixelsPerUnit_;
  double strokeWidth_ = 1.5;
};

}  // namespace sgrl::tools
