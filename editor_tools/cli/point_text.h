#pragma once
// World points on the command line: "X,Y" (e.g. --from 3.5,3.5).
#include <cmath>
#include <optional>
#include <string>

#include "import/import_text.h"
#include "sgrl/grid.h"

namespace sgrl::cli {

/// "X,Y" as a finite world point, or nullopt.
inline std::optional<Vec2> parsePoint(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::optional<double> x = tools::detail::parseReal(text.substr(0, comma));
  const std::optional<double> y = tools::detail::parseReal(text.substr(comma + 1));
  if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) return std::nullopt;
  return Vec2{*x, *y};
}

/// A world point as "X,Y" (up to 12 significant digits: 3.5,3.5 reads back as typed).
inline std::string pointText(Vec2 p) {
  return tools::detail::formatNumber(p.x) + "," + tools::detail::formatNumber(p.y);
}

}  // namespace sgrl::cli
