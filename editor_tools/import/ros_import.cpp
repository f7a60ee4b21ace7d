#include "import/ros_import.h"

#include <cmath>

#include "import/flat_yaml.h"
#include "import/import_text.h"

namespace sgrl::tools {

namespace {

using detail::FlatYaml;
using detail::importError;

std::string fieldWhere(const detail::FlatYamlValue& value, const std::string& key) {
  return "line " + std::to_string(value.line) + ", field '" + key + "'";
}

Result<double> realField(const FlatYaml& yaml, const std::string& source, const std::string& key, double low,
                         double high, bool lowInclusive) {
  const auto it = yaml.find(key);
  if (it == yaml.end()) return importError(source, "field '" + key + "'", "missing; add '" + key + ": <number>'");
  const auto value = it->second.isList ? std::nullopt : detail::parseReal(it->second.scalar);
  if (!value || *value > high || (lowInclusive ? *value < low : *value <= low))
    return importError(source, fieldWhere(it->second, key),
                       detail::quoted(it->second.isList ? "[...]" : it->second.scalar) +
                           " is not valid; expected a number in " + (lowInclusive ? "[" : "(") + std::to_string(low) +
                           ", " + std::to_string(high) + "]");
  return *value;
}

}  // namespace

Result<RosMapInfo> parseRosMapYaml(std::string_view text, const std::string& yamlPath) {
  auto parsed = detail::parseFlatYaml(text, yamlPath);
  if (!parsed) return parsed.error();
  const FlatYaml& yaml = *parsed;
  RosMapInfo info;

  const auto image = yaml.find("image");
  if (image == yaml.end())
    return importError(yamlPath, "field 'image'", "missing; add 'image: <file next to the yaml>'");
  if (image->second.isList || image->second.scalar.empty())
    return importError(yamlPath, fieldWhere(image->second, "image"), "expected a file name");
  info.imagePath = detail::resolveRelative(detail::parentFolder(yamlPath), image->second.scalar);

  auto resolution = realField(yaml, yamlPath, "resolution", 0.0, 1e9, false);
  if (!resolution) return resolution.error();
  info.resolution = *resolution;

  const auto origin = yaml.find("origin");
  if (origin == yaml.end()) return importError(yamlPath, "field 'origin'", "missing; add 'origin: [x, y, yaw]'");
  if (!origin->second.isList || origin->second.items.size() != 3)
    return importError(yamlPath, fieldWhere(origin->second, "origin"), "expected a list of three numbers [x, y, yaw]");
  double originValues[3];
  for (int i = 0; i < 3; ++i) {
    const auto number = detail::parseReal(origin->second.items[static_cast<std::size_t>(i)]);
    if (!number)
      return importError(yamlPath, fieldWhere(origin->second, "origin"),
                         "item " + detail::quoted(origin->second.items[static_cast<std::size_t>(i)]) +
                             " is not a number; expected [x, y, yaw]");
    originValues[i] = *number;
  }
  info.originX = originValues[0];
  info.originY = originValues[1];
  info.originYaw = originValues[2];
  if (std::abs(info.originYaw) > 1e-12)
    return importError(yamlPath, fieldWhere(origin->second, "origin"),
                       "yaw " + origin->second.items[2] + " is not supported; grids are axis-aligned, expected yaw 0");

  if (const auto negate = yaml.find("negate"); negate != yaml.end()) {
    const std::string value = negate->second.isList ? "" : detail::toLower(negate->second.scalar);
    if (value == "0" || value == "false")
      info.negate = false;
    else if (value == "1" || value == "true")
      info.negate = true;
    else
      return importError(yamlPath, fieldWhere(negate->second, "negate"), "expected 0 or 1");
  }

  auto occupied = realField(yaml, yamlPath, "occupied_thresh", 0.0, 1.0, true);
  if (!occupied) return occupied.error();
  auto freeThresh = realField(yaml, yamlPath, "free_thresh", 0.0, 1.0, true);
  if (!freeThresh) return freeThresh.error();
  info.occupiedThresh = *occupied;
  info.freeThresh = *freeThresh;
  if (info.freeThresh > info.occupiedThresh)
    return importError(yamlPath, "field 'free_thresh'",
                       "is above occupied_thresh; expected free_thresh <= occupied_thresh");

  if (const auto mode = yaml.find("mode"); mode != yaml.end()) {
    const std::string value = mode->second.isList ? "" : detail::toLower(mode->second.scalar);
    if (value == "trinary")
      info.mode = RosMapMode::Trinary;
    else if (value == "scale")
      info.mode = RosMapMode::Scale;
    else if (value == "raw")
      info.mode = RosMapMode::Raw;
    else
      return importError(yamlPath, fieldWhere(mode->second, "mode"), "expected trinary, scale or raw");
  }
  return info;
}

Grid rosImageToGrid(const DecodedImage& image, const RosMapInfo& info) {
  Grid grid(image.width, image.height, info.resolution, Vec2{info.originX, info.originY});
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // the image's top row is the map's far (+y) edge
    for (int x = 0; x < image.width; ++x) {
      double value = image.colourMean(x, row);
      if (info.negate) value = 255.0 - value;
      bool isFree = false;
      if (info.mode == RosMapMode::Raw) {
        isFree = value <= 100.0 && value / 100.0 < info.freeThresh;
      } else {
        const double occupancy = (255.0 - value) / 255.0;
        const bool transparent = info.mode == RosMapMode::Scale && image.alpha(x, row) == 0;
        isFree = occupancy < info.freeThresh && occupancy <= info.occupiedThresh && !transparent;
      }
      if (!isFree) grid.setBlocked(x, y);
    }
  }
  return grid;
}

Result<ImportedMap> importRosMap(const std::string& yamlPath) {
  auto text = detail::readWholeFile(yamlPath);
  if (!text) return text.error();
  auto info = parseRosMapYaml(*text, yamlPath);
  if (!info) return info.error();
  auto bytes = detail::readWholeFile(info->imagePath);
  if (!bytes)
    return importError(yamlPath, "field 'image'",
                       "cannot read image '" + info->imagePath + "' (" + bytes.message() + ")");
  auto image = decodeImage(*bytes, info->imagePath);
  if (!image) return image.error();
  return ImportedMap{rosImageToGrid(*image, *info), yamlPath, "ros", std::nullopt};
}

}  // namespace sgrl::tools
