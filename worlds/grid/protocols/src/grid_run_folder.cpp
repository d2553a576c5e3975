// The grid_episodic protocol's run folder (docs/outputs.md): run.json, the training and
// test files, the weights and the checkpoint. RunJob (run_job.cpp) has taken the folder's
// lock and read the checkpoint of a resume; everything the folder holds is written here.
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelets/learning/features.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/folder_run.hpp"
#include "mindgraph/experiment/grid_checkpoint.hpp"
#include "mindgraph/experiment/grid_estimate.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/progress.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_outputs.hpp"
#include "mindgraph/experiment/yaml_json.hpp"
#include "mindgraph/weights_io.hpp"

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
/// The files of a grid_episodic run folder (docs/outputs.md), the checkpoint among them.
const std::vector<std::string>& grid_outputs() {
  static const std::vector<std::string> names = {
      "run.json",         "train.csv",        "train_visits.csv", "train_station_visits.csv",
      "test.csv",         "test_trace.csv",   "train_record.csv", "test_record.csv",
      "weights_last.csv", "weights_best.csv", kCheckpointFile};
  return names;
}

}  // namespace

RunEstimate GridProtocol::estimate(bool training, std::int64_t checkpoint_every) const {
  return estimate_run(s_, world_, static_cast<double>(b_.weights->value.size()), training,
                      checkpoint_every);
}

RunSummary GridProtocol::run_folder(FolderRun& run) {
  const RunRequest& req = run.request;
  Experiment& exp = run.experiment;
  const std::atomic<bool>* stop = run.stop;
  std::optional<Checkpoint>& checkpoint = run.checkpoint;
  std::string checkpoint_file = run.checkpoint_file;
  RunGuard& guard = run.guard;
  const auto elapsed = [&] { return run.elapsed(); };
  const bool evaluating = !req.weights_file.empty();
  GridProtocol& protocol = *this;
  // Checked >= 0 against the protocol's manifest, with the other run: keys.
  const std::int64_t checkpoint_every = exp.run_config().integer("checkpoint_every");
  const Architecture& arch = exp.architecture();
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
    w = read_weights(req.weights_file, static_cast<int>(w.rows()), static_cast<int>(w.cols()),
                     feature_layout_text(*mind, world, b));
    b.weights->touch();
  }

  RunSummary summary;
  summary.name = arch.name;
  summary.seed = s.seed;
  summary.out_dir = req.out_dir.empty() ? default_out_dir(arch.name, s.seed) : req.out_dir;
  const fs::path out(summary.out_dir);
  if (checkpoint_file.empty()) checkpoint_file = checkpoint_path(summary.out_dir);

  // --- the folder: nothing, this run (skip or continue it), or another configuration.
  const RunIdentity identity =
      make_identity(evaluating ? "evaluate" : "run", architecture_json, exp.run_config(),
                    req.record, req.weights_file, arch.plugin_files);
  if (!claim_run_folder(run, grid_outputs(), identity, summary)) return summary;

  try {
    CheckpointHeader header = prepare_run_folder(run, grid_outputs(), architecture_text, summary);
    const double wall_before = checkpoint ? checkpoint->header.wall_seconds : 0.0;

    const std::string command = evaluating ? "evaluate" : "run";
    auto info = run_json(command, arch, s, world, false);
    info["protocol"]["name"] = exp.run_config().protocol;
    if (!recorder.empty()) info["record"] = recorder.test_columns();
    add_identity(info, identity);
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
          header.episodes_done = static_cast<std::int64_t>(record.episodes.size());
          std::ostringstream state(std::ios::binary);
          write_train_record(state, record, recorder.train_episodes(), recorder.train_values());
          write_checkpoint(checkpoint_file,
                           capture_checkpoint(header, *mind, std::move(state).str()));
        };
      }
      TrainRecord resumed;
      if (checkpoint) {
        resumed = decode_train_record(*checkpoint, checkpoint_file);
        hooks.resume_from = &resumed;
        try {
          recorder.restore_train(resumed.recorded_episodes, resumed.recorded_values);
        } catch (const std::invalid_argument& e) {
          throw InputError(
              Diagnostic{{checkpoint_file, 0, 0, {}},
                         std::string("the checkpoint does not fit this run: ") + e.what(),
                         "a checkpoint of this run (delete it to start again)",
                         {}});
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
        throw InputError(
            Diagnostic{{checkpoint_file, 0, 0, {}},
                       std::string("the checkpoint does not fit this run: ") + e.what(),
                       "a checkpoint of this run (delete it to start again)",
                       {}});
      }
      bar.finish();
      write_train_csv((out / "train.csv").string(), train);
      write_train_visits_csv((out / "train_visits.csv").string(), train, world);
      write_train_station_visits_csv((out / "train_station_visits.csv").string(), train, world);
      if (!recorder.empty()) recorder.write_train((out / "train_record.csv").string());
      write_weights((out / "weights_last.csv").string(), b.weights->value);
      write_weights((out / "weights_best.csv").string(), train.best_weights);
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

    summary.tests = static_cast<int>(test.tests.size());
    double drive_sum = 0;
    for (const auto& t : test.tests) {
      if (t.steps == s.test_max_steps) ++summary.tests_survived;
      drive_sum += t.mean_drive;
    }
    summary.mean_test_drive =
        test.tests.empty() ? 0.0 : drive_sum / static_cast<double>(test.tests.size());
    RunEnd end;
    end.train_steps = train.total_steps;
    end.train_wall_seconds = train.wall_seconds;
    end.test_wall_seconds = test.wall_seconds;
    end.episodes_done = static_cast<std::int64_t>(train.episodes.size());
    end.interrupted = train.interrupted || test.interrupted;
    finish_run_folder(run, end, wall_before, checkpoint_file, info, summary);
  } catch (const RunDiverged& e) {
    // run.json says what happened; the training files are not written: their numbers are
    // meaningless past the divergence.
    nlohmann::ordered_json info = run_json(evaluating ? "evaluate" : "run", arch, s, world, false);
    info["protocol"]["name"] = exp.run_config().protocol;
    record_divergence(run, std::move(info), identity, e, summary.out_dir);
    throw;
  } catch (const OutputError& e) {
    throw with_resume_hint(e, evaluating, summary.out_dir, checkpoint_file);
  }
  return summary;
}

}  // namespace mindgraph::experiment
