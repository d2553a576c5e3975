#pragma once
// A sweep's plan (docs/sweeps.md): architectures x grid variants x seeds, expanded into runs,
// each with its folder and config_hash, all computed before any run starts. Planning
// previews every run (a bad file, --set or grid value fails before anything runs), refuses
// two runs that map to one folder, folders of another configuration (unless --force) and
// folders in use, listing every case at once, and sums the runs' estimates. The plan is
// written as OUT/sweep.json, the sweep's index; a Slurm array task reads its run back from
// it (sweep_runner.hpp), so a task runs exactly the request a local sweep runs.
//
// Folders: OUT/NAME/seedN without a grid; OUT/NAME/VARIANT/seedN with one, VARIANT being the
// grid values as "alias=value,alias=value" (alias: the shortest tail of the --set path that
// tells the grid's keys apart, e.g. "alpha"), path-safe, with a short hash when it had to
// be shortened or changed. Duplicates: a seed, file or grid value given twice is dropped
// with a warning, and so is any run whose config_hash equals an earlier run's; two runs of
// different configurations mapping to one folder are refused.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::experiment {

inline constexpr const char* kSweepIndexFile = "sweep.json";

struct GridAxis {
  std::string key;    // a --set path, e.g. codelets.learner.params.alpha
  std::string alias;  // its name in variant labels (plan_sweep sets it), e.g. alpha
  std::vector<std::string> values;
};

/// "KEY=V1,V2[,...]"; commas inside [...], {...} or quotes do not split a value. Bad text:
/// InputError naming --grid.
GridAxis parse_grid_axis(const std::string& text);

/// "42,11,37". Bad text: InputError naming --seeds.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

/// A path component made of [A-Za-z0-9._+=,-] only; when `text` had other characters or
/// was longer than 64, a shortened form ending in "-" and 8 hex digits of its hash.
std::string path_safe_label(const std::string& text);

struct SweepSpec {
  std::vector<std::string> architectures;
  std::vector<std::uint64_t> seeds;
  std::vector<GridAxis> grid;
  std::string out;
  RunRequest base;  // the protocol flags, --set, --record, --checkpoint-every, --force
};

struct PlannedRun {
  std::size_t index = 0;
  std::string experiment;                                   // the architecture's name
  std::string architecture;                                 // absolute path
  std::string variant;                                      // label; empty without a grid
  std::vector<std::pair<std::string, std::string>> values;  // (grid key, value)
  std::uint64_t seed = 0;
  std::string folder;  // relative to the sweep folder, '/'-separated
  std::string config_hash;
  RunRequest request;     // out_dir: the sweep folder / folder
  bool complete = false;  // its folder holds it, complete (planning time)
};

struct SweepPlan {
  std::string out;
  std::vector<GridAxis> grid;
  std::vector<std::uint64_t> seeds;
  std::vector<PlannedRun> runs;
  std::string plan_hash;                     // of every run's folder and config_hash
  std::vector<std::string> warnings;         // duplicates dropped
  RunEstimate total;                         // of the runs not complete yet
  std::vector<std::size_t> pending() const;  // indices of the runs not complete
};

/// See the top of this file. Throws InputError (exit 2) before anything is written.
SweepPlan plan_sweep(const SweepSpec& spec);

/// The plan as lines: "  3 EXP04/alpha=0.001/seed42  config_hash 1f2e...  to run".
std::string plan_text(const SweepPlan& plan);

/// sweep.json's object (docs/outputs.md) and the file, written atomically into plan.out.
nlohmann::ordered_json sweep_index(const SweepPlan& plan);
void write_sweep_index(const SweepPlan& plan);

/// The plan in `out`/sweep.json (runs and their requests; `complete` not set). Missing or
/// malformed: InputError naming the file.
SweepPlan read_sweep_index(const std::string& out);

/// The request that runs `run` now: its folder's checkpoint is resumed when the folder
/// holds this run interrupted (same config_hash).
RunRequest execution_request(const PlannedRun& run);

}  // namespace mindgraph::experiment
