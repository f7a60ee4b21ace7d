#pragma once
// The viewer page: editor_tools/serve/web/ (viewer.html, viewer.css, viewer.js) compiled
// into the binary at build time (cmake/embed_web.cmake), with the style and script inlined
// so that one HTML file is the whole page. Live (served by `sgrl serve`, talks to its
// JSON routes) or a replay (the data embedded, opens from disk with no server).
#include <nlohmann/json.hpp>

#include <string>

namespace sgrl::serve {

/// The page that `sgrl serve` serves at "/".
std::string livePageHtml();

/// A self-contained replay: the same page with replay (replay.h's replayDocument) embedded.
std::string replayPageHtml(const nlohmann::json& replay);

}  // namespace sgrl::serve
