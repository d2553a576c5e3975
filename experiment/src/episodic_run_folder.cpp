// The `episodic` protocol's run folder (docs/outputs.md, "Any world"): run.json, train.csv
// and test.csv (the EpisodeTables), test_trace.csv, the recorded memories, the weights when
// `weights` is bound, and the checkpoint. The shared steps (lock, identity, limits, the
// folder, the checkpoint header) are folder_run.cpp's.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/episodic_protocol.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/folder_run.hpp"
#include "mindgraph/experiment/progress.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/yaml_json.hpp"
#include "mindgraph/weights_io.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::experiment {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string>& episodic_outputs() {
  static const std::vector<std::string> names = {
      "run.json",         "train.csv",       "test.csv",         "test_trace.csv",
      "train_record.csv", "test_record.csv", "weights_last.csv", "weights_best.csv",
      "test_world.csv",   kCheckpointFile};
  return names;
}

/// The table as CSV: integers (counts, flags, indices) without a decimal point, the rest
/// with the shortest text that reads back to the same double.
void write_table(const std::string& path, const EpisodeTable& table) {
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    text += (c > 0 ? "," : "") + table.columns[c];
  text += '\n';
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const double v = table.at(r, c);
      if (c > 0) text += ',';
      if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15)
        fmt::format_to(std::back_inserter(text), "{}", static_cast<std::int64_t>(v));
      else
        fmt::format_to(std::back_inserter(text), "{}", v);
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

nlohmann::ordered_json run_json(const std::string& command, const Experiment& exp,
                                const EpisodicProtocol& p, bool completed) {
  const Architecture& arch = exp.architecture();
  const ProtocolSettings& s = p.settings();
  nlohmann::ordered_json j;
  j["mindgraph_version"] = MINDGRAPH_VERSION;
  j["command"] = command;
  j["completed"] = completed;
  j["architecture_file"] = arch.file;
  j["experiment"] = arch.name;
  j["model"] = arch.model;
  j["seed"] = s.seed;
  j["protocol"] = {{"name", "episodic"},
                   {"episodes", s.episodes},
                   {"max_steps", s.max_steps},
                   {"test_episodes", s.test_episodes},
                   {"test_max_steps", s.test_max_steps}};
  nlohmann::ordered_json world = p.describe_world();
  const YAML::Node section = section_of(arch, "world");
  if (section && section.IsMap() && section["type"] && section["type"].IsScalar())
    if (const WorldType* type = WorldRegistry::current().find(section["type"].Scalar()))
      if (type->describe) world["config"] = yaml_to_json(type->describe(exp.mind()));
  j["world"] = std::move(world);
  j["architecture"] = yaml_to_json(arch.document);
  return j;
}

[[noreturn]] void checkpoint_misfit(const std::string& path, const std::string& what) {
  throw InputError(diagnostic_at(path, "the checkpoint does not fit this run: " + what,
                                 "a checkpoint of this run (delete it to start again)"));
}

}  // namespace

