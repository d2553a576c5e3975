#include "mindgraph/experiment/run_job.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/folder_run.hpp"
#include "mindgraph/experiment/progress.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/run_preview.hpp"
#include "mindgraph/experiment/yaml_json.hpp"

namespace mindgraph::experiment {
namespace {
namespace fs = std::filesystem;

}  // namespace

std::string default_out_dir(const std::string& name, std::uint64_t seed) {
  return fmt::format("results/{}/seed{}", name, seed);
}

namespace {
/// What the request (the command line) sets of the experiment: --set, --seed, --record and
/// the protocol keys given as flags (--episodes ...), checked against the protocol's
/// manifest like the file's own `run:` values.
ExperimentOptions options_of(const RunRequest& req) {
  ExperimentOptions o;
  o.overrides = req.overrides;
  o.seed = req.seed;
  o.record = req.record;
  o.load = LoadOptions{PluginPolicy::from_environment(req.allow_plugins)};
  o.world = req.world;
  const auto flag = [&](const char* key, const std::optional<std::int64_t>& v) {
    if (v) o.run_values.emplace_back(key, std::to_string(*v));
  };
  flag("episodes", req.episodes);
  flag("max_steps", req.max_steps);
  flag("test_episodes", req.test_episodes);
  flag("test_max_steps", req.test_max_steps);
  // One default for checkpoint_every: the protocol manifest's (kDefaultCheckpointEvery),
  // which a file's run.checkpoint_every replaces and --checkpoint-every replaces again.
  flag("checkpoint_every", req.checkpoint_every);
  return o;
}

}  // namespace

namespace {
/// The protocol's checkpoint interval (0 for a protocol without checkpoints).
std::int64_t checkpoint_every_of(const Experiment& exp) {
  return exp.protocol().manifest().key("checkpoint_every") != nullptr
             ? exp.run_config().integer("checkpoint_every")
             : 0;
}
}  // namespace

RunEstimate estimate_request(const RunRequest& req) {
  Experiment exp(req.architecture, options_of(req));
  return exp.protocol().estimate(req.weights_file.empty(), checkpoint_every_of(exp));
}

RunPreview preview_request(const RunRequest& req) {
  Experiment exp(req.architecture, options_of(req));
  RunPreview p;
  p.name = exp.architecture().name;
  p.seed = exp.protocol().settings().seed;
  p.identity = make_identity(req.weights_file.empty() ? "run" : "evaluate",
                             yaml_to_json(exp.architecture().document), exp.run_config(),
                             req.record, req.weights_file, exp.architecture().plugin_files);
  p.estimate = exp.protocol().estimate(req.weights_file.empty(), checkpoint_every_of(exp));
  return p;
}

namespace {
RunSummary run_in_folder(const RunRequest& request, const std::atomic<bool>* stop,
                         RunGuard& guard) {
  const auto t0 = std::chrono::steady_clock::now();
  RunRequest req = request;
  const bool evaluating = !req.weights_file.empty();
  // One writer per folder, from before anything in it is read until the run ends.
  if (const std::string& dir = req.resume_dir.empty() ? req.out_dir : req.resume_dir; !dir.empty())
    guard.hold(dir);

  // --- resume: the checkpoint says what the run is; the request may only agree with it.
  std::optional<Checkpoint> checkpoint;
  std::string checkpoint_file;
  if (!req.resume_dir.empty()) {
    if (evaluating)
      throw InputError(Diagnostic{{"--resume", 0, 0, {}},
                                  "evaluate has nothing to resume",
                                  "mindgraph run ... --resume DIR",
                                  {}});
    if (!req.out_dir.empty() &&
        fs::path(req.out_dir).lexically_normal() != fs::path(req.resume_dir).lexically_normal())
      throw InputError(Diagnostic{
          {"--out", 0, 0, {}},
          "--out '" + req.out_dir + "' and --resume '" + req.resume_dir + "' name two folders",
          "--resume DIR alone (the run continues in DIR)",
          {}});
    req.out_dir = req.resume_dir;
    checkpoint_file = checkpoint_path(req.out_dir);
    if (const auto info = read_run_json(req.out_dir);
        info && info->is_object() && info->value("completed", false)) {
      std::error_code ec;
      fs::remove(checkpoint_file, ec);  // left by a kill between run.json and its removal
      RunSummary done;
      done.out_dir = req.out_dir;
      done.name = info->value("experiment", std::string{});
      done.seed = info->value("seed", std::uint64_t{0});
      done.train_steps = info->value("train_steps", std::int64_t{0});
      done.completed = true;
      done.already_complete = true;
      return done;
    }
    checkpoint = read_checkpoint(checkpoint_file);
    if (checkpoint) {
      const CheckpointHeader& h = checkpoint->header;
      if (req.architecture.empty()) {
        std::error_code ec;
        req.architecture =
            fs::exists(h.architecture_file, ec) ? h.architecture_file : h.architecture_path;
      }
      if (req.overrides.empty()) req.overrides = h.overrides;
      // The recorded columns are part of the training rows the checkpoint keeps.
      if (req.record.empty()) req.record = h.record;
      if (req.record != h.record)
        throw InputError(Diagnostic{{"--record", 0, 0, {}},
                                    "--record '" + req.record + "' differs from the run's ('" +
                                        h.record + "') in " + checkpoint_file,
                                    "--resume DIR without --record, or the same values",
                                    {}});
      if (!req.seed) req.seed = h.settings.seed;
      if (!req.episodes) req.episodes = h.settings.episodes;
      if (!req.max_steps) req.max_steps = h.settings.max_steps;
      if (!req.test_episodes) req.test_episodes = h.settings.test_episodes;
      if (!req.test_max_steps) req.test_max_steps = h.settings.test_max_steps;
      if (!req.checkpoint_every) req.checkpoint_every = h.checkpoint_every;
    } else if (req.architecture.empty()) {
      throw InputError(Diagnostic{
          {checkpoint_file, 0, 0, {}},
          "nothing to resume: no checkpoint in '" + req.out_dir +
              "' (the run stopped before its first checkpoint, or ran with --checkpoint-every 0)",
          "mindgraph run ARCH [options] --resume " + req.out_dir + " to start it again there",
          {}});
    } else if (req.progress) {
      fmt::print(stderr, "no checkpoint in {}: the run starts from the beginning\n", req.out_dir);
    }
  }
  if (req.architecture.empty())
    throw InputError(Diagnostic{{}, "no architecture file given", "mindgraph run ARCH", {}});
  Experiment exp(req.architecture, options_of(req));
  // Warnings are printed and the run goes on (--quiet silences the progress, not these).
  for (const Diagnostic& w : exp.warnings()) fmt::print(stderr, "{}\n", w.warning_str());
  exp.stop_when(stop);
  // Told before `exp` goes (declared after it, destroyed before it), however the run ends.
  struct Detach {
    const std::function<void(Experiment*)>& observe;
    ~Detach() {
      if (observe) observe(nullptr);
    }
  } detach{req.observe};
  if (req.observe) req.observe(&exp);
  if (req.on_episode) exp.on_episode_end(req.on_episode);
  FolderRun run{req, exp, stop, checkpoint, checkpoint_file, guard, t0};
  return exp.protocol().run_folder(run);
}
}  // namespace

RunSummary execute_run(const RunRequest& request, const std::atomic<bool>* stop) {
  RunGuard guard;
  try {
    return run_in_folder(request, stop, guard);
  } catch (const std::exception& e) {
    // The run had started: its run.json says why it did not finish (sweep --status).
    if (!guard.run_json.empty()) {
      guard.info["error"] = e.what();
      try {
        write_json(guard.run_json, guard.info);
      } catch (const std::exception& also) {
        fmt::print(stderr, "note: the failure could not be recorded in {}: {}\n", guard.run_json,
                   also.what());
      }
    }
    throw;
  }
}

std::string summary_line(const RunSummary& s) {
  if (s.skipped)
    return fmt::format("{} seed {}: complete in {} (same config_hash), skipped", s.name, s.seed,
                       s.out_dir);
  if (s.already_complete)
    return fmt::format("{} seed {}: already complete in {}, nothing to resume", s.name, s.seed,
                       s.out_dir);
  if (s.interrupted)
    return fmt::format(
        "{} seed {}: interrupted after {} training episodes ({} steps); checkpoint and outputs "
        "so far in {} (INCOMPLETE; continue with: mindgraph run --resume {})",
        s.name, s.seed, s.episodes_done, s.train_steps, s.out_dir, s.out_dir);
  return fmt::format(
      "{} seed {}: {} train steps in {:.1f} s ({:.2f} M steps/s), {}/{} tests survived, mean "
      "test drive {:.3f}{} -> {}",
      s.name, s.seed, s.train_steps, s.train_seconds, s.steps_per_second / 1e6, s.tests_survived,
      s.tests, s.mean_test_drive, s.completed ? "" : " (INCOMPLETE)", s.out_dir);
}

}  // namespace mindgraph::experiment
