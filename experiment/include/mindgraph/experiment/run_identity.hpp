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
// version's major.minor (a patch release gives the same results; a minor one may not).
// Not covered: file paths (moving a repository changes nothing), timings, --jobs.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace mindgraph::experiment {

struct RunConfig;

struct RunIdentity {
  /// run.json's "config": {"mindgraph", "command", "protocol", "run", "record"[, "weights"]}.
  nlohmann::ordered_json config;
  /// The resolved architecture: run.json's "architecture".
  nlohmann::ordered_json architecture;
  /// FNV-1a 64 of config and architecture as compact JSON text, 16 hex digits.
  std::string hash;
};

/// "0.1" of "0.1.0": the part of the version that is part of a run's identity.
std::string version_major_minor(const std::string& version);

/// `command`: "run" or "evaluate"; `weights_file`: evaluate's (empty for run). A weights
/// file that cannot be read is left to the run to report (its hash is then of nothing).
RunIdentity make_identity(const std::string& command, const nlohmann::ordered_json& architecture,
                          const RunConfig& run, const std::string& record,
                          const std::string& weights_file);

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
