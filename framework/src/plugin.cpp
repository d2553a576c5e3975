// Plugin loading (plugin.hpp). A plugin's static registrars run inside dlopen; when one of
// them throws (a duplicate type name), glibc terminates the process: an exception cannot
// cross dlopen. So each plugin is first opened in a forked child, which reports back
// through a pipe what happened (loaded and named, no entry symbol, a registration error,
// a crash); only a plugin that loads cleanly there is opened in this process.
#include "mindgraph/plugin.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

#include "mindgraph/registry.hpp"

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

// --- the child side of the probe --------------------------------------------------------
int g_probe_fd = -1;

void write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void probe_terminate() {
  std::string message = "E";
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      message += x.what();
    } catch (...) {
      message += "an exception that is not a std::exception";
    }
  } else {
    message += "std::terminate was called";
  }
  write_all(g_probe_fd, message);
  ::_exit(3);
}

[[noreturn]] void probe_child(const std::string& path, int fd) {
  g_probe_fd = fd;
  std::set_terminate(probe_terminate);
  CodeletRegistry::global().set_origin(path);
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    write_all(fd, std::string("D") + (why ? why : "unknown dlopen error"));
    ::_exit(4);
  }
  void* entry = ::dlsym(handle, kPluginEntrySymbol);
  if (entry == nullptr) {
    write_all(fd, "S");
    ::_exit(5);
  }
  const char* name = reinterpret_cast<const char* (*)()>(entry)();
  write_all(fd, std::string("O") + (name ? name : ""));
  ::_exit(0);
}

// --- the parent side ----------------------------------------------------------------------
LoadResult failure(std::string message, std::string expected = {}) {
  LoadResult r;
  r.message = std::move(message);
  r.expected = std::move(expected);
  return r;
}

/// Opens `path` in a child process; returns the child's report.
LoadResult probe(const std::string& path) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "pipe2 (plugin probe)");
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(err, std::generic_category(), "fork (plugin probe)");
  }
  if (pid == 0) {
    ::close(fds[0]);
    probe_child(path, fds[1]);
  }
  ::close(fds[1]);
  std::string report;
  char buffer[4096];
  constexpr int kTimeoutMs = 120000;
  bool timed_out = false;
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, kTimeoutMs);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    report.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) return failure("loading plugin '" + path + "' did not finish within 120 s");
  if (report.empty()) {
    if (WIFSIGNALED(status))
      return failure("plugin '" + path + "' crashed while loading (signal " +
                         std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status)) +
                         ")",
                     "a library whose static initialisers do not crash");
    return failure("plugin '" + path + "' ended the process while loading (exit status " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  const char kind = report[0];
  const std::string text = report.substr(1);
  switch (kind) {
    case 'O': {
      LoadResult r;
      r.ok = true;
      r.info = {path, text};
      return r;
    }
    case 'D':
      return failure("cannot load plugin '" + path + "': " + text,
                     "a shared library built for this platform and linked to mindgraph");
    case 'S':
      return failure("plugin '" + path + "' has no entry symbol " + kPluginEntrySymbol + "()",
                     "one MINDGRAPH_PLUGIN(\"name\") line in the plugin's sources");
    case 'E':
      return failure("plugin '" + path + "' failed while registering its types: " + text,
                     "type names that are not registered yet");
    default:
      return failure("plugin '" + path + "': unexpected report from the loading process");
  }
}

/// The real load, in this process, after a clean probe.
LoadResult open_here(const std::string& path) {
  CodeletRegistry::global().set_origin(path);
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  CodeletRegistry::global().set_origin("builtin");
  if (handle == nullptr) {
    const char* why = ::dlerror();
    return failure("cannot load plugin '" + path + "': " + (why ? why : "unknown dlopen error"));
  }
  void* entry = ::dlsym(handle, kPluginEntrySymbol);
  if (entry == nullptr)
    return failure("plugin '" + path + "' has no entry symbol " + kPluginEntrySymbol + "()",
                   "one MINDGRAPH_PLUGIN(\"name\") line in the plugin's sources");
  // The library stays loaded for the life of the process: its types are in the registry.
  const char* name = reinterpret_cast<const char* (*)()>(entry)();
  LoadResult r;
  r.ok = true;
  r.info = {path, name ? name : ""};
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
    LoadResult r = probe(key);
    if (r.ok) r = open_here(key);
    it = results().emplace(key, std::move(r)).first;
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
