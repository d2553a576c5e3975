#include "mindgraph/experiment/run_identity.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <variant>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/experiment/stable_hash.hpp"
#include "mindgraph/plugin.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;

std::string version_major_minor(const std::string& version) {
  const auto first = version.find('.');
  if (first == std::string::npos) return version;
  return version.substr(0, version.find('.', first + 1));
}

namespace {

nlohmann::ordered_json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

/// The hash of a weight file's bytes. Only a regular file of a sane size is read (not
/// /dev/zero, not a FIFO): anything else is refused by the weight reader, which names it.
std::string file_digest(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > (64u << 20) || ec)
    return hex_digest(fnv1a64("unreadable:" + path));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return hex_digest(fnv1a64(bytes));
}

nlohmann::ordered_json identity_object(const nlohmann::ordered_json& config,
                                       const nlohmann::ordered_json& architecture) {
  nlohmann::ordered_json j;
  j["config"] = config;
  j["architecture"] = architecture;
  return j;
}

/// "/architecture/codelets/learner/params/alpha" -> "architecture codelets.learner.params.alpha";
/// "/config/run/episodes" -> "run.episodes".
std::string readable_path(std::string pointer) {
  std::string prefix;
  if (pointer.rfind("/config/", 0) == 0) {
    pointer = pointer.substr(8);
  } else if (pointer.rfind("/architecture", 0) == 0) {
    prefix = "architecture ";
    pointer = pointer.size() > 13 ? pointer.substr(14) : "";
  } else if (!pointer.empty() && pointer[0] == '/') {
    pointer = pointer.substr(1);
  }
  std::string out;
  for (std::size_t i = 0; i < pointer.size(); ++i) {
    if (pointer[i] == '/') {
      out += '.';
    } else if (pointer[i] == '~' && i + 1 < pointer.size()) {
      out += pointer[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      out += pointer[i];
    }
  }
  return prefix + (out.empty() ? "(whole)" : out);
}

std::string short_value(const nlohmann::ordered_json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

}  // namespace

namespace {
/// The digest of a library's bytes now (not cached).
std::string digest_now(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec) || ec) return "unreadable";
  std::ifstream in(file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in.eof() && in.fail()) return "unreadable";
  return hex_digest(fnv1a64(bytes));
}

std::string canonical_text(const std::string& file) {
  std::error_code ec;
  const fs::path c = fs::canonical(file, ec);
  return ec ? fs::absolute(file, ec).lexically_normal().string() : c.string();
}

/// The plugin's name as the loader knows it (libcuriosity.so -> curiosity).
std::string plugin_name(const std::string& canonical) {
  for (const PluginInfo& p : loaded_plugins())
    if (p.path == canonical) return p.name;
  std::string stem = fs::path(canonical).stem().string();
  if (stem.rfind("lib", 0) == 0 && stem.size() > 3) stem = stem.substr(3);
  return stem;
}
}  // namespace

std::string plugin_digest(const std::string& file) {
  // A library is loaded once per process: its code is what the file held then, whatever
  // the file holds later (a rebuild during a sweep). The first digest stands for it.
  static std::mutex mutex;
  static std::map<std::string, std::string> digests;
  const std::string key = canonical_text(file);
  std::lock_guard lock(mutex);
  if (const auto it = digests.find(key); it != digests.end()) return it->second;
  return digests.emplace(key, digest_now(key)).first->second;
}

void add_identity(nlohmann::ordered_json& info, const RunIdentity& identity) {
  info["config_hash"] = identity.hash;
  info["config"] = identity.config;
  if (!identity.plugin_files.empty()) info["plugin_files"] = identity.plugin_files;
}

std::string changed_plugins(const nlohmann::json& info) {
  const auto config = info.find("config");
  const auto files = info.find("plugin_files");
  if (config == info.end() || !config->is_object() || files == info.end() || !files->is_object())
    return {};
  const auto plugins = config->find("plugins");
  if (plugins == config->end() || !plugins->is_array()) return {};
  std::string out;
  for (const auto& p : *plugins) {
    if (!p.is_object()) continue;
    const std::string name = p.value("name", std::string{});
    const std::string then = p.value("digest", std::string{});
    const auto file = files->find(name);
    if (file == files->end() || !file->is_string()) continue;
    const std::string now = digest_now(file->get<std::string>());
    if (now == then) continue;
    if (!out.empty()) out += "; ";
    out += fmt::format(
        "plugin '{}' ({}) has other code now (digest {} in the run, {} now): "
        "it was rebuilt since the run",
        name, file->get<std::string>(), then, now);
  }
  return out;
}

