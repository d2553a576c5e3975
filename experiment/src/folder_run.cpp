// The parts of a run folder that every protocol's writer shares (folder_run.hpp): its lock,
// its identity (skip, continue or replace), the limits, the folder itself, the checkpoint
// header, the tail (the summary's figures and run.json's last fields), and the message of
// an output fault.
#include "mindgraph/experiment/folder_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_identity.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;

void refuse_linked_run_folder(const std::string& dir) {
  // The folder's own name: "out/run/" and "out/run" alike (a trailing separator would make
  // the status below follow the link).
  fs::path p(dir);
  while (!p.empty() && p.filename().empty() && p.has_parent_path() && p != p.parent_path())
    p = p.parent_path();
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) return;
  fs::path target = fs::read_symlink(p, ec);
  if (!ec && target.is_relative()) target = (p.parent_path() / target).lexically_normal();
  Diagnostic d;  // (field by field: GCC 12 warns about the aggregate form)
  d.where.file = dir;
  d.message = "the run folder '" + dir + "' is a symbolic link" +
              (ec ? std::string() : " to '" + target.string() + "'") +
              ", which a run never follows: its files, lock and checkpoint would be written "
              "in the link's target, wherever it points";
  d.expected = ec ? std::string("--out naming a folder (or a name that does not exist yet)")
                  : "--out naming the folder itself (--out " + target.string() +
                        "), or another --out; remove the link if it was not yours";
  throw InputError(std::move(d));
}

void RunGuard::hold(const std::string& dir) {
  if (lock) return;
  refuse_linked_run_folder(dir);
  try {
    lock.emplace(dir);
  } catch (const OutputError& e) {  // the folder cannot be written at all (exit 5)
    throw OutputError(std::string(e.what()) +
                          ". Nothing was written: run the command again once the problem "
                          "is fixed",
                      e.path(), e.error_number());
  }
  if (const auto& dead = lock->stale_owner())
    fmt::print(stderr, "note: {} was locked by {}, which has ended; lock taken over\n", dir,
               dead->describe());
}

void remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& outputs) {
  for (const std::string& name : outputs) {
    std::error_code ec;
    fs::remove(fs::path(dir) / (name + ".tmp"), ec);
  }
}

void remove_run_files(const std::string& dir, const std::vector<std::string>& outputs) {
  for (const std::string& name : outputs) fs::remove(fs::path(dir) / name);
}

bool claim_run_folder(FolderRun& run, const std::vector<std::string>& outputs,
                      const RunIdentity& identity, RunSummary& summary) {
  const RunRequest& req = run.request;
  Experiment& exp = run.experiment;
  const bool evaluating = !req.weights_file.empty();
  // The folder holds nothing, this run (skip or continue it), or another configuration
  // (refused unless --force; docs/sweeps.md).
  run.guard.hold(summary.out_dir);
  if (!req.expected_config_hash.empty() && identity.hash != req.expected_config_hash)
    throw InputError(diagnostic_at(
        req.architecture,
        fmt::format("the run planned for '{}' with config_hash {} has config_hash {} now (the "
                    "architecture file, a plugin's library or mindgraph changed since the "
                    "sweep was planned)",
                    summary.out_dir, req.expected_config_hash, identity.hash),
        "the sweep planned again (run the same mindgraph sweep command)"));
  const FolderVerdict verdict = check_folder(summary.out_dir, identity, req.force);
  if (verdict == FolderVerdict::Skip) {
    summary.completed = true;
    summary.skipped = true;
    return false;
  }
  if (verdict == FolderVerdict::Replace) remove_run_files(summary.out_dir, outputs);

  // Limits: refuse absurd runs before anything is written.
  const RunEstimate estimate =
      exp.protocol().estimate(!evaluating, exp.run_config().integer("checkpoint_every"));
  check_limits(estimate, req.architecture, summary.out_dir, req.force);
  if (req.progress)
    fmt::print(stderr, "{} seed {}: {}\n", exp.architecture().name, exp.protocol().settings().seed,
               describe(estimate));
  return true;
}

