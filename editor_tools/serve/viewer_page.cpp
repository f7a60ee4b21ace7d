#include "serve/viewer_page.h"

#include <string_view>

#include "viewer_web_files.h"  // generated: kViewerHtml, kViewerCss, kViewerJs

namespace sgrl::serve {
namespace {

/// Replaces the one placeholder `marker` of page by text.
void fill(std::string& page, std::string_view marker, std::string_view text) {
  const std::size_t at = page.find(marker);
  if (at != std::string::npos) page.replace(at, marker.size(), text);
}

std::string pageWith(std::string_view replayScript) {
  std::string page(kViewerHtml, sizeof kViewerHtml);
  // Style and script first: the replay data goes last so that nothing in it is searched.
  fill(page, "/*@VIEWER_CSS@*/", std::string_view(kViewerCss, sizeof kViewerCss));
  fill(page, "/*@VIEWER_JS@*/", std::string_view(kViewerJs, sizeof kViewerJs));
  fill(page, "/*@REPLAY_DATA@*/", replayScript);
  return page;
}

}  // namespace

std::string livePageHtml() { return pageWith("window.SGRL_REPLAY = null;"); }

std::string replayPageHtml(const nlohmann::json& replay) {
  // JSON inside <script>: "</" would end the element (it can only occur inside strings,
  // where "<\/" means the same), and U+2028/9 are escaped by dump's ensure_ascii.
  std::string data = replay.dump(-1, ' ', /*ensure_ascii=*/true);
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
    data.replace(at, 2, "<\\/");
  return pageWith("window.SGRL_REPLAY = " + data + ";");
}

}  // namespace sgrl::serve
