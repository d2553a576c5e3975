#pragma once
// Plugins: shared libraries that register codelet types (and memory or world types) with
// the usual one-line registrations, loaded by an architecture's `plugins:` list.
//
//   // my_plugin.cpp
//   #include <mindgraph/plugin.hpp>
//   #include <mindgraph/registry.hpp>
//   class MyCodelet : public mindgraph::Codelet { ... };
//   MINDGRAPH_REGISTER_CODELET(MyCodelet);
//   MINDGRAPH_PLUGIN("my_plugin");   // once per library: the entry symbol
//
// Build it as a SHARED (or MODULE) library linked to mindgraph::framework, so that it
// registers into the program's registry.
//
// Loading: the loader first opens the library in a short-lived child process (fork), so
// that a plugin whose registration fails (a type name that already exists: the registry
// throws from a static initialiser, which no caller of dlopen can catch) or crashes is
// reported as an error instead of ending the program. Then it opens it for real
// (RTLD_NOW | RTLD_GLOBAL) with CodeletRegistry::origin set to the plugin's path.
#include <string>
#include <vector>

#include "mindgraph/diagnostics.hpp"

/// The entry symbol every plugin exports: `extern "C" const char* mindgraph_plugin_v1()`,
/// returning the plugin's name.
#define MINDGRAPH_PLUGIN(plugin_name)                                                  \
  extern "C" __attribute__((visibility("default"), used)) const char* mindgraph_plugin_v1() { \
    return plugin_name;                                                                \
  }

namespace mindgraph {

inline constexpr const char* kPluginEntrySymbol = "mindgraph_plugin_v1";

struct PluginInfo {
  std::string path;  // canonical path
  std::string name;  // what the entry symbol returned
};

/// Loads the plugin at `path` (as given: relative paths are relative to the current
/// directory; the architecture loader resolves them against the listing file first).
/// Loading the same file again (same canonical path) returns the first result, or repeats
/// its error. Throws InputError at `where`: missing file, not a loadable library, no entry
/// symbol, a type it registers that already exists, a crash while loading.
const PluginInfo& load_plugin(const std::string& path, const SourceLocation& where = {});

/// Plugins loaded successfully so far, in load order.
std::vector<PluginInfo> loaded_plugins();

}  // namespace mindgraph
