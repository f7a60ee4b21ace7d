#pragma once
// --clearance centres|faces: where the alert threshold is measured to (sgrl/alert_areas.h),
// for every command that builds alert areas from a map file.
#include <optional>
#include <string>

#include "sgrl/alert_areas.h"

namespace sgrl::cli {

inline constexpr const char* kClearanceHelp =
    "Alert clearance measured from a cell's centre to the nearest wall cell's centre (centres, the paper's rule) or "
    "to its square (faces: the plan keeps radius + safety from every wall face; use it when cells are large against "
    "the robot)";

/// "centres" or "faces"; nullopt otherwise.
inline std::optional<ClearanceRule> parseClearanceRule(const std::string& text) {
  if (text == "centres") return ClearanceRule::CellCentres;
  if (text == "faces") return ClearanceRule::CellFaces;
  return std::nullopt;
}

/// The one-line error for a bad --clearance value.
inline std::string badClearanceMessage(const std::string& text) {
  return "--clearance '" + text + "' is not valid; expected centres (the paper's rule) or faces";
}

}  // namespace sgrl::cli
