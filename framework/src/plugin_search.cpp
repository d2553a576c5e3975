// The plugin search path: where a plugin listed by name is found, and so which plugins an
// architecture may load without --allow-plugins (plugin.hpp, PluginPolicy).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "mindgraph/plugin.hpp"

namespace mindgraph {
namespace fs = std::filesystem;

PluginPolicy PluginPolicy::from_environment(bool allow_any) {
  PluginPolicy p;
  p.allow_any = allow_any;
  p.search_path = plugin_search_path_from_environment();
  return p;
}

std::vector<std::string> plugin_search_path_from_environment() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("MINDGRAPH_PLUGIN_PATH")) {
    const std::string text = env;
    std::size_t start = 0;
    for (;;) {
      const auto colon = text.find(':', start);
      std::string dir = text.substr(start, colon == std::string::npos ? std::string::npos
                                                                      : colon - start);
      // An empty entry would mean "the current directory", which the user did not choose
      // for native code (the same reason PATH's empty entries are a known trap).
      if (!dir.empty()) out.push_back(std::move(dir));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  if (std::string dir = installed_plugin_dir(); !dir.empty()) out.push_back(std::move(dir));
  return out;
}

std::string installed_plugin_dir() {
  // The folder of the library this function is in (libmindgraph.so), so that the answer is
  // right wherever the install prefix was moved.
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&installed_plugin_dir), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  std::error_code ec;
  fs::path lib = fs::weakly_canonical(fs::path(info.dli_fname), ec);
  if (ec) lib = fs::path(info.dli_fname);
  return (lib.parent_path() / "mindgraph" / "plugins").string();
}

bool is_plugin_path(std::string_view entry) {
  return entry.find('/') != std::string_view::npos || entry.ends_with(".so") ||
         entry.find(".so.") != std::string_view::npos;
}

std::string find_plugin(std::string_view name, const std::vector<std::string>& search_path) {
  if (name.empty() || is_plugin_path(name)) return {};
  const std::string n(name);
  for (const auto& dir : search_path) {
    for (const std::string& file : {"lib" + n + ".so", n + ".so"}) {
      std::error_code ec;
      const fs::path p = fs::path(dir) / file;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  }
  return {};
}

}  // namespace mindgraph