CheckpointHeader prepare_run_folder(FolderRun& run, const std::vector<std::string>& outputs,
                                    const std::string& architecture_text, RunSummary& summary) {
  const RunRequest& req = run.request;
  Experiment& exp = run.experiment;
  const bool evaluating = !req.weights_file.empty();
  const fs::path out(summary.out_dir);
  make_output_folder(out.string());
  remove_stale_temporaries(summary.out_dir, outputs);
  const std::string checkpoint_file = checkpoint_path(summary.out_dir);
  if (!run.checkpoint && !evaluating && req.resume_dir.empty() && req.progress) {
    std::error_code ec;
    if (fs::exists(checkpoint_file, ec))
      fmt::print(stderr,
                 "note: {} holds the checkpoint of an interrupted run; this run starts over "
                 "(mindgraph run --resume {} would have continued it)\n",
                 summary.out_dir, summary.out_dir);
  }

  CheckpointHeader header;
  header.mindgraph_version = MINDGRAPH_VERSION;
  header.architecture_file = req.architecture;
  {
    std::error_code ec;
    header.architecture_path = fs::absolute(req.architecture, ec).lexically_normal().string();
  }
  header.overrides = req.overrides;
  header.record = req.record;
  header.architecture_json = architecture_text;
  header.settings = exp.protocol().settings();
  header.checkpoint_every = exp.run_config().integer("checkpoint_every");
  if (run.checkpoint) {
    restore_mind(*run.checkpoint, checkpoint_file, exp.mind());
    summary.resumed = true;
  }
  return header;
}

void record_divergence(FolderRun& run, nlohmann::ordered_json info, const RunIdentity& identity,
                       const RunDiverged& e, const std::string& out_dir) {
  // The run's identity stays in its record: a sweep sees this configuration's folder (and
  // reruns or reports it), not one "written by an older mindgraph".
  add_identity(info, identity);
  info["diverged"] = {{"phase", e.phase()},
                      {"episode", e.episode()},
                      {"quantity", e.quantity()},
                      {"value", std::isnan(e.value()) ? "nan"
                                : e.value() > 0       ? "inf"
                                                      : "-inf"},
                      {"message", e.what()}};
  run.guard.info = info;  // execute_run adds the error to this record, keeping "diverged"
  write_json((fs::path(out_dir) / "run.json").string(), info);
  // A checkpoint would only resume into the same divergence.
  std::error_code ec;
  fs::remove(checkpoint_path(out_dir), ec);
}

void finish_run_folder(FolderRun& run, const RunEnd& end, double wall_before,
                       const std::string& checkpoint_file, nlohmann::ordered_json& info,
                       RunSummary& summary) {
  const bool evaluating = !run.request.weights_file.empty();
  // The held time lies within the training's clock; at most all of it.
  const double held = std::min(run.experiment.held_seconds(Phase::Train), end.train_wall_seconds);
  const double ran = end.train_wall_seconds - held;
  summary.train_steps = end.train_steps;
  summary.train_seconds = ran;
  summary.steps_per_second = ran > 0 ? static_cast<double>(end.train_steps) / ran : 0.0;
  summary.interrupted = end.interrupted;
  summary.completed = !summary.interrupted;
  summary.episodes_done = end.episodes_done;
  summary.wall_seconds = wall_before + run.elapsed();

  info["completed"] = summary.completed;
  info["wall_time_s"] = summary.wall_seconds;
  info["train_wall_time_s"] = end.train_wall_seconds;
  info["test_wall_time_s"] = end.test_wall_seconds;
  info["train_steps"] = end.train_steps;
  info["steps_per_second"] = summary.steps_per_second;
  info["train_held_s"] = held;
  if (evaluating) info["weights_file"] = run.request.weights_file;
  write_json((fs::path(summary.out_dir) / "run.json").string(), info);
  if (summary.completed && !evaluating) {
    // The run's files hold everything now: the checkpoint would only be a stale copy.
    std::error_code ec;
    fs::remove(checkpoint_file, ec);
  }
}

OutputError with_resume_hint(const OutputError& e, bool evaluating, const std::string& out_dir,
                             const std::string& checkpoint_file) {
  std::error_code ec;
  const bool resumable = !evaluating && fs::exists(checkpoint_file, ec);
  return OutputError(
      std::string(e.what()) + ". Nothing was left half-written in '" + out_dir + "'. " +
          (resumable ? "Once the problem is fixed, mindgraph run --resume " + out_dir +
                           " continues from its last checkpoint"
                     : std::string("No checkpoint was written yet: run the command again once "
                                   "the problem is fixed")),
      e.path(), e.error_number());
}

}  // namespace mindgraph::experiment
