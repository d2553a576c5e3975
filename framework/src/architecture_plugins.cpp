// The `plugins:` list: each entry resolved to a library and checked against the plugin
// policy before any is loaded (plugin.hpp: a plugin is native code, loaded only with the
// user's consent), then the libraries loaded.
#include <filesystem>

#include "architecture_internal.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/safe_name.hpp"

namespace mindgraph::detail {
namespace fs = std::filesystem;

namespace {

std::string search_path_text(const std::vector<std::string>& dirs) {
  return dirs.empty() ? std::string("(no folder)") : join(dirs, ":");
}

std::string how_to_allow(const PluginPolicy& policy) {
  return "--allow-plugins on the command line (LoadOptions::plugins.allow_any from C++) if "
         "you trust this file and the library, or the plugin's name under plugins: with "
         "the plugin installed in the plugin search path (MINDGRAPH_PLUGIN_PATH, then the "
         "installed plugin folder; now: " +
         search_path_text(policy.search_path) + ")";
}

bool already_loaded(const fs::path& file) {
  std::error_code ec;
  const fs::path canonical = fs::canonical(file, ec);
  if (ec) return false;
  for (const PluginInfo& p : loaded_plugins())
    if (p.path == canonical.string()) return true;
  return false;
}

}  // namespace

bool resolve_listed_plugins(Architecture& arch, const PluginPolicy& policy, Diagnostics& problems) {
  arch.plugin_files.clear();
  const std::size_t before = problems.size();
  const YAML::Node plugins = find_key(arch.document, "plugins");
  if (!plugins.IsDefined() || plugins.IsNull()) return true;
  if (!plugins.IsSequence()) {
    problems.error(arch.locate("plugins"), "plugins is " + describe(plugins),
                   "a list of plugin names (or, with --allow-plugins, library paths)");
    return false;
  }
  for (std::size_t i = 0; i < plugins.size(); ++i) {
    const SourceLocation where = arch.locate(item_path("plugins", i));
    if (!plugins[i].IsScalar() || plugins[i].Scalar().empty()) {
      problems.error(where, "plugin entry is " + describe(plugins[i]),
                     "a plugin name (or, with --allow-plugins, a library path)");
      continue;
    }
    const std::string entry = plugins[i].Scalar();
    if (is_plugin_path(entry)) {
      fs::path p(entry);
      if (p.is_relative() && !where.file.empty() && where.file != overrides_label(arch))
        p = (fs::path(where.file).parent_path() / p).lexically_normal();
      // Already in this process (the user's --plugin, an earlier consent): nothing new runs.
      if (!policy.allow_any && !already_loaded(p)) {
        problems.error(where,
                       "plugin '" + entry +
                           "' is a path to native code, which is loaded only with your consent",
                       how_to_allow(policy));
        continue;
      }
      arch.plugin_files.push_back(p.string());
      continue;
    }
    if (const std::string why = safe_name_problem(entry); !why.empty()) {
      problems.error(where, "plugin name '" + entry + "' " + why,
                     std::string("a plugin name: ") + kSafeNameRule);
      continue;
    }
    const std::string found = find_plugin(entry, policy.search_path);
    if (found.empty()) {
      problems.error(
          where,
          "plugin '" + entry + "' is not in the plugin search path: no lib" + entry + ".so or " +
              entry + ".so in " + search_path_text(policy.search_path),
          "the plugin installed in a folder of MINDGRAPH_PLUGIN_PATH or in the "
          "installed plugin folder" +
              std::string(policy.allow_any ? "" : "; or its path, with --allow-plugins"));
      continue;
    }
    arch.plugin_files.push_back(found);
  }
  return problems.size() == before;
}

bool load_listed_plugins(const Architecture& arch, Diagnostics& problems) {
  const std::size_t before = problems.size();
  const YAML::Node plugins = find_key(arch.document, "plugins");
  const bool one_to_one =
      plugins.IsDefined() && plugins.IsSequence() && plugins.size() == arch.plugin_files.size();
  for (std::size_t i = 0; i < arch.plugin_files.size(); ++i) {
    const SourceLocation where =
        arch.locate(one_to_one ? item_path("plugins", i) : std::string("plugins"));
    try {
      load_plugin(arch.plugin_files[i], where);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) problems.add(d);
    }
  }
  return problems.size() == before;
}

}  // namespace mindgraph::detail
