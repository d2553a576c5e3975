// The run folder of a multi-agent run (docs/outputs.md, "Several agents"): the
// single-agent contract per agent under agents/<name>/, interactions.csv, run.json.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/folder_run.hpp"
#include "mindgraph/experiment/grid_estimate.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/experiment/run_outputs.hpp"
#include "mindgraph/experiment/yaml_json.hpp"
#include "mindgraph/weights_io.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;

namespace {
void make_dir(const fs::path& dir) { make_output_folder(dir.string()); }

void write_interactions(const std::string& path, const MultiAgentProtocol& p) {
  const auto& agents = p.agents();
  const std::size_t n = agents.size();
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "phase,episode,station,contested_steps,encounters");
  for (const Agent& a : agents) fmt::format_to(std::back_inserter(b), ",held_{}", a.spec.name);
  for (const Agent& a : agents) fmt::format_to(std::back_inserter(b), ",denied_{}", a.spec.name);
  b.push_back('\n');
  for (const InteractionRow& r : p.interactions())
    for (std::size_t j = 0; j < r.contested.size(); ++j) {
      fmt::format_to(std::back_inserter(b), "{},{},{},{},{}", phase_name(r.phase), r.episode,
                     p.world().stations[j].name, r.contested[j], r.encounters);
      for (std::size_t i = 0; i < n; ++i)
        fmt::format_to(std::back_inserter(b), ",{}", r.held[j * n + i]);
      for (std::size_t i = 0; i < n; ++i)
        fmt::format_to(std::back_inserter(b), ",{}", r.denied[j * n + i]);
      b.push_back('\n');
    }
  write_file_atomically(path, std::string_view(b.data(), b.size()));
}
}  // namespace

RunEstimate estimate_multi_agent_run(const MultiAgentProtocol& p) {
  RunEstimate e;
  const ProtocolSettings& s = p.settings();
  for (const Agent& a : p.agents()) {
    const RunEstimate one =
        estimate_run(s, *a.world, static_cast<double>(a.b.weights->value.size()), true, 0);
    e.steps += one.steps;
    e.disk_bytes += one.disk_bytes;
    e.memory_bytes += one.memory_bytes;
  }
  // interactions.csv and its rows in memory: per episode of both phases, per station, the
  // contested, held and denied counts (a number up to 20 characters, or 8 bytes, each).
  const double rows = static_cast<double>(s.episodes) + static_cast<double>(s.test_episodes);
  const double stations = static_cast<double>(p.world().stations.size());
  const double numbers = stations * (1 + 2 * static_cast<double>(p.agents().size()));
  e.disk_bytes += rows * (stations * 40 + numbers * 21);
  e.memory_bytes += rows * (160 + numbers * 8);
  e.seconds = e.steps / kEstimatedStepsPerSecond;
  return e;
}

/// The files of each agent's folder, agents/<name>/ (docs/outputs.md).
const std::vector<std::string> kAgentFiles = {
    "train.csv", "train_visits.csv", "train_station_visits.csv",
    "test.csv",  "weights_last.csv", "weights_best.csv"};

void write_multi_agent_outputs(const std::string& dir, const std::string& /*name*/,
                               const MultiAgentProtocol& p, double /*wall_seconds*/) {
  const fs::path out(dir);
  for (const Agent& a : p.agents()) {
    const fs::path d = out / "agents" / a.spec.name;
    make_dir(d);
    write_train_csv((d / "train.csv").string(), a.train);
    write_train_visits_csv((d / "train_visits.csv").string(), a.train, *a.world);
    write_train_station_visits_csv((d / "train_station_visits.csv").string(), a.train, *a.world);
    write_test_csv((d / "test.csv").string(), a.test, *a.world);
    write_weights((d / "weights_last.csv").string(), a.b.weights->value);
    write_weights((d / "weights_best.csv").string(), a.train.best_weights);
  }
  write_interactions((out / "interactions.csv").string(), p);
}

