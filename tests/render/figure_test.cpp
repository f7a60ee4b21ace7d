#include "render/figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/text.h"

namespace sgrl::tools {
namespace {

constexpr Color kRed{255, 0, 0, 255};
constexpr Color kBlue{0, 0, 255, 255};

TEST(Figure, PanelsSitInARowInsideTheMarginWithFrames) {
  std::vector<FigurePanel> panels = {{Image(20, 10, kRed), ""}, {Image(20, 10, kBlue), ""}};
  FigureStyle style;
  style.margin = 5;
  style.gap = 7;
  const Image figure = composeFigure(panels, PanelArrangement::Row, style);
  ASSERT_EQ(figure.width(), 5 + 20 + 7 + 20 + 5);
  ASSERT_EQ(figure.height(), 5 + 10 + 5);
  EXPECT_EQ(figure.pixel(5, 5), kRed);
  EXPECT_EQ(figure.pixel(24, 14), kRed);
  EXPECT_EQ(figure.pixel(32, 5), kBlue);
  EXPECT_EQ(figure.pixel(51, 14), kBlue);
  EXPECT_EQ(figure.pixel(4, 5), style.frame);
  EXPECT_EQ(figure.pixel(28, 8), style.background);  // middle of the gap
  EXPECT_EQ(figure.pixel(0, 0), style.background);
}

TEST(Figure, ColumnStacksPanelsAndCaptionsGoBelow) {
  std::vector<FigurePanel> panels = {{Image(30, 10, kRed), "(a)"}, {Image(30, 10, kBlue), "(b)"}};
  FigureStyle style;
  const Image figure = composeFigure(panels, PanelArrangement::Column, style);
  EXPECT_EQ(figure.width(), 2 * style.margin + 30);
  EXPECT_GT(figure.height(), 2 * style.margin + 20 + style.gap + 2 * textHeight("(a)", style.captionScale));
  EXPECT_EQ(figure.pixel(style.margin, style.margin), kRed);
  EXPECT_EQ(figure.pixel(style.margin + 29, figure.height() - style.margin - 1), style.background);
  // Some caption ink between the first panel and the second.
  bool ink = false;
  for (int py = style.margin + 11; py < style.margin + 10 + 30; ++py)
    for (int px = 0; px < figure.width(); ++px) ink = ink || figure.pixel(px, py) == style.text;
  EXPECT_TRUE(ink);
}

TEST(Figure, AutomaticScaleKeepsFiguresBetween800And1600Pixels) {
  const int sizes[][2] = {{12, 12},   {40, 30},   {100, 60},   {194, 194}, {256, 257},
                          {530, 481}, {512, 512}, {1165, 945}, {182, 50},  {3000, 200}};
  for (const auto& size : sizes)
    for (int panels = 1; panels <= 4; ++panels) {
      const PanelArrangement arrangement = chooseArrangement(size[0], size[1], panels);
      const double scale = autoPixelsPerCell(size[0], size[1], panels, arrangement);
      const bool row = arrangement == PanelArrangement::Row;
      const double width = (row ? panels : 1) * size[0] * scale;
      const double height = (row ? 1 : panels) * size[1] * scale;
      const double longSide = std::max(width, height);
      EXPECT_LE(longSide, 1600) << size[0] << "x" << size[1] << " panels " << panels;
      if (scale < kMaxAutoPixelsPerCell) {
        EXPECT_GE(longSide, 800) << size[0] << "x" << size[1] << " panels " << panels;
      }
      // Whole pixels per cell (crisp, equal cells) whenever one fits the range.
      const double cells = longSide / scale;
      const bool wholeFits = std::floor(scale) * cells >= 800 || std::ceil(scale) * cells <= 1600;
      if (scale >= 1.0 && wholeFits) {
        EXPECT_EQ(scale, std::floor(scale)) << size[0] << "x" << size[1] << " panels " << panels;
      }
    }
}

TEST(Figure, WideMapsStackAndTallMapsLineUp) {
  EXPECT_EQ(chooseArrangement(100, 100, 3), PanelArrangement::Row);
  EXPECT_EQ(chooseArrangement(100, 300, 3), PanelArrangement::Row);
  EXPECT_EQ(chooseArrangement(400, 100, 3), PanelArrangement::Column);
}

TEST(Text, InkStaysInsideTheMeasuredBox) {
  Image image(200, 60);
  const std::string text = "Figure 3 (a)";
  drawText(image, 10, 20, text, colors::kBlack, 2);
  const int w = textWidth(text, 2), h = textHeight(text, 2);
  int ink = 0;
  for (int py = 0; py < image.height(); ++py)
    for (int px = 0; px < image.width(); ++px)
      if (image.pixel(px, py) == colors::kBlack) {
        ++ink;
        EXPECT_TRUE(px >= 10 && px < 10 + w && py >= 20 && py < 20 + h) << px << "," << py;
      }
  EXPECT_GT(ink, 50);
}

}  // namespace
}  // namespace sgrl::tools
