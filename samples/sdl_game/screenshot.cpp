#include "screenshot.h"

#include <cstdio>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace sdl_game {

bool writeScreenshot(SDL_Renderer* renderer, int width, int height, const std::string& path) {
  std::vector<unsigned char> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (SDL_RenderReadPixels(renderer, nullptr, SDL_PIXELFORMAT_ABGR8888, rgba.data(), width * 4) != 0) {
    std::fprintf(stderr, "error: reading the frame: %s\n", SDL_GetError());
    return false;
  }
  if (stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4) == 0) {
    std::fprintf(stderr, "error: cannot write %s\n", path.c_str());
    return false;
  }
  std::printf("screenshot %s (%d x %d)\n", path.c_str(), width, height);
  return true;
}

}  // namespace sdl_game
