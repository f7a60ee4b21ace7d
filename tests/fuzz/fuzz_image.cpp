// Fuzzes image decoding (decodeImage, stb_image underneath) and thresholding
// (imageToGrid). Contract: an image or an error naming the source; a decoded image
// holds width x height x channels bytes within the importer's size limit and in
// proportion to the input, and its grid blocks exactly the pixels whose colour mean is
// below half brightness.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "import/image_import.h"
#include "import/import_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgrl::fuzz;
  const std::string source = "fuzz-input.png";
  const auto result = sgrl::tools::decodeImage(asText(data, size), source);
  checkOkOrNamedError(result, source);
  if (!result.ok()) return 0;
  const auto& image = *result;
  check(image.width > 0 && image.height > 0, "decoded image is empty");
  check(image.channels >= 1 && image.channels <= 4, "decoded image has an unsupported channel count");
  const auto pixelCount = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  check(pixelCount <= static_cast<std::size_t>(sgrl::tools::detail::kMaxImportCells),
        "decoded image exceeds the size limit");
  check(image.pixels.size() == pixelCount * static_cast<std::size_t>(image.channels),
        "pixel buffer differs from width x height x channels");
  // The densest accepted encoding is 1-bit PNG: 8 pixels per byte, deflate expands at most
  // 1032-fold. More pixels than that means missing data was invented (e.g. stb's TGA reader).
  check(pixelCount <= 8 * 1032 * size, "decoded more pixels than the input bytes can hold");

  const sgrl::Grid grid = sgrl::tools::imageToGrid(image, 0.5);
  checkGrid(grid);
  check(grid.width() == image.width && grid.height() == image.height, "grid size differs from the image size");
  // Independent count from the raw bytes: blocked when 1 - mean / 255 > 0.5, i.e. 2 * sum < colours * 255.
  const int colours = image.channels == 2 || image.channels == 4 ? image.channels - 1 : image.channels;
  std::size_t blocked = 0;
  for (std::size_t p = 0; p < pixelCount; ++p) {
    int sum = 0;
    for (int c = 0; c < colours; ++c)
      sum += image.pixels[p * static_cast<std::size_t>(image.channels) + static_cast<std::size_t>(c)];
    blocked += 2 * sum < colours * 255 ? 1 : 0;
  }
  check(blocked == grid.blockedCount(), "blocked cells differ from the pixels below half brightness");
  return 0;
}