RunSummary MultiAgentProtocol::run_folder(FolderRun& run) {
  const RunRequest& req = run.request;
  Experiment& exp = run.experiment;
  MultiAgentProtocol& p = *this;
  const std::atomic<bool>* stop = run.stop;
  if (!req.out_dir.empty()) run.guard.hold(req.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const Architecture& arch = exp.architecture();
  if (!req.weights_file.empty() || !req.resume_dir.empty())
    throw InputError(Diagnostic{arch.locate("run.protocol"),
                                "protocol multi_agent has no evaluate and no --resume in this "
                                "version",
                                "mindgraph run FILE (training and test in one go)",
                                {}});
  const ProtocolSettings& s = p.settings();
  RunSummary summary;
  summary.name = arch.name;
  summary.seed = s.seed;
  summary.out_dir = req.out_dir.empty() ? default_out_dir(arch.name, s.seed) : req.out_dir;
  // Limits, as for a single agent: an absurd run is refused before anything is written.
  check_limits(estimate_multi_agent_run(p), req.architecture, summary.out_dir, req.force);
  const fs::path out(summary.out_dir);
  make_dir(out);

  nlohmann::ordered_json info;
  info["mindgraph_version"] = MINDGRAPH_VERSION;
  info["command"] = "run";
  info["completed"] = false;
  info["architecture_file"] = arch.file;
  info["experiment"] = arch.name;
  info["seed"] = s.seed;
  info["protocol"] = {{"name", "multi_agent"},
                      {"episodes", s.episodes},
                      {"max_steps", s.max_steps},
                      {"test_episodes", s.test_episodes},
                      {"test_max_steps", s.test_max_steps}};
  info["world"] = world_json(p.world());
  auto capacity = nlohmann::ordered_json::object();
  for (std::size_t j = 0; j < p.world().stations.size(); ++j)
    capacity[p.world().stations[j].name] = p.rules().station_capacity[j];
  info["station_capacity"] = capacity;
  auto agents = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < p.agents().size(); ++i) {
    const Agent& a = p.agents()[i];
    agents.push_back({{"name", a.spec.name},
                      {"architecture_file", a.arch.file},
                      {"experiment", a.arch.name},
                      {"model", a.arch.model},
                      {"seed", agent_seed(s.seed, i, a.spec.seed_offset)},
                      {"metabolism", a.world->needs.front().decay},
                      {"homeostasis", a.world->needs.front().homeostasis},
                      {"folder", "agents/" + a.spec.name}});
  }
  info["agents"] = agents;
  info["architecture"] = yaml_to_json(arch.document);
  // The run's identity: the experiment file and every agent's resolved architecture (an
  // agent's file is a load of its own, which the experiment's document only names).
  nlohmann::ordered_json resolved;
  resolved["experiment"] = info["architecture"];
  resolved["agents"] = nlohmann::ordered_json::array();
  for (const Agent& a : p.agents()) resolved["agents"].push_back(yaml_to_json(a.arch.document));
  std::vector<std::string> plugin_files = arch.plugin_files;  // the agents' too, once each
  for (const Agent& a : p.agents())
    for (const std::string& f : a.arch.plugin_files)
      if (std::find(plugin_files.begin(), plugin_files.end(), f) == plugin_files.end())
        plugin_files.push_back(f);
  const RunIdentity identity =
      make_identity("run", resolved, exp.run_config(), req.record, "", plugin_files);
  add_identity(info, identity);
  write_json((out / "run.json").string(), info);
  run.guard.run_json = (out / "run.json").string();
  run.guard.info = info;

  exp.stop_when(stop);
  bool done = false;
  try {
    done = exp.run();
  } catch (const RunDiverged& e) {
    // As a single-agent run (folder_run.cpp): run.json keeps the identity and says which
    // agent diverged where; no agent's files are written (their numbers are meaningless).
    info["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    record_divergence(run, std::move(info), identity, e, summary.out_dir);
    // Nor may an earlier run's files in this folder pass for this run's results.
    remove_run_files(summary.out_dir, {"interactions.csv"});
    for (const Agent& a : p.agents())
      remove_run_files((out / "agents" / a.spec.name).string(), kAgentFiles);
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const Agent& a : p.agents()) summary.train_steps += a.train.total_steps;
  summary.wall_seconds = wall;
  // Training and test: one clock for the whole run, without the time it was held from
  // outside (the live page), in either phase.
  const double held =
      std::min(exp.held_seconds(Phase::Train) + exp.held_seconds(Phase::Test), wall);
  summary.train_seconds = wall - held;
  summary.steps_per_second = summary.train_seconds > 0
                                 ? static_cast<double>(summary.train_steps) / summary.train_seconds
                                 : 0.0;
  summary.interrupted = !done;
  summary.completed = done;
  if (done) {
    write_multi_agent_outputs(summary.out_dir, arch.name, p, wall);
    const Agent& first = p.agents().front();
    summary.tests = static_cast<int>(first.test.tests.size());
    double drive = 0;
    for (const auto& t : first.test.tests) {
      if (t.steps == s.test_max_steps) ++summary.tests_survived;
      drive += t.mean_drive;
    }
    summary.mean_test_drive = summary.tests > 0 ? drive / summary.tests : 0.0;
    summary.episodes_done = static_cast<std::int64_t>(first.train.episodes.size());
  }
  info["completed"] = done;
  info["wall_time_s"] = wall;
  info["train_steps"] = summary.train_steps;
  write_json((out / "run.json").string(), info);
  return summary;
}

}  // namespace mindgraph::experiment
