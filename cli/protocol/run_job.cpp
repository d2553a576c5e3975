#include "protocol/run_job.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "mindgraph/architecture.hpp"
#include "mindgraph/grid/features.hpp"
#include "mindgraph/grid/weights_io.hpp"
#include "mindgraph/world_registry.hpp"
#include "protocol/atomic_file.hpp"
#include "protocol/grid_protocol.hpp"
#include "protocol/progress.hpp"
#include "protocol/run_outputs.hpp"
#include "protocol/yaml_json.hpp"

namespace mindgraph::protocol {
namespace {
namespace fs = std::filesystem;

const grid::GridWorldConfig& grid_world_of(const Mind& mind, const Architecture& arch) {
  if (const auto* w = mind.find_service<grid::GridWorldConfig>()) return *w;
  throw InputError(Diagnostic{arch.locate("world"),
                              "the grid_episodic run protocol needs a grid world",
                              "world: {type: grid, ...}", {}});
}

/// The layout of the codelet writing the learner's features, for weight-file messages.
std::string feature_layout_text(const Mind& mind, const grid::GridWorldConfig& world,
                                const Bindings& b) {
  for (const auto& node : mind.nodes()) {
    if (node.codelet->type_name() != "learning.grid_features") continue;
    grid::FeatureLayout layout;
    const auto flag = [&](const char* name, bool& out) {
      if (auto it = node.wiring.params.find(name); it != node.wiring.params.end())
        if (auto* v = std::get_if<bool>(&it->second)) out = *v;
    };
    if (auto it = node.wiring.params.find("drive_mode"); it != node.wiring.params.end()) {
      if (auto* v = std::get_if<std::string>(&it->second)) {
        layout.drive = *v != "off";
        layout.absolute_drive = *v == "absolute";
      }
    }
    flag("min_dist", layout.min_dist);
    flag("direction", layout.direction);
    flag("see", layout.see);
    flag("onehot_y", layout.onehot_y);
    flag("onehot_x", layout.onehot_x);
    if (layout.size(world) == b.weights->value.cols()) return grid::describe(layout, world);
  }
  return {};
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
}  // namespace

std::string default_out_dir(const std::string& name, std::uint64_t seed) {
  return fmt::format("results/{}/seed{}", name, seed);
}

RunSummary execute_run(const RunRequest& req, const std::atomic<bool>* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const Architecture arch = load_architecture(req.architecture, req.overrides);
  ProtocolSettings s = settings_from(arch);
  if (req.seed) s.seed = *req.seed;
  if (req.episodes) s.episodes = *req.episodes;
  if (req.max_steps) s.max_steps = *req.max_steps;
  if (req.test_episodes) s.test_episodes = *req.test_episodes;
  if (req.test_max_steps) s.test_max_steps = *req.test_max_steps;
  const bool evaluating = !req.weights_file.empty();

  std::unique_ptr<Mind> mind = build_mind(arch, s.seed);
  const grid::GridWorldConfig& world = grid_world_of(*mind, arch);
  const Bindings b = resolve_bindings(*mind, arch);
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
  fs::create_directories(out);
  const std::string command = evaluating ? "evaluate" : "run";
  auto info = run_json(command, arch, s, world, false);
  write_json((out / "run.json").string(), info);

  GridProtocol protocol(*mind, world, b);
  TrainRecord train;
  if (!evaluating) {
    Progress bar("train", req.progress);
    train = protocol.train(
        s, [&](std::int64_t done, std::int64_t total, std::int64_t steps) { bar.update(done, total, steps); },
        stop);
    bar.finish();
    write_train_csv((out / "train.csv").string(), train);
    write_train_visits_csv((out / "train_visits.csv").string(), train, world);
    write_train_station_visits_csv((out / "train_station_visits.csv").string(), train, world);
    grid::write_weights((out / "weights_last.csv").string(), b.weights->value);
    grid::write_weights((out / "weights_best.csv").string(), train.best_weights);
  }
  TestRecord test;
  if (!train.interrupted) {
    AtomicFile trace((out / "test_trace.csv").string());
    test = protocol.test(s, &trace);
    trace.commit();
    write_test_csv((out / "test.csv").string(), test, world);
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
  summary.completed = !train.interrupted;
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  info["completed"] = summary.completed;
  info["wall_time_s"] = summary.wall_seconds;
  info["train_wall_time_s"] = train.wall_seconds;
  info["test_wall_time_s"] = test.wall_seconds;
  info["train_steps"] = train.total_steps;
  info["steps_per_second"] = summary.steps_per_second;
  if (evaluating) info["weights_file"] = req.weights_file;
  write_json((out / "run.json").string(), info);
  return summary;
}

std::string summary_line(const RunSummary& s) {
  return fmt::format(
      "{} seed {}: {} train steps in {:.1f} s ({:.2f} M steps/s), {}/{} tests survived, mean "
      "test drive {:.3f}{} -> {}",
      s.name, s.seed, s.train_steps, s.train_seconds, s.steps_per_second / 1e6, s.tests_survived,
      s.tests, s.mean_test_drive, s.completed ? "" : " (INCOMPLETE)", s.out_dir);
}

}  // namespace mindgraph::protocol
