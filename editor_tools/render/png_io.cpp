#include "render/png_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <limits>
#include <memory>

#include "render/atomic_file.h"

namespace sgrl::tools {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

Result<std::string> encodePng(const Image& image) {
  if (image.width() <= 0 || image.height() <= 0)
    return Error{"cannot encode an empty image (" + std::to_string(image.width()) + " x " +
                 std::to_string(image.height()) + " px) as PNG"};
  if (image.width() > std::numeric_limits<int>::max() / 4)
    return Error{"image too wide for PNG encoding: " + std::to_string(image.width()) + " px"};
  std::string bytes;
  const int ok = stbi_write_png_to_func(appendBytes, &bytes, image.width(), image.height(), 4, image.pixels().data(),
                                        image.width() * 4);
  if (ok == 0)
    return Error{"PNG encoding failed for a " + std::to_string(image.width()) + " x " + std::to_string(image.height()) +
                 " px image"};
  return bytes;
}

Status writePng(const Image& image, const std::string& path) {
  Result<std::string> bytes = encodePng(image);
  if (!bytes) return bytes.error();
  return writeFileAtomically(path, *bytes);
}

Result<Image> readPng(const std::string& path) {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 4),
                                                 stbi_image_free);
  if (!data) return Error{"cannot read image '" + path + "': " + stbi_failure_reason()};
  Image image(width, height);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const stbi_uc* p =
          data.get() +
          (static_cast<std::size_t>(py) * static_cast<std::size_t>(width) + static_cast<std::size_t>(px)) * 4;
      image.setPixel(px, py, Color{p[0], p[1], p[2], p[3]});
    }
  return image;
}

}  // namespace sgrl::tools