RunIdentity make_identity(const std::string& command, const nlohmann::ordered_json& architecture,
                          const RunConfig& run, const std::string& record,
                          const std::string& weights_file,
                          const std::vector<std::string>& plugin_files) {
  RunIdentity id;
  id.config["mindgraph"] = version_major_minor(MINDGRAPH_VERSION);
  id.config["command"] = command;
  id.config["protocol"] = run.protocol;
  auto values = nlohmann::ordered_json::object();
  for (const auto& [key, value] : run.values)  // a std::map: sorted, so canonical
    if (key != "checkpoint_every") values[key] = value_json(value);
  id.config["run"] = std::move(values);
  id.config["record"] = record;
  if (!weights_file.empty()) id.config["weights"] = file_digest(weights_file);
  if (!plugin_files.empty()) {
    auto plugins = nlohmann::ordered_json::array();
    for (const std::string& file : plugin_files) {
      const std::string canonical = canonical_text(file);
      const std::string name = plugin_name(canonical);
      plugins.push_back({{"name", name}, {"digest", plugin_digest(canonical)}});
      id.plugin_files[name] = canonical;
    }
    id.config["plugins"] = std::move(plugins);
  }
  id.architecture = architecture;
  id.hash = hex_digest(fnv1a64(identity_object(id.config, id.architecture).dump()));
  return id;
}

std::string identity_differences(const nlohmann::ordered_json& there,
                                 const nlohmann::ordered_json& here, std::size_t max) {
  const auto patch = nlohmann::ordered_json::diff(there, here);
  std::string out;
  std::size_t shown = 0;
  for (const auto& op : patch) {
    if (shown == max) {
      out += fmt::format("; and {} more", patch.size() - shown);
      break;
    }
    const std::string path = op.value("path", std::string{});
    const std::string kind = op.value("op", std::string{});
    const nlohmann::ordered_json::json_pointer pointer(path);
    std::string was = "absent", now = "absent";
    if (kind != "add" && there.contains(pointer)) was = short_value(there.at(pointer));
    if (kind != "remove" && here.contains(pointer)) now = short_value(here.at(pointer));
    if (!out.empty()) out += "; ";
    out += fmt::format("{}: {} there, {} here", readable_path(path), was, now);
    ++shown;
  }
  return out;
}

FolderVerdict check_folder(const std::string& dir, const RunIdentity& identity, bool force) {
  const fs::path file = fs::path(dir) / "run.json";
  const RunFileRead run_json = look_and_read_run_file(file);
  if (run_json.missing()) return FolderVerdict::Start;
  const auto refuse = [&](const std::string& what, const std::string& expected) {
    if (force) return FolderVerdict::Replace;
    Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form here)
    d.where.file = file.string();
    d.message = what;
    d.expected = expected;
    throw InputError(std::move(d));
  };
  const std::string expected =
      "the settings of that run (it is then skipped, or continued from its checkpoint), "
      "another --out, or --force to replace it";
  if (!run_json.bytes)
    return refuse("'" + dir + "' holds a run.json that is " + run_json.reason, expected);
  const auto json = nlohmann::ordered_json::parse(*run_json.bytes, nullptr, false);
  if (json.is_discarded() || !json.is_object())
    return refuse("'" + dir + "' holds a run.json that is not mindgraph's (not a JSON object)",
                  expected);
  const bool completed = json.value("completed", false);
  const std::string state = completed ? "complete" : "interrupted";
  const std::string a_state = completed ? "a complete" : "an interrupted";
  const std::string hash = json.value("config_hash", std::string{});
  if (hash.empty())
    return refuse("'" + dir + "' holds " + a_state +
                      " run without a config_hash (written by an older mindgraph): it cannot "
                      "be told apart from another configuration",
                  expected);
  if (hash == identity.hash) {
    if (completed) return force ? FolderVerdict::Start : FolderVerdict::Skip;
    return FolderVerdict::Continue;
  }
  const auto there = identity_object(json.value("config", nlohmann::ordered_json::object()),
                                     json.value("architecture", nlohmann::ordered_json{}));
  const std::string their_command = there["config"].value("command", std::string{});
  const std::string our_command = identity.config.value("command", std::string{});
  if (their_command == "run" && our_command == "evaluate")
    return refuse("'" + dir + "' holds a training run (mindgraph run, " + state +
                      "): evaluate --out into it would mix its files with the run's",
                  "another --out, or --force to replace the training run");
  std::string differences =
      identity_differences(there, identity_object(identity.config, identity.architecture));
  // A plugin rebuilt with other code: said in words (the digests alone say little).
  const auto plugin_digests = [](const nlohmann::ordered_json& config) {
    std::map<std::string, std::string> out;
    if (const auto p = config.find("plugins"); p != config.end() && p->is_array())
      for (const auto& e : *p)
        if (e.is_object()) out[e.value("name", std::string{})] = e.value("digest", std::string{});
    return out;
  };
  const auto was = plugin_digests(there["config"]);
  for (const auto& [name, digest] : plugin_digests(identity.config))
    if (const auto it = was.find(name); it != was.end() && it->second != digest)
      differences = fmt::format(
                        "plugin '{}' has other code (its library's digest is {} there, "
                        "{} here: it was rebuilt since that run, whose results are of "
                        "the old code); ",
                        name, it->second, digest) +
                    differences;
  if (differences.empty()) differences = "(the hash differs; the recorded settings do not say why)";
  return refuse(fmt::format("'{}' holds {} run of another configuration (config_hash {} "
                            "there, {} here): {}",
                            dir, a_state, hash, identity.hash, differences),
                expected);
}

}  // namespace mindgraph::experiment
