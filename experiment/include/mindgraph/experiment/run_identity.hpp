#pragma once
// A run's identity (docs/sweeps.md, "Identity"): everything that determines its result
// files, as canonical JSON and its hash, run.json's `config_hash`. A run or a sweep that
// meets a folder compares hashes: the same hash and a complete run is skipped, another hash
// is refused (no resume, no overwrite across configurations) unless --force.
//
// What the hash covers: the resolved architecture (extends, --set and grid values
// applied), the protocol and every resolved `run:` key (seed, episodes, max_steps, ...)
// except checkpoint_every (checkpoints do not change results), the --record values, the
// command (run or evaluate), the bytes of evaluate's weights file, and the mindgraph
// version's major.minor (a patch release gives the same results; a minor one may not), and
// the code of every plugin the architecture loads: each one's name and the digest of its
// library file (a plugin rebuilt with other code is another configuration).
// Not covered: file paths (moving a repository changes nothing), timings, --jobs.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mindgraph::experiment {

struct RunConfig;

struct RunIdentity {
  /// run.json's "config": {"mindgraph", "command", "protocol", "run", "record"[, "weights"]}.
  nlohmann::ordered_json config;
  /// The resolved architecture: run.json's "architecture".
  nlohmann::ordered_json architecture;
  /// FNV-1a 64 of config and architecture as compact JSON text, 16 hex digits.
  std::string hash;
  /// Not part of the hash: the path of each plugin's library (name -> file), run.json's
  /// "plugin_files", so that `sweep --status` can tell a library rebuilt since the run.
  nlohmann::ordered_json plugin_files = nlohmann::ordered_json::object();
};

/// "0.1" of "0.1.0": the part of the version that is part of a run's identity.
std::string version_major_minor(const std::string& version);

/// `command`: "run" or "evaluate"; `weights_file`: evaluate's (empty for run). A weights
/// file that cannot be read is left to the run to report (its hash is then of nothing).
/// `plugin_files`: the libraries the architecture loads (Architecture::plugin_files); with
/// none, the identity (and its hash) is what it was before plugins were covered.
RunIdentity make_identity(const std::string& command, const nlohmann::ordered_json& architecture,
                          const RunConfig& run, const std::string& record,
                          const std::string& weights_file,
                          const std::vector<std::string>& plugin_files = {});

/// The digest of a plugin library's bytes (16 hex digits), computed once per file and
/// process (the first time it is asked, just after the library was loaded: the code this
/// process runs). "unreadable" when the file cannot be read.
std::string plugin_digest(const std::string& file);

/// The identity's part of run.json: config_hash, config and, when plugins are loaded,
/// plugin_files.
void add_identity(nlohmann::ordered_json& info, const RunIdentity& identity);

/// A plugin of a run folder's run.json whose library has other code now: "plugin 'x'
/// (LIB) has other code now (digest A in the run, B now): it was rebuilt since the run";
/// empty when every plugin is as it was (or run.json names none). `info` is run.json.
std::string changed_plugins(const nlohmann::json& info);

/// What a run may do in its folder, given what is there.
enum class FolderVerdict {
  Start,     // nothing there (no run.json): a new run
  Skip,      // a complete run of the same config_hash: nothing to do
  Continue,  // an interrupted run of the same config_hash: resume it, or start it over
  Replace,   // a run of another configuration, and force: its files go first
};

/// Reads `dir`/run.json. A folder holding another configuration (another config_hash,
/// none, or a run.json that is not mindgraph's) throws InputError naming the folder and
/// what differs, unless `force`. With `force` a complete run of the same hash is Start
/// (run again), not Skip.
FolderVerdict check_folder(const std::string& dir, const RunIdentity& identity, bool force);

/// The differences of two identities ({"config", "architecture"} objects), at most `max`:
/// "run.episodes: 60 there, 30 here; architecture codelets.learner.params.alpha: 0.001
/// there, 0.01 here".
std::string identity_differences(const nlohmann::ordered_json& there,
                                 const nlohmann::ordered_json& here, std::size_t max = 4);

}  // namespace mindgraph::experiment
