#include "import/image_import.h"

#include <climits>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <stb_image.h>

#include "import/import_text.h"
#include "import/raster_size_check.h"

namespace sgrl::tools {

namespace {

struct StbFree {
  void operator()(unsigned char* data) const { stbi_image_free(data); }
};

// stb_image also decodes TGA, PSD, GIF, HDR, PIC and JPEG; its TGA reader fills missing
// data with zeros, so a 22-byte file could claim 2^28 pixels (found by tests/fuzz).
// Only the documented formats reach it.
bool hasSupportedSignature(std::string_view bytes) {
  constexpr std::string_view kPng("\x89PNG\r\n\x1a\n", 8);
  const std::string_view magic = bytes.substr(0, 2);
  return bytes.substr(0, kPng.size()) == kPng || magic == "P5" || magic == "P6" || magic == "BM";
}

}  // namespace

double DecodedImage::colourMean(int column, int rowFromTop) const {
  const std::size_t base =
      (static_cast<std::size_t>(rowFromTop) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column)) *
      static_cast<std::size_t>(channels);
  const int colourChannels = (channels == 2 || channels == 4) ? channels - 1 : channels;
  int sum = 0;
  for (int c = 0; c < colourChannels; ++c) sum += pixels[base + static_cast<std::size_t>(c)];
  return static_cast<double>(sum) / colourChannels;
}

int DecodedImage::alpha(int column, int rowFromTop) const {
  if (channels != 2 && channels != 4) return 255;
  const std::size_t base =
      (static_cast<std::size_t>(rowFromTop) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column)) *
      static_cast<std::size_t>(channels);
  return pixels[base + static_cast<std::size_t>(channels - 1)];
}

Result<DecodedImage> decodeImage(std::string_view bytes, const std::string& source) {
  if (bytes.empty())
    return detail::importError(source, "image", "file is empty; expected a PNG, PGM (P5) or BMP image");
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    return detail::importError(source, "image", "file is larger than 2 GiB");
  if (!hasSupportedSignature(bytes))
    return detail::importError(source, "image",
                               "unsupported format (starts with " + detail::quoted(bytes.substr(0, 4)) +
                                   "); expected a PNG, binary PGM (P5) or BMP image");
  if (const auto problem = detail::truncatedRasterProblem(bytes)) return detail::importError(source, "image", *problem);
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &channels))
    return detail::importError(
        source, "image",
        std::string("cannot decode (") + stbi_failure_reason() + "); expected a PNG, binary PGM (P5) or BMP image");
  // A BMP with a negative height stores its rows top-down; stbi_info reports the header
  // value as is, while stbi_load flips the sign. Other formats never report a negative size.
  const bool isBmp = bytes.substr(0, 2) == "BM";
  const std::int64_t rows = isBmp ? std::llabs(static_cast<std::int64_t>(height)) : height;
  if (width <= 0 || rows <= 0 || static_cast<std::int64_t>(width) * rows > detail::kMaxImportCells)
    return detail::importError(source, "image size",
                               std::to_string(width) + " x " + std::to_string(rows) + " pixels is empty or too large");
  std::unique_ptr<stbi_uc, StbFree> decoded(stbi_load_from_memory(data, length, &width, &height, &channels, 0));
  if (!decoded)
    return detail::importError(
        source, "image",
        std::string("cannot decode (") + stbi_failure_reason() + "); expected a PNG, binary PGM (P5) or BMP image");
  if (channels < 1 || channels > 4)
    return detail::importError(source, "image", "unsupported channel count " + std::to_string(channels));
  DecodedImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  const std::size_t size =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels);
  image.pixels.assign(decoded.get(), decoded.get() + size);
  return image;
}

Grid imageToGrid(const DecodedImage& image, double threshold) {
  Grid grid(image.width, image.height);
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;
    for (int x = 0; x < image.width; ++x) {
      const double occupancy = 1.0 - image.colourMean(x, row) / 255.0;
      if (occupancy > threshold) grid.setBlocked(x, y);
    }
  }
  return grid;
}

Result<ImportedMap> importImageMap(const std::string& path, double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0))
    return detail::importError(path, "option imageThreshold",
                               std::to_string(threshold) + " is out of range; expected a value in [0, 1]");
  auto bytes = detail::readWholeFile(path);
  if (!bytes) return bytes.error();
  auto image = decodeImage(*bytes, path);
  if (!image) return image.error();
  return ImportedMap{imageToGrid(*image, threshold), path, "image", std::nullopt};
}

}  // namespace sgrl::tools
