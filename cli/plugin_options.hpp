#pragma once
// --allow-plugins, on every command that loads architectures: the user's consent to the
// native code an architecture lists under plugins: (by path, or by name from anywhere).
// Without it only plugins found by name in the plugin search path are loaded
// (mindgraph/plugin.hpp; docs/robustness.md, "Security").
#include <CLI/CLI.hpp>

#include "mindgraph/architecture.hpp"

namespace mindgraph::cli {

inline CLI::Option* add_allow_plugins(CLI::App& sub, bool& allow) {
  return sub.add_flag(
      "--allow-plugins", allow,
      "load the plugins the architecture lists (plugins:), by path too: native code that runs "
      "with your permissions. Without it, only plugins listed by name and found in "
      "MINDGRAPH_PLUGIN_PATH or the installed plugin folder are loaded");
}

/// The command line's loading options: the search path from the environment, and consent
/// to any plugin when --allow-plugins was given.
inline LoadOptions load_options(bool allow_plugins) {
  return LoadOptions{PluginPolicy::from_environment(allow_plugins)};
}

}  // namespace mindgraph::cli
