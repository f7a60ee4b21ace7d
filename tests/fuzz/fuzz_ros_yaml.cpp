// Fuzzes the flat YAML subset parser (parseFlatYaml), the ROS map_server header reader
// on top of it (parseRosMapYaml), and applies an accepted header to a small fixed image
// with rosImageToGrid. Contract: a result or an error naming the source; parsed keys
// are plain words on lines of the text; an accepted header obeys the documented
// ranges, and the grid follows the documented pixel rule for black and white pixels.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "import/flat_yaml.h"
#include "import/ros_import.h"

namespace {

void checkFlatYaml(std::string_view text) {
  using namespace sgrl::fuzz;
  const std::string source = "fuzz-input.yaml";
  const auto result = sgrl::tools::detail::parseFlatYaml(text, source);
  checkOkOrNamedError(result, source);
  if (!result.ok()) return;
  std::size_t lineCount = 1;
  for (char c : text) lineCount += c == '\n' ? 1 : 0;
  for (const auto& [key, value] : *result) {
    check(!key.empty() && key.find_first_of(" \t'\"[]{}") == std::string::npos, "key is not a plain word");
    check(value.line >= 1 && static_cast<std::size_t>(value.line) <= lineCount, "value line lies outside the text");
    if (value.isList) {
      check(value.scalar.empty(), "a list also holds a scalar");
      for (const auto& item : value.items)
        check(!item.empty() && item.find_first_of("[]{}") == std::string::npos, "list item is empty or holds brackets");
    } else {
      check(value.items.empty(), "a scalar also holds list items");
    }
  }
}

/// Grey+alpha pixels, left to right: black, dark, light, white; the light one transparent.
sgrl::tools::DecodedImage sampleImage() {
  sgrl::tools::DecodedImage image;
  image.width = 4;
  image.height = 1;
  image.channels = 2;
  image.pixels = {0, 255, 100, 255, 200, 0, 255, 255};
  return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgrl::fuzz;
  using sgrl::tools::RosMapMode;
  checkFlatYaml(asText(data, size));
  // A folder that does not exist, so the resolved image path can never reach a real file.
  const std::string source = "/nonexistent-sgrl-fuzz/fuzz-input.yaml";
  const auto result = sgrl::tools::parseRosMapYaml(asText(data, size), source);
  checkOkOrNamedError(result, source);
  if (!result.ok()) return 0;
  const auto& info = *result;
  check(!info.imagePath.empty(), "accepted header has no image path");
  check(info.resolution > 0.0 && info.resolution <= 1e9, "resolution lies outside (0, 1e9]");
  check(std::isfinite(info.originX) && std::isfinite(info.originY), "origin is not finite");
  check(std::abs(info.originYaw) <= 1e-12, "a rotated origin was accepted");
  check(info.freeThresh >= 0.0 && info.occupiedThresh <= 1.0 && info.freeThresh <= info.occupiedThresh,
        "thresholds are out of order or outside [0, 1]");

  const auto image = sampleImage();
  const sgrl::Grid grid = sgrl::tools::rosImageToGrid(image, info);
  checkGrid(grid);
  check(grid.width() == 4 && grid.height() == 1, "grid size differs from the image size");
  check(grid.cellSize() == info.resolution, "cell size differs from the resolution");
  check(grid.origin().x == info.originX && grid.origin().y == info.originY, "grid origin differs from the header");
  if (info.mode != RosMapMode::Raw) {
    // Occupancy of the darkest pixel is 1 (0 with negate), of the brightest 0 (1 with negate):
    // the occupancy-1 pixel is never free; the occupancy-0 pixel is free iff free_thresh > 0.
    const int full = info.negate ? 3 : 0, empty = info.negate ? 0 : 3;
    check(grid.blocked(full, 0), "a pixel of occupancy 1 was imported as free");
    check(grid.blocked(empty, 0) == !(info.freeThresh > 0.0), "a pixel of occupancy 0 breaks the free_thresh rule");
    if (info.mode == RosMapMode::Scale)
      check(grid.blocked(2, 0), "a transparent pixel in scale mode was imported as free");
  } else {
    // Raw: the value 255 (above 100 %) is unknown, hence blocked; the value 0 is free iff free_thresh > 0.
    const int value255 = info.negate ? 0 : 3, value0 = info.negate ? 3 : 0;
    check(grid.blocked(value255, 0), "a raw value above 100 was imported as free");
    check(grid.blocked(value0, 0) == !(info.freeThresh > 0.0), "a raw value of 0 breaks the free_thresh rule");
  }
  return 0;
}
