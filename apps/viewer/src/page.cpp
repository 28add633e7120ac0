// Serving and inlining the embedded front end.
#include "manava/viewer/page.h"

namespace manava::viewer {
namespace {

/// Replaces the first `from` in `s` by `to`; the template is ours, so a missing marker is a bug.
void replaceMarker(std::string& s, std::string_view from, std::string_view to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("page template lacks " + std::string(from));
  s.replace(at, from.size(), to);
}

/// Text placed inside <script> must not close it early: `</` becomes `<\/` (the same string in
/// JavaScript string literals and in JSON).
std::string scriptSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 64);
  for (std::size_t i = 0; i < text.size(); ++i) {
    out.push_back(text[i]);
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out.push_back('\\');
  }
  return out;
}

std::string htmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::map<std::string, Asset> serverAssets(std::string view_json) {
  const PageAssets& page = pageAssets();
  std::string index(page.index_html);
  replaceMarker(index, "<!--MANAVA_HEAD-->",
                "<link rel=\"stylesheet\" href=\"viewer.css\"><script defer src=\"viewer.js\"></script>");
  replaceMarker(index, "<!--MANAVA_DATA-->", "");
  std::map<std::string, Asset> assets;
  assets["/"] = {"text/html; charset=utf-8", index};
  assets["/index.html"] = {"text/html; charset=utf-8", index};
  assets["/viewer.js"] = {"text/javascript; charset=utf-8", std::string(page.viewer_js)};
  assets["/viewer.css"] = {"text/css; charset=utf-8", std::string(page.viewer_css)};
  assets["/data/view.json"] = {"application/json", std::move(view_json)};
  return assets;
}

std::string selfContainedHtml(const nlohmann::json& view, const std::string& title) {
  const PageAssets& page = pageAssets();
  std::string html(page.index_html);
  replaceMarker(html, "<title>manava view</title>", "<title>" + htmlEscape(title) + "</title>");
  replaceMarker(
      html, "<!--MANAVA_HEAD-->",
      "<style>" + scriptSafe(page.viewer_css) + "</style><script>" + scriptSafe(page.viewer_js) + "</script>");
  replaceMarker(html, "<!--MANAVA_DATA-->",
                "<script type=\"application/json\" id=\"manava-view\">" + scriptSafe(view.dump()) + "</script>");
  return html;
}

}  // namespace manava::viewer