RunSummary EpisodicProtocol::run_folder(FolderRun& run) {
  const RunRequest& req = run.request;
  Experiment& exp = run.experiment;
  const bool evaluating = !req.weights_file.empty();
  const Architecture& arch = exp.architecture();
  const ProtocolSettings& s = s_;
  const std::int64_t checkpoint_every = exp.run_config().integer("checkpoint_every");
  const nlohmann::ordered_json architecture_json = yaml_to_json(arch.document);
  const std::string architecture_text = architecture_json.dump();
  if (run.checkpoint)
    check_same_run(run.checkpoint->header, run.checkpoint_file, req.architecture, architecture_text,
                   s);
  if (evaluating) {
    if (weights_ == nullptr)
      throw InputError(Diagnostic{arch.locate("run"),
                                  "evaluate loads weights into the `weights` role, which this "
                                  "file does not bind",
                                  "run: {bindings: {weights: MEMORY}} naming the learner's "
                                  "weights",
                                  {}});
    Matrix& w = weights_->value;
    w = read_weights(req.weights_file, static_cast<int>(w.rows()), static_cast<int>(w.cols()), {});
    weights_->touch();
  }

  RunSummary summary;
  summary.name = arch.name;
  summary.seed = s.seed;
  summary.out_dir = req.out_dir.empty() ? default_out_dir(arch.name, s.seed) : req.out_dir;
  const fs::path out(summary.out_dir);
  const std::string checkpoint_file = checkpoint_path(summary.out_dir);
  const RunIdentity identity =
      make_identity(evaluating ? "evaluate" : "run", architecture_json, exp.run_config(),
                    req.record, req.weights_file, arch.plugin_files);
  if (!claim_run_folder(run, episodic_outputs(), identity, summary)) return summary;

  Recorder& recorder = exp.recorder();
  const std::string command = evaluating ? "evaluate" : "run";
  try {
    CheckpointHeader header =
        prepare_run_folder(run, episodic_outputs(), architecture_text, summary);
    const double wall_before = run.checkpoint ? run.checkpoint->header.wall_seconds : 0.0;
    auto info = run_json(command, exp, *this, false);
    if (!recorder.empty()) info["record"] = recorder.test_columns();
    add_identity(info, identity);
    write_json((out / "run.json").string(), info);
    run.guard.run_json = (out / "run.json").string();
    run.guard.info = info;

    // --- training, checkpointed every `checkpoint_every` episodes (and at the start).
    bool interrupted = false;
    if (!evaluating) {
      Progress bar("train", req.progress);
      PhaseHooks<EpisodicTrainRecord> hooks;
      hooks.stop = run.stop;
      hooks.checkpoint_every = checkpoint_every;
      if (checkpoint_every > 0)
        hooks.checkpoint = [&](const EpisodicTrainRecord& record) {
          header.wall_seconds = wall_before + run.elapsed();
          header.episodes_done = static_cast<std::int64_t>(record.episodes.rows());
          train_.recorded_episodes = recorder.train_episodes();
          train_.recorded_values = recorder.train_values();
          std::ostringstream state(std::ios::binary);
          save_state(state);
          write_checkpoint(checkpoint_file,
                           capture_checkpoint(header, exp.mind(), std::move(state).str()));
        };
      EpisodicTrainRecord resumed;
      if (run.checkpoint) {
        try {
          std::istringstream state(run.checkpoint->protocol_state, std::ios::binary);
          resumed = read_record(state);
          if (state.peek() != std::char_traits<char>::eof())
            checkpoint_misfit(checkpoint_file, "bytes left over after the protocol's record");
          recorder.restore_train(resumed.recorded_episodes, resumed.recorded_values);
        } catch (const InputError&) {
          throw;
        } catch (const std::exception& e) {
          checkpoint_misfit(checkpoint_file, e.what());
        }
        hooks.resume_from = &resumed;
      }
      set_train_world_sample(true);
      try {
        EpisodicDriver::train(
            *this, s,
            [&](std::int64_t done, std::int64_t total, std::int64_t steps) {
              bar.update(done, total, steps);
            },
            hooks);
      } catch (const std::invalid_argument& e) {
        if (!run.checkpoint) throw;
        checkpoint_misfit(checkpoint_file, e.what());
      }
      interrupted = train_.interrupted;
      bar.finish();
      write_table((out / "train.csv").string(), train_.episodes);
      if (!recorder.empty()) recorder.write_train((out / "train_record.csv").string());
      if (!train_.world_rows.empty()) {
        // The sampled training episodes' world state (the arena's pose, rays, fill).
        EpisodeTable rows;
        rows.columns = {"episode", "step"};
        for (std::string& c : world_trace_columns(world_)) rows.columns.push_back(std::move(c));
        rows.values = train_.world_rows;
        write_table((out / "train_world.csv").string(), rows);
      }
      if (weights_ != nullptr) {
        write_weights((out / "weights_last.csv").string(), weights_->value);
        write_weights((out / "weights_best.csv").string(), train_.best_weights);
      }
    } else {
      skip_training();
    }

    // --- test.
    bool test_interrupted = false;
    if (!interrupted) {
      AtomicFile trace((out / "test_trace.csv").string());
      // The world's own state per test step (the arena's pose, rays, patches' fill).
      std::optional<AtomicFile> world_file;
      if (!world_.trace_fields().empty()) {
        world_file.emplace((out / "test_world.csv").string());
        set_world_trace(&*world_file);
      }
      std::optional<AtomicFile> record_file;
      if (!recorder.empty()) {
        record_file.emplace((out / "test_record.csv").string());
        recorder.set_test_sink(&*record_file);
      }
      test_interrupted = EpisodicDriver::test(*this, s, &trace, run.stop);
      recorder.flush_test();
      recorder.set_test_sink(nullptr);
      set_world_trace(nullptr);
      if (!test_interrupted) {
        trace.commit();
        if (world_file) world_file->commit();
        if (record_file) record_file->commit();
        write_table((out / "test.csv").string(), test_);
      }
    }

    summary.tests = static_cast<int>(test_.rows());
    double drive_sum = 0;
    for (std::size_t r = 0; r < test_.rows(); ++r) {
      if (test_.at(r, 4) == 0.0) ++summary.tests_survived;  // did not die
      drive_sum += test_.at(r, 6);
    }
    summary.mean_test_drive =
        test_.rows() > 0 ? drive_sum / static_cast<double>(test_.rows()) : 0.0;
    RunEnd end;
    end.train_steps = train_.total_steps;
    end.train_wall_seconds = train_.wall_seconds;
    end.test_wall_seconds = test_wall_seconds_;
    end.episodes_done = static_cast<std::int64_t>(train_.episodes.rows());
    end.interrupted = interrupted || test_interrupted;
    finish_run_folder(run, end, wall_before, checkpoint_file, info, summary);
  } catch (const RunDiverged& e) {
    record_divergence(run, run_json(command, exp, *this, false), identity, e, summary.out_dir);
    throw;
  } catch (const OutputError& e) {
    throw with_resume_hint(e, evaluating, summary.out_dir, checkpoint_file);
  }
  return summary;
}

}  // namespace mindgraph::experiment
