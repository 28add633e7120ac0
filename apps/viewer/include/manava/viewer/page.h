// The page itself: the front end bundled by esbuild (apps/viewer/web, built by scripts/build.sh)
// and embedded into the binary at build time, served by `manava view` or inlined into a
// self-contained report.html.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "manava/viewer/server.h"

namespace manava::viewer {

/// The embedded front end. `bundled` is false when the build had no Node.js/npm: the page is
/// then a one-line notice saying how to build it.
struct PageAssets {
  std::string_view index_html;
  std::string_view viewer_js;
  std::string_view viewer_css;
  bool bundled = false;
};
const PageAssets& pageAssets();

/// The server's table: "/", "/index.html", "/viewer.js", "/viewer.css", "/data/view.json".
std::map<std::string, Asset> serverAssets(std::string view_json);

/// One HTML file holding the page, its code and `view` (docs/viewer.md): opens from disk.
std::string selfContainedHtml(const nlohmann::json& view, const std::string& title);

}  // namespace manava::viewer
