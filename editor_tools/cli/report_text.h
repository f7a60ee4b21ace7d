#pragma once
// Small text formats shared by the subcommands' reports.
#include <cstdint>
#include <cstdio>
#include <string>

namespace sgrl::cli {

/// A CRC-32 or other 32-bit value as 0x followed by 8 lower-case hex digits.
inline std::string hex32(std::uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

}  // namespace sgrl::cli
