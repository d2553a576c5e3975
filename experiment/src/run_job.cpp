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
#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/grid/weights_io.hpp"
#include "mindgraph/world_registry.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "mindgraph/experiment/progress.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/run_outputs.hpp"
#include "mindgraph/experiment/run_preview.hpp"
#include "mindgraph/experiment/yaml_json.hpp"

namespace mindgraph::experiment {
namespace {
namespace fs = std::filesystem;

/// The layout of the codelet writing the learner's features, for weight-file messages.
std::string feature_layout_text(const Mind& mind, const grid::GridWorldConfig& world,
                                const Bindings& b) {
  // The layout as the features codelet was built with it: the learner is the writer of the
  // weights, the features codelet the writer of the learner's features.
  const CodeletNode* learner = mind.writer_of(*b.weights);
  const Memory* features = learner != nullptr ? learner->port("features") : nullptr;
  const CodeletNode* node = features != nullptr ? mind.writer_of(*features) : nullptr;
  if (node == nullptr || node->codelet->type_name() != "learning.grid_features") return {};
  const learning::FeatureLayout layout = learning::feature_layout(*node);
  if (layout.size(world) != b.weights->value.cols()) return {};
  return learning::describe(layout, world);
}

nlohmann::ordered_json run_json(const std::string& command, const Architecture& arch,
                                const ProtocolSettings& s, const grid::GridWorldConfig& world,
                                bool completed) {
  nlohmann::ordered_json j;
  j["mindgraph_version"] = MINDGRAPH_VERSION;
  j["command"] = command;
  j["completed"] = completed;
  j["architecture_file"] = arch.file;
  j["experiment"] = arch.name;
  j["model"] = arch.model;
  j["seed"] = s.seed;
  j["protocol"] = {{"episodes", s.episodes},
                   {"max_steps", s.max_steps},
                   {"test_episodes", s.test_episodes},
                   {"test_max_steps", s.test_max_steps}};
  j["world"] = world_json(world);
  j["architecture"] = yaml_to_json(arch.document);
  return j;
}
const char* const kOutputs[] = {
    "run.json",         "train.csv",        "train_visits.csv", "train_station_visits.csv",
    "test.csv",         "test_trace.csv",   "train_record.csv", "test_record.csv",
    "weights_last.csv", "weights_best.csv", kCheckpointFile};

/// "<file>.tmp" of an output file or the checkpoint, left by a run killed while writing it.
void remove_stale_temporaries(const fs::path& out) {
  for (const char* name : kOutputs) {
    std::error_code ec;
    fs::remove(out / (std::string(name) + ".tmp"), ec);
  }
}

/// A folder of another configuration replaced (--force): none of its files may stay behind
/// to mix with the new run's.
void remove_run_files(const fs::path& out) {
  for (const char* name : kOutputs) fs::remove(out / name);
}

/// What a run holds while it writes its folder: the folder's lock, and run.json as first
/// written (a run that fails after that records its error there: docs/sweeps.md, status).
struct RunGuard {
  std::optional<RunLock> lock;
  std::string run_json;
  nlohmann::ordered_json info;
  void hold(const std::string& dir) {
    if (lock) return;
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
};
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

/// The run folder is the grid_episodic protocol's output contract (docs/outputs.md).
GridProtocol& grid_protocol_of(Experiment& exp) {
  if (auto* p = dynamic_cast<GridProtocol*>(&exp.protocol())) return *p;
  if (dynamic_cast<MultiAgentProtocol*>(&exp.protocol()) != nullptr)
    throw InputError(Diagnostic{exp.architecture().locate("run.protocol"),
                                "protocol 'multi_agent' runs with `mindgraph run` only in this "
                                "version (no sweep, evaluate or run estimate)",
                                "mindgraph run FILE [--seed N], once per seed", {}});
  throw InputError(Diagnostic{exp.architecture().locate("run.protocol"),
                              "protocol '" + exp.run_config().protocol +
                                  "' has no run folder writer in this version",
                              "run.protocol: grid_episodic", {}});
}
}  // namespace

RunEstimate estimate_request(const RunRequest& req) {
  Experiment exp(req.architecture, options_of(req));
  const GridProtocol& protocol = grid_protocol_of(exp);
  return estimate_run(protocol.settings(), protocol.world(),
                      static_cast<double>(protocol.bindings().weights->value.size()),
                      req.weights_file.empty(), exp.run_config().integer("checkpoint_every"));
}

RunPreview preview_request(const RunRequest& req) {
  Experiment exp(req.architecture, options_of(req));
  const GridProtocol& protocol = grid_protocol_of(exp);
  RunPreview p;
  p.name = exp.architecture().name;
  p.seed = protocol.settings().seed;
  p.identity = make_identity(req.weights_file.empty() ? "run" : "evaluate",
                             yaml_to_json(exp.architecture().document), exp.run_config(),
                             req.record, req.weights_file);
  p.estimate = estimate_run(protocol.settings(), protocol.world(),
                            static_cast<double>(protocol.bindings().weights->value.size()),
                            req.weights_file.empty(),
                            exp.run_config().integer("checkpoint_every"));
  return p;
}

bool run_completed(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "run.json");
  if (!in) return false;
  const auto json = nlohmann::json::parse(in, nullptr, false);
  return !json.is_discarded() && json.is_object() && json.value("completed", false);
}

namespace {
RunSummary run_in_folder(const RunRequest& request, const std::atomic<bool>* stop,
                         RunGuard& guard) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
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
      throw InputError(Diagnostic{{"--resume", 0, 0, {}}, "evaluate has nothing to resume",
                                  "mindgraph run ... --resume DIR", {}});
    if (!req.out_dir.empty() &&
        fs::path(req.out_dir).lexically_normal() != fs::path(req.resume_dir).lexically_normal())
      throw InputError(Diagnostic{{"--out", 0, 0, {}},
                                  "--out '" + req.out_dir + "' and --resume '" + req.resume_dir +
                                      "' name two folders",
                                  "--resume DIR alone (the run continues in DIR)", {}});
    req.out_dir = req.resume_dir;
    checkpoint_file = checkpoint_path(req.out_dir);
    if (run_completed(req.out_dir)) {
      std::error_code ec;
      fs::remove(checkpoint_file, ec);  // left by a kill between run.json and its removal
      std::ifstream in(fs::path(req.out_dir) / "run.json");
      const auto info = nlohmann::json::parse(in, nullptr, false);
      RunSummary done;
      done.out_dir = req.out_dir;
      done.name = info.value("experiment", std::string{});
      done.seed = info.value("seed", std::uint64_t{0});
      done.train_steps = info.value("train_steps", std::int64_t{0});
      done.completed = true;
      done.already_complete = true;
      return done;
    }
    checkpoint = read_checkpoint(checkpoint_file);
    if (checkpoint) {
      const CheckpointHeader& h = checkpoint->header;
      if (req.architecture.empty()) {
        std::error_code ec;
        req.architecture = fs::exists(h.architecture_file, ec) ? h.architecture_file
                                                               : h.architecture_path;
      }
      if (req.overrides.empty()) req.overrides = h.overrides;
      // The recorded columns are part of the training rows the checkpoint keeps.
      if (req.record.empty()) req.record = h.record;
      if (req.record != h.record)
        throw InputError(Diagnostic{{"--record", 0, 0, {}},
                                    "--record '" + req.record + "' differs from the run's ('" +
                                        h.record + "') in " + checkpoint_file,
                                    "--resume DIR without --record, or the same values", {}});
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
  // Several agents in one world: their own folder layout (docs/multi-agent.md).
  if (auto* agents = dynamic_cast<MultiAgentProtocol*>(&exp.protocol())) {
    if (!req.out_dir.empty()) guard.hold(req.out_dir);
    return run_multi_agent_folder(req, exp, *agents, stop);
  }
  // Checked >= 0 against the protocol's manifest, with the other run: keys.
  const std::int64_t checkpoint_every = exp.run_config().integer("checkpoint_every");
  const Architecture& arch = exp.architecture();
  GridProtocol& protocol = grid_protocol_of(exp);
  const ProtocolSettings s = protocol.settings();
  const nlohmann::ordered_json architecture_json = yaml_to_json(arch.document);
  const std::string architecture_text = architecture_json.dump();
  if (checkpoint)
    check_same_run(checkpoint->header, checkpoint_file, req.architecture, architecture_text, s);

  Mind* mind = &exp.mind();
  const grid::GridWorldConfig& world = protocol.world();
  const Bindings& b = protocol.bindings();
  Recorder& recorder = exp.recorder();
  if (evaluating) {
    Matrix& w = b.weights->value;
    w = grid::read_weights(req.weights_file, static_cast<int>(w.rows()),
                           static_cast<int>(w.cols()), feature_layout_text(*mind, world, b));
    b.weights->touch();
  }

  RunSummary summary;
  summary.name = arch.name;
  summary.seed = s.seed;
  summary.out_dir = req.out_dir.empty() ? default_out_dir(arch.name, s.seed) : req.out_dir;
  const fs::path out(summary.out_dir);
  if (checkpoint_file.empty()) checkpoint_file = checkpoint_path(summary.out_dir);

  // --- identity: the folder holds nothing, this run (skip or continue it), or another
  // configuration (refused unless --force; docs/sweeps.md).
  guard.hold(summary.out_dir);
  const RunIdentity identity = make_identity(evaluating ? "evaluate" : "run", architecture_json,
                                             exp.run_config(), req.record, req.weights_file);
  if (!req.expected_config_hash.empty() && identity.hash != req.expected_config_hash)
    throw InputError(Diagnostic{
        {req.architecture, 0, 0, {}},
        fmt::format("the run planned for '{}' with config_hash {} has config_hash {} now (the "
                    "architecture file or mindgraph changed since the sweep was planned)",
                    summary.out_dir, req.expected_config_hash, identity.hash),
        "the sweep planned again (run the same mindgraph sweep command)",
        {}});
  const FolderVerdict verdict = check_folder(summary.out_dir, identity, req.force);
  if (verdict == FolderVerdict::Skip) {
    summary.completed = true;
    summary.skipped = true;
    return summary;
  }
  if (verdict == FolderVerdict::Replace) remove_run_files(out);

  // --- limits: refuse absurd runs before anything is written.
  const RunEstimate estimate =
      estimate_run(s, world, static_cast<double>(b.weights->value.size()), !evaluating,
                   checkpoint_every);
  check_limits(estimate, req.architecture, summary.out_dir, req.force);
  if (req.progress) fmt::print(stderr, "{} seed {}: {}\n", arch.name, s.seed, describe(estimate));

  try {
  {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out))
      throw OutputError("cannot create the output folder '" + out.string() + "': " +
                            (ec ? ec.message() : std::string("a file of that name exists")),
                        out.string(), ec ? ec.value() : EEXIST);
  }
  remove_stale_temporaries(out);
  if (!checkpoint && !evaluating && req.resume_dir.empty() && req.progress) {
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
  header.settings = s;
  header.checkpoint_every = checkpoint_every;
  const double wall_before = checkpoint ? checkpoint->header.wall_seconds : 0.0;
  if (checkpoint) {
    restore_mind(*checkpoint, checkpoint_file, *mind);
    summary.resumed = true;
  }

  const std::string command = evaluating ? "evaluate" : "run";
  auto info = run_json(command, arch, s, world, false);
  info["protocol"]["name"] = exp.run_config().protocol;
  if (!recorder.empty()) info["record"] = recorder.test_columns();
  info["config_hash"] = identity.hash;
  info["config"] = identity.config;
  write_json((out / "run.json").string(), info);
  guard.run_json = (out / "run.json").string();
  guard.info = info;

  TrainRecord train;
  if (!evaluating) {
    Progress bar("train", req.progress);
    TrainHooks hooks;
    hooks.stop = stop;
    hooks.checkpoint_every = checkpoint_every;
    if (checkpoint_every > 0) {
      hooks.checkpoint = [&](const TrainRecord& record) {
        header.wall_seconds = wall_before + elapsed();
        Checkpoint c = capture_checkpoint(header, *mind, record);
        c.train.recorded_episodes = recorder.train_episodes();
        c.train.recorded_values = recorder.train_values();
        write_checkpoint(checkpoint_file, c);
      };
    }
    if (checkpoint) {
      hooks.resume_from = &checkpoint->train;
      try {
        recorder.restore_train(checkpoint->train.recorded_episodes,
                               checkpoint->train.recorded_values);
      } catch (const std::invalid_argument& e) {
        throw InputError(Diagnostic{{checkpoint_file, 0, 0, {}},
                                    std::string("the checkpoint does not fit this run: ") +
                                        e.what(),
                                    "a checkpoint of this run (delete it to start again)", {}});
      }
    }
    try {
      train = protocol.train(
          s,
          [&](std::int64_t done, std::int64_t total, std::int64_t steps) {
            bar.update(done, total, steps);
          },
          hooks);
    } catch (const std::invalid_argument& e) {
      if (!checkpoint) throw;
      throw InputError(Diagnostic{{checkpoint_file, 0, 0, {}},
                                  std::string("the checkpoint does not fit this run: ") + e.what(),
                                  "a checkpoint of this run (delete it to start again)", {}});
    }
    bar.finish();
    write_train_csv((out / "train.csv").string(), train);
    write_train_visits_csv((out / "train_visits.csv").string(), train, world);
    write_train_station_visits_csv((out / "train_station_visits.csv").string(), train, world);
    if (!recorder.empty()) recorder.write_train((out / "train_record.csv").string());
    grid::write_weights((out / "weights_last.csv").string(), b.weights->value);
    grid::write_weights((out / "weights_best.csv").string(), train.best_weights);
  }
  TestRecord test;
  if (!train.interrupted) {
    AtomicFile trace((out / "test_trace.csv").string());
    std::optional<AtomicFile> record_file;
    if (!recorder.empty()) {
      record_file.emplace((out / "test_record.csv").string());
      recorder.set_test_sink(&*record_file);
    }
    test = protocol.test(s, &trace, stop);
    recorder.flush_test();
    recorder.set_test_sink(nullptr);
    if (!test.interrupted) {
      trace.commit();
      if (record_file) record_file->commit();
      write_test_csv((out / "test.csv").string(), test, world);
    }  // else the temporaries are removed: no test file of a partial test phase
  }

  summary.train_steps = train.total_steps;
  summary.train_seconds = train.wall_seconds;
  summary.steps_per_second =
      train.wall_seconds > 0 ? static_cast<double>(train.total_steps) / train.wall_seconds : 0.0;
  summary.tests = static_cast<int>(test.tests.size());
  double drive_sum = 0;
  for (const auto& t : test.tests) {
    if (t.steps == s.test_max_steps) ++summary.tests_survived;
    drive_sum += t.mean_drive;
  }
  summary.mean_test_drive = test.tests.empty() ? 0.0 : drive_sum / static_cast<double>(test.tests.size());
  summary.interrupted = train.interrupted || test.interrupted;
  summary.completed = !summary.interrupted;
  summary.episodes_done = static_cast<std::int64_t>(train.episodes.size());
  summary.wall_seconds = wall_before + elapsed();

  info["completed"] = summary.completed;
  info["wall_time_s"] = summary.wall_seconds;
  info["train_wall_time_s"] = train.wall_seconds;
  info["test_wall_time_s"] = test.wall_seconds;
  info["train_steps"] = train.total_steps;
  info["steps_per_second"] = summary.steps_per_second;
  if (evaluating) info["weights_file"] = req.weights_file;
  write_json((out / "run.json").string(), info);
  if (summary.completed && !evaluating) {
    // The run's files hold everything now: the checkpoint would only be a stale copy.
    std::error_code ec;
    fs::remove(checkpoint_file, ec);
  }
  } catch (const RunDiverged& e) {
    // run.json says what happened; the training files are not written: their numbers are
    // meaningless past the divergence.
    nlohmann::ordered_json info = run_json(evaluating ? "evaluate" : "run", arch, s, world, false);
    info["diverged"] = {{"phase", e.phase()},
                        {"episode", e.episode()},
                        {"quantity", e.quantity()},
                        {"value", std::isnan(e.value()) ? "nan" : e.value() > 0 ? "inf" : "-inf"},
                        {"message", e.what()}};
    guard.info = info;  // execute_run adds the error to this record, keeping "diverged"
    write_json((out / "run.json").string(), info);
    throw;
  } catch (const OutputError& e) {
    std::error_code ec;
    const bool resumable = !evaluating && fs::exists(checkpoint_file, ec);
    throw OutputError(
        std::string(e.what()) + ". Nothing was left half-written in '" + summary.out_dir +
            "'. " +
            (resumable ? "Once the problem is fixed, mindgraph run --resume " + summary.out_dir +
                             " continues from its last checkpoint"
                       : std::string("No checkpoint was written yet: run the command again once "
                                     "the problem is fixed")),
        e.path(), e.error_number());
  }
  return summary;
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
