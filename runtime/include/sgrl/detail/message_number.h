#pragma once
// detail::messageNumber: how the runtime's error messages print a number. Not API:
// internal to the runtime (the editor tools have their own formatNumber for reports).

#include <cstdio>
#include <string>

namespace sgrl::detail {

/// value with `digits` significant digits (printf %.*g): 12 reads back as a host typed
/// it (0.3, not 0.29999999999999999); 17 is exact, for values read from a damaged file.
inline std::string messageNumber(double value, int digits = 12) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace sgrl::detail
