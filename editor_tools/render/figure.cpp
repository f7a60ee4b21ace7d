#include "render/figure.h"

#include <algorithm>
#include <cmath>

#include "render/text.h"

namespace sgrl::tools {
namespace {

int captionHeight(const FigurePanel& panel, const FigureStyle& style) {
  if (panel.caption.empty()) return 0;
  return textHeight(panel.caption, style.captionScale) + 2 * style.captionScale + 4;
}

void drawFrame(Image& image, int x, int y, int width, int height, Color color) {
  image.fillRect(x - 1, y - 1, x + width + 1, y, color);
  image.fillRect(x - 1, y + height, x + width + 1, y + height + 1, color);
  image.fillRect(x - 1, y, x, y + height, color);
  image.fillRect(x + width, y, x + width + 1, y + height, color);
}

}  // namespace

PanelArrangement chooseArrangement(int mapWidth, int mapHeight, int panelCount) {
  const double w = std::max(1, mapWidth);
  const double h = std::max(1, mapHeight);
  const double n = std::max(1, panelCount);
  const double ideal = std::log(4.0 / 3.0);
  const double rowError = std::abs(std::log(n * w / h) - ideal);
  const double columnError = std::abs(std::log(w / (n * h)) - ideal);
  return columnError < rowError ? PanelArrangement::Column : PanelArrangement::Row;
}

double autoPixelsPerCell(int mapWidth, int mapHeight, int panelCount, PanelArrangement arrangement) {
  const int n = std::max(1, panelCount);
  const int w = std::max(1, mapWidth);
  const int h = std::max(1, mapHeight);
  const int longSideCells = arrangement == PanelArrangement::Row ? std::max(n * w, h) : std::max(w, n * h);
  const double scale = static_cast<double>(kTargetFigurePixels) / longSideCells;
  if (scale >= kMaxAutoPixelsPerCell) return kMaxAutoPixelsPerCell;
  // Prefer whole pixels per cell (every cell the same size) while the figure
  // stays within [kMinFigurePixels, kMaxFigurePixels].
  for (double whole : {std::floor(scale), std::ceil(scale)})
    if (whole >= 1.0 && whole * longSideCells >= kMinFigurePixels && whole * longSideCells <= kMaxFigurePixels)
      return whole;
  return scale;
}

Image composeFigure(std::span<const FigurePanel> panels, PanelArrangement arrangement, const FigureStyle& style) {
  const bool row = arrangement == PanelArrangement::Row;
  // Each slot is the panel plus its caption; slots line up along the arrangement.
  int along = 0;
  int across = 0;
  for (const FigurePanel& panel : panels) {
    const int slotWidth =
        std::max(panel.image.width(), panel.caption.empty() ? 0 : textWidth(panel.caption, style.captionScale));
    const int slotHeight = panel.image.height() + captionHeight(panel, style);
    along += row ? slotWidth : slotHeight;
    across = std::max(across, row ? slotHeight : slotWidth);
  }
  if (!panels.empty()) along += style.gap * static_cast<int>(panels.size() - 1);
  const int width = 2 * style.margin + (row ? along : across);
  const int height = 2 * style.margin + (row ? across : along);
  Image figure(width, height, style.background);

  int cursor = style.margin;
  for (const FigurePanel& panel : panels) {
    const int slotWidth =
        std::max(panel.image.width(), panel.caption.empty() ? 0 : textWidth(panel.caption, style.captionScale));
    const int x =
        row ? cursor + (slotWidth - panel.image.width()) / 2 : style.margin + (across - panel.image.width()) / 2;
    const int y = row ? style.margin : cursor;
    figure.blit(panel.image, x, y);
    drawFrame(figure, x, y, panel.image.width(), panel.image.height(), style.frame);
    if (!panel.caption.empty()) {
      const int textX = x + (panel.image.width() - textWidth(panel.caption, style.captionScale)) / 2;
      drawText(figure, textX, y + panel.image.height() + 2 * style.captionScale + 2, panel.caption, style.text,
               style.captionScale);
    }
    cursor += (row ? slotWidth : panel.image.height() + captionHeight(panel, style)) + style.gap;
  }
  return figure;
}

}  // namespace sgrl::tools
