#pragma once
// A figure: several map panels side by side (or stacked), each framed and
// captioned, like the paper's Figure 3 a-c.

#include <span>
#include <string>

#include "render/image.h"

namespace sgrl::tools {

struct FigurePanel {
  Image image;
  std::string caption;  ///< drawn under the panel; empty = none
};

enum class PanelArrangement { Row, Column };

struct FigureStyle {
  int margin = 12;       ///< pixels around the figure
  int gap = 16;          ///< pixels between panels
  int captionScale = 2;  ///< font pixel size
  Color background = colors::kWhite;
  Color frame{110, 110, 110, 255};  ///< 1 px line around each panel (the map border)
  Color text{30, 30, 30, 255};
};

/// The figure's long side the automatic scale aims at, and the range it keeps to
/// (unless the map is so small that kMaxAutoPixelsPerCell caps it), in pixels.
inline constexpr int kTargetFigurePixels = 1400;
inline constexpr int kMinFigurePixels = 800;
inline constexpr int kMaxFigurePixels = 1600;
/// Largest automatic scale, so tiny maps do not turn into huge blocks.
inline constexpr double kMaxAutoPixelsPerCell = 32.0;

/// Row or column, whichever gives a figure closer to a 4:3 landscape page.
PanelArrangement chooseArrangement(int mapWidth, int mapHeight, int panelCount);

/// Pixels per cell so that `panelCount` panels of a mapWidth x mapHeight map fill
/// about kTargetFigurePixels on the figure's long side: a whole number when one
/// keeps the figure in range (crisp, equal cells), else fractional.
double autoPixelsPerCell(int mapWidth, int mapHeight, int panelCount, PanelArrangement arrangement);

/// Lays the panels out with frames and captions. Panels may differ in size.
Image composeFigure(std::span<const FigurePanel> panels, PanelArrangement arrangement, const FigureStyle& style = {});

}  // namespace sgrl::tools
