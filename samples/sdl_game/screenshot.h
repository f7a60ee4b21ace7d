#pragma once
// The last frame of a headless run as a PNG (stb_image_write, Debian's libstb-dev).
#include <SDL.h>

#include <string>

namespace sdl_game {

/// Reads the renderer's width x height pixels and writes them to path; false (and a
/// message on stderr) on failure.
bool writeScreenshot(SDL_Renderer* renderer, int width, int height, const std::string& path);

}  // namespace sdl_game
