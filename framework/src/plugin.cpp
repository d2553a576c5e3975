// Loading a plugin (plugin.hpp) in this process, without a trial load elsewhere: its
// library is opened (once per process) with an empty registry in use, so that anything
// its static initialisers register lands there, where the loader sees it and refuses the
// plugin, instead of in the program's registry. Then the plugin's registration function
// fills a Registry of its own, which is checked as a whole and merged into the registry
// in use, or refused with an InputError.
#include "mindgraph/plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "plugin_book.hpp"

namespace mindgraph {
namespace {

namespace fs = std::filesystem;

using LoadResult = detail::PluginOutcome;

/// A library opened in this process: its handle, or why it cannot be a plugin. Opening
/// is once per process (dlopen runs static initialisers once), registering once per
/// registry.
struct OpenedLibrary {
  void* handle = nullptr;
  std::string message;   // when handle is null
  std::string expected;  // when handle is null
};

std::mutex& open_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, OpenedLibrary>& opened() {
  static auto* o = new std::map<std::string, OpenedLibrary>();
  return *o;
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

const char* dl_error() {
  const char* why = ::dlerror();
  return why != nullptr ? why : "unknown dlopen error";
}

const std::string kRegisterHow =
    "registrations in the plugin's MINDGRAPH_PLUGIN(registry) { registry.add_codelet<T>(); } "
    "function (mindgraph/plugin.hpp)";

OpenedLibrary open_library(const std::string& path) {
  std::lock_guard lock(open_mutex());
  if (auto it = opened().find(path); it != opened().end()) return it->second;
  OpenedLibrary out;
  Registry statics;  // what static initialisers register while the library opens
  {
    RegistryScope catch_statics(statics);
    ::dlerror();
    out.handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  }
  // The library stays loaded for the life of the process, also when it is refused: code
  // of it may be referenced already.
  if (out.handle == nullptr) {
    out.message = "cannot load plugin '" + path + "': " + dl_error();
    out.expected = "a shared library built for this platform and linked to mindgraph";
  } else if (!statics.empty()) {
    out.handle = nullptr;
    out.message = "plugin '" + path + "' registers " + join(statics.names()) +
                  " from static initialisers (into the registry in use while its library "
                  "opens)";
    out.expected = kRegisterHow;
  }
  opened().emplace(path, out);
  return out;
}

LoadResult open_plugin(const std::string& path, Registry& target) {
  // 1. The library, with static registrations caught.
  const OpenedLibrary library = open_library(path);
  if (library.handle == nullptr) return failure(library.message, library.expected);
  void* handle = library.handle;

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

  // 3. Its registrations, checked as a whole and added to `target`, or none of them.
  Registry staged;
  try {
    reinterpret_cast<void (*)(Registry&)>(entry)(staged);
  } catch (const std::exception& e) {
    return failure("plugin '" + path + "' failed while registering its types: " + e.what(),
                   "a registration function that does not throw");
  } catch (...) {
    return failure("plugin '" + path +
                       "' failed while registering its types: an exception that is not a "
                       "std::exception",
                   "a registration function that does not throw");
  }
  try {
    target.merge(staged, path, "plugin '" + path + "'");
  } catch (const InputError& e) {
    return failure(e.diagnostics().empty() ? e.what() : e.diagnostics().front().message,
                   "type names that are not registered yet (nothing of this plugin was "
                   "added)");
  }
  // The codelet types' origin is the plugin's path (`mindgraph codelets` shows it).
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
  Registry& registry = Registry::current();
  detail::PluginBook& book = registry.plugin_book();
  std::lock_guard lock(book.mutex);
  std::error_code ec;
  const fs::path given(path);
  if (path.empty() || !fs::exists(given, ec) || fs::is_directory(given, ec)) {
    const std::string hint = path.empty()
                                 ? std::string{}
                                 : did_you_mean(given.filename().string(), libraries_near(given));
    throw InputError(Diagnostic{
        where,
        path.empty() ? std::string("empty plugin path") : "plugin file '" + path + "' not found",
        "the path of a shared library (relative to the file that lists it)", hint});
  }
  const std::string canonical = fs::canonical(given, ec).string();
  const std::string key = ec ? fs::absolute(given).lexically_normal().string() : canonical;

  auto it = book.outcomes.find(key);
  if (it == book.outcomes.end()) {
    it = book.outcomes.emplace(key, open_plugin(key, registry)).first;
    if (it->second.ok) book.loaded.push_back(it->second.info);
  }
  if (!it->second.ok)
    throw InputError(Diagnostic{where, it->second.message, it->second.expected, {}});
  return it->second.info;
}

std::vector<PluginInfo> loaded_plugins() {
  detail::PluginBook& book = Registry::current().plugin_book();
  std::lock_guard lock(book.mutex);
  return book.loaded;
}

}  // namespace mindgraph
