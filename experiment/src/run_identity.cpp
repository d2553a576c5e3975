#include "mindgraph/experiment/run_identity.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <variant>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/stable_hash.hpp"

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

RunIdentity make_identity(const std::string& command, const nlohmann::ordered_json& architecture,
                          const RunConfig& run, const std::string& record,
                          const std::string& weights_file) {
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
  std::error_code ec;
  if (!fs::exists(file, ec)) return FolderVerdict::Start;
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
  std::ifstream in(file);
  const auto json = nlohmann::ordered_json::parse(in, nullptr, false);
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
  if (differences.empty()) differences = "(the hash differs; the recorded settings do not say why)";
  return refuse(fmt::format("'{}' holds {} run of another configuration (config_hash {} "
                            "there, {} here): {}",
                            dir, a_state, hash, identity.hash, differences),
                expected);
}

}  // namespace mindgraph::experiment
