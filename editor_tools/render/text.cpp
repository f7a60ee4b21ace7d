#include "render/text.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace sgrl::tools {
namespace {

// stb_easy_font takes mutable strings; it does not modify them.
std::vector<char> mutableCopy(const std::string& text) {
  return std::vector<char>(text.c_str(), text.c_str() + text.size() + 1);
}

struct FontVertex {
  float x, y, z;
  unsigned char color[4];
};
static_assert(sizeof(FontVertex) == 16, "stb_easy_font writes 16-byte vertices");

}  // namespace

int textWidth(const std::string& text, int scale) {
  std::vector<char> copy = mutableCopy(text);
  return stb_easy_font_width(copy.data()) * std::max(1, scale);
}

int textHeight(const std::string& text, int scale) {
  std::vector<char> copy = mutableCopy(text);
  return stb_easy_font_height(copy.data()) * std::max(1, scale);
}

void drawText(Image& image, int x, int y, const std::string& text, Color color, int scale) {
  scale = std::max(1, scale);
  std::vector<char> copy = mutableCopy(text);
  // The library documents ~270 bytes per character on average; be generous.
  std::vector<FontVertex> vertices(text.size() * 64 + 64);
  const int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size() * sizeof(FontVertex)));
  for (int q = 0; q < quads; ++q) {
    const FontVertex* quad = &vertices[static_cast<std::size_t>(q) * 4];
    float x0 = quad[0].x, x1 = quad[0].x, y0 = quad[0].y, y1 = quad[0].y;
    for (int v = 1; v < 4; ++v) {
      x0 = std::min(x0, quad[v].x);
      x1 = std::max(x1, quad[v].x);
      y0 = std::min(y0, quad[v].y);
      y1 = std::max(y1, quad[v].y);
    }
    image.fillRect(x + static_cast<int>(std::lround(x0 * scale)), y + static_cast<int>(std::lround(y0 * scale)),
                   x + static_cast<int>(std::lround(x1 * scale)), y + static_cast<int>(std::lround(y1 * scale)), color);
  }
}

}  // namespace sgrl::tools
