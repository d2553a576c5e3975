// Loading a plugin (plugin.hpp) in this process, without a trial load elsewhere: its
// library is opened with the registries' static stage set, so that nothing a static
// initialiser registers can throw inside dlopen (an exception cannot cross it: the
// process would end) or reach the registries unchecked. Then the plugin's registration
// function runs against a Registry stage, and what it registered is checked as a whole
// and committed, or refused with an InputError.
//
// What static initialisers registered during the dlopen is sorted by the code that
// registered: the plugin's own code may not (the plugin is refused, naming the types), the
// libraries the plugin pulls in (mindgraph's codelet library in a program that did not
// link it) register their built-in types as they do in any program.
#include "mindgraph/plugin.hpp"

#include <dlfcn.h>
#include <link.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "registration_stage.hpp"

namespace mindgraph {
namespace {

namespace fs = std::filesystem;

struct LoadResult {
  bool ok = false;
  PluginInfo info;
  std::string message;   // when !ok
  std::string expected;  // when !ok
};

std::mutex& plugin_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, LoadResult>& results() {
  static auto* r = new std::map<std::string, LoadResult>();
  return *r;
}
std::vector<PluginInfo>& loaded() {
  static auto* l = new std::vector<PluginInfo>();
  return *l;
}

LoadResult failure(std::string message, std::string expected = {}) {
  LoadResult r;
  r.message = std::move(message);
  r.expected = std::move(expected);
  return r;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// libcuriosity.so -> curiosity; curiosity.so.1 -> curiosity.
std::string plugin_name_of(const std::string& path) {
  std::string name = fs::path(path).filename().string();
  if (const auto so = name.find(".so"); so != std::string::npos) name.resize(so);
  if (name.rfind("lib", 0) == 0 && name.size() > 3) name.erase(0, 3);
  return name;
}

/// The file of the loaded object that holds `address` (empty when none).
std::string object_of(const void* address) {
  Dl_info info{};
  if (address == nullptr || ::dladdr(address, &info) == 0 || info.dli_fname == nullptr) return {};
  return info.dli_fname;
}

const char* dl_error() {
  const char* why = ::dlerror();
  return why != nullptr ? why : "unknown dlopen error";
}

const std::string kRegisterHow =
    "registrations in the plugin's MINDGRAPH_PLUGIN(registry) { registry.add_codelet<T>(); } "
    "function (mindgraph/plugin.hpp)";

LoadResult open_plugin(const std::string& path) {
  // 1. The library, with static registrations held back.
  detail::RegistrationStage statics;
  detail::set_static_stage(&statics);
  ::dlerror();
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  detail::set_static_stage(nullptr);
  if (handle == nullptr)
    return failure("cannot load plugin '" + path + "': " + dl_error(),
                   "a shared library built for this platform and linked to mindgraph");
  // The library stays loaded for the life of the process, also when it is refused: code
  // of it may be referenced already (a library it pulled in registered types).
  std::string self;
  if (link_map* map = nullptr; ::dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && map != nullptr)
    self = map->l_name;
  detail::RegistrationStage own =
      statics.take_if([&](const void* caller) { return object_of(caller) == self; });
  // Libraries the plugin pulled in: their built-in types, as in any program that links them.
  if (!statics.empty()) {
    const auto taken = statics.conflicts();
    if (!taken.empty())
      return failure("loading plugin '" + path + "' loads libraries whose types exist already: " +
                         join(taken),
                     "a plugin linked to the same mindgraph libraries as this program");
    std::map<std::string, detail::RegistrationStage> by_library;
    for (auto& c : statics.codelets) by_library[object_of(c.caller)].codelets.push_back(std::move(c));
    for (auto& t : statics.types) by_library[object_of(t.caller)].types.push_back(std::move(t));
    for (auto& w : statics.worlds) by_library[object_of(w.caller)].worlds.push_back(std::move(w));
    for (auto& [library, stage] : by_library) stage.commit(library.empty() ? "builtin" : library);
  }
  if (!own.empty())
    return failure("plugin '" + path + "' registers " + join(own.names()) +
                       " from static initialisers (MINDGRAPH_REGISTER_CODELET, "
                       "MINDGRAPH_REGISTER_TYPE or a registry's add() at load time)",
                   kRegisterHow);

  // 2. The entry points.
  void* abi = ::dlsym(handle, kPluginAbiSymbol);
  void* entry = ::dlsym(handle, kPluginEntrySymbol);
  if (abi == nullptr || entry == nullptr)
    return failure("plugin '" + path + "' has no entry symbol " + kPluginEntrySymbol + "()",
                   "one MINDGRAPH_PLUGIN(registry) { ... } block in the plugin's sources");
  const int version = reinterpret_cast<int (*)()>(abi)();
  if (version != MINDGRAPH_PLUGIN_ABI)
    return failure("plugin '" + path + "' was built for plugin interface " +
                       std::to_string(version) + ", this mindgraph has " +
                       std::to_string(MINDGRAPH_PLUGIN_ABI),
                   "the plugin rebuilt against this mindgraph");

  // 3. Its registrations, checked as a whole.
  detail::RegistrationStage stage;
  Registry registry(stage);
  try {
    reinterpret_cast<void (*)(Registry&)>(entry)(registry);
  } catch (const std::exception& e) {
    return failure("plugin '" + path + "' failed while registering its types: " + e.what(),
                   "a registration function that does not throw");
  } catch (...) {
    return failure("plugin '" + path +
                       "' failed while registering its types: an exception that is not a "
                       "std::exception",
                   "a registration function that does not throw");
  }
  const auto taken = stage.conflicts();
  if (!taken.empty())
    return failure("plugin '" + path + "' registers names that exist already: " + join(taken),
                   "type names that are not registered yet (nothing of this plugin was added)");
  stage.commit(path);
  LoadResult r;
  r.ok = true;
  r.info = {path, plugin_name_of(path)};
  return r;
}

std::vector<std::string> libraries_near(const fs::path& missing) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path dir = missing.parent_path().empty() ? fs::path(".") : missing.parent_path();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (ec) break;
    const std::string name = entry.path().filename().string();
    if (name.find(".so") != std::string::npos || name.ends_with(".dylib")) out.push_back(name);
  }
  return out;
}

}  // namespace

const PluginInfo& load_plugin(const std::string& path, const SourceLocation& where) {
  std::lock_guard lock(plugin_mutex());
  std::error_code ec;
  const fs::path given(path);
  if (path.empty() || !fs::exists(given, ec) || fs::is_directory(given, ec)) {
    const std::string hint =
        path.empty() ? std::string{}
                     : did_you_mean(given.filename().string(), libraries_near(given));
    throw InputError(Diagnostic{where,
                                path.empty() ? std::string("empty plugin path")
                                             : "plugin file '" + path + "' not found",
                                "the path of a shared library (relative to the file that lists it)",
                                hint});
  }
  const std::string canonical = fs::canonical(given, ec).string();
  const std::string key = ec ? fs::absolute(given).lexically_normal().string() : canonical;

  auto it = results().find(key);
  if (it == results().end()) {
    it = results().emplace(key, open_plugin(key)).first;
    if (it->second.ok) loaded().push_back(it->second.info);
  }
  if (!it->second.ok)
    throw InputError(Diagnostic{where, it->second.message, it->second.expected, {}});
  return it->second.info;
}

std::vector<PluginInfo> loaded_plugins() {
  std::lock_guard lock(plugin_mutex());
  return loaded();
}

}  // namespace mindgraph
