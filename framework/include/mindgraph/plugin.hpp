#pragma once
// Plugins: shared libraries that add codelet types, memory types, world types, sections
// and the tables of the layers above (the experiment library's protocols). A plugin
// exports one function, which the loader calls with a Registry (program_registry.hpp) to
// fill (BehaviorTree.CPP's BT_REGISTER_NODES style):
//
//   // curiosity.cpp, built as libcuriosity.so (a MODULE linked to mindgraph::framework)
//   #include <mindgraph/plugin.hpp>
//   class CountBonus : public mindgraph::Codelet { ... };
//   MINDGRAPH_PLUGIN(registry) {
//     registry.add_codelet<CountBonus>();
//     registry.add_memory_type<Visits>("visits");
//     registry.add_world_type(corridor_world_type());
//     mindgraph::experiment::ProtocolRegistry::in(registry).add(my_protocol_type());
//   }
//
// What the function registers is checked as a whole when it returns and added to the
// registry in use (Registry::merge): a name that exists already is an InputError naming
// the plugin and the type, and then nothing of the plugin is added. Nothing may be
// registered from a plugin's static initialisers (into Registry::current() while the
// library opens): the loader refuses such a plugin, naming what it registered.
//
// A plugin is native code: it runs with the user's permissions. An architecture file's
// `plugins:` list loads one only with the user's consent (PluginPolicy): a plugin *named*
// there (`plugins: [curiosity]`) is found in the plugin search path — MINDGRAPH_PLUGIN_PATH
// (folders the user chose), then the installed plugin folder <libdir>/mindgraph/plugins —
// and loading it is consented by having put it there; anything else (a path, a name not
// in the search path) needs PluginPolicy::allow_any (the command line's --allow-plugins).
// docs/robustness.md, "Security".
#include <string>
#include <string_view>
#include <vector>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/program_registry.hpp"

/// The version of the plugin interface (the Registry and the entry symbols). A plugin
/// built for another version is refused: rebuild it against this mindgraph.
#define MINDGRAPH_PLUGIN_ABI 5

/// Defines the plugin's entry points; the block that follows is the registration function:
/// MINDGRAPH_PLUGIN(registry) { registry.add_codelet<MyCodelet>(); }
#define MINDGRAPH_PLUGIN(registry)                                                     \
  extern "C" __attribute__((visibility("default"), used)) int mindgraph_plugin_abi() { \
    return MINDGRAPH_PLUGIN_ABI;                                                       \
  }                                                                                    \
  extern "C" __attribute__((visibility("default"), used)) void mindgraph_register(     \
      ::mindgraph::Registry& registry)

namespace mindgraph {

inline constexpr const char* kPluginEntrySymbol = "mindgraph_register";
inline constexpr const char* kPluginAbiSymbol = "mindgraph_plugin_abi";

struct PluginInfo {
  std::string path;  // canonical path
  std::string name;  // the file's name without "lib" and ".so": libcuriosity.so -> curiosity
};

/// Which plugins an architecture may load. The default refuses every plugin.
struct PluginPolicy {
  /// Load any plugin listed, by path or by name (the command line's --allow-plugins).
  bool allow_any = false;
  /// Folders in which a plugin listed by name is looked up (lib<name>.so, then
  /// <name>.so); one found there is loaded without allow_any.
  std::vector<std::string> search_path;

  /// The command line's policy: search_path from the environment
  /// (plugin_search_path_from_environment()), allow_any as given.
  static PluginPolicy from_environment(bool allow_any = false);
};

/// MINDGRAPH_PLUGIN_PATH's folders (colon-separated; empty entries skipped), then
/// installed_plugin_dir().
std::vector<std::string> plugin_search_path_from_environment();
/// The installed plugin folder: <the folder of the mindgraph library>/mindgraph/plugins,
/// e.g. /usr/local/lib/mindgraph/plugins (build/lib/mindgraph/plugins in a build tree).
std::string installed_plugin_dir();

/// Whether a `plugins:` entry is a path ("build/libx.so", "/opt/x.so": it has a '/' or
/// ends with ".so") rather than a plugin name ("curiosity").
bool is_plugin_path(std::string_view entry);
/// The file a plugin name resolves to in `search_path` (the first of lib<name>.so and
/// <name>.so, folder by folder), or empty.
std::string find_plugin(std::string_view name, const std::vector<std::string>& search_path);

/// Loads the plugin at `path` (relative paths: to the current directory; the architecture
/// loader resolves them against the listing file first) and adds what its
/// MINDGRAPH_PLUGIN function registers to the registry in use. Calling this is consent: it
/// does not consult a policy. Loading the same file into the same registry again (same
/// canonical path) returns the first result, or repeats its error. Throws InputError at `where`:
/// missing file, not a loadable library, no entry symbol, another plugin interface version,
/// registration from static initialisers, a registration function that throws, a type name that
/// exists already.
const PluginInfo& load_plugin(const std::string& path, const SourceLocation& where = {});

/// Plugins loaded successfully into the registry in use so far, in load order.
std::vector<PluginInfo> loaded_plugins();

}  // namespace mindgraph
