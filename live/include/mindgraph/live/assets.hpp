#pragma once
// The page's files (live/page/), compiled into the library by live/embed.cmake: the page
// works offline, from any install, with no file to find at run time.
#include <cstddef>
#include <string_view>

namespace mindgraph::live {

struct Asset {
  std::string_view path;          // "/index.html", "/app.js", ...
  std::string_view content_type;  // "text/html; charset=utf-8", ...
  std::string_view data;
};

/// The asset served at `path` ("/" is "/index.html"), or nullptr.
const Asset* find_asset(std::string_view path);

}  // namespace mindgraph::live
