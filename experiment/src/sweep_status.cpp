#include "mindgraph/experiment/sweep_status.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/run_files.hpp"
#include "mindgraph/experiment/run_identity.hpp"
#include "mindgraph/experiment/run_lock.hpp"
#include "mindgraph/experiment/sweep_plan.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;

const char* run_state_name(RunState state) {
  switch (state) {
    case RunState::Complete:
      return "complete";
    case RunState::Running:
      return "running";
    case RunState::Interrupted:
      return "interrupted";
    case RunState::Failed:
      return "failed";
    case RunState::Pending:
      return "pending";
  }
  return "pending";
}

namespace {

RunStatusLine folder_state(const PlannedRun& run) {
  RunStatusLine line;
  line.index = run.index;
  line.folder = run.folder;
  const std::string& dir = run.request.out_dir;
  if (const auto owner = lock_owner(dir)) {
    line.state = RunState::Running;
    line.detail = owner->describe();
    return line;
  }
  const fs::path file = fs::path(dir) / "run.json";
  const RunFileRead run_json = look_and_read_run_file(file);
  if (run_json.missing()) return line;  // pending
  if (!run_json.bytes) {
    line.state = RunState::Failed;
    line.detail = "run.json is " + run_json.reason;
    return line;
  }
  const auto info = nlohmann::json::parse(*run_json.bytes, nullptr, false);
  if (info.is_discarded() || !info.is_object()) {
    line.state = RunState::Failed;
    line.detail = "run.json is not JSON";
    return line;
  }
  const std::string hash = info.value("config_hash", std::string{});
  if (hash != run.config_hash) {
    line.state = RunState::Failed;
    line.detail = fmt::format("the folder holds another configuration (config_hash {}, planned {})",
                              hash.empty() ? "none" : hash, run.config_hash);
  } else if (const std::string changed = changed_plugins(info); !changed.empty()) {
    // The folder is this plan's, but its plugin's code is not what a run would load now:
    // running the sweep again refuses the folder (another config_hash; --force reruns it).
    line.state = RunState::Failed;
    line.detail = changed + "; mindgraph sweep refuses the folder now (--force reruns it)";
  } else if (info.contains("error")) {
    line.state = RunState::Failed;
    const std::string error = info.value("error", std::string{});
    line.detail = error.substr(0, error.find('\n'));
  } else if (info.value("completed", false)) {
    line.state = RunState::Complete;
  } else {
    line.state = RunState::Interrupted;
    std::error_code ec;
    line.detail = fs::exists(checkpoint_path(dir), ec) ? "continues from its checkpoint"
                                                       : "no checkpoint: starts over";
  }
  return line;
}

/// Slurm's word on a run the folder does not show as complete or running.
void apply_slurm(RunStatusLine& line, const std::string& state) {
  line.slurm = state;
  static const std::set<std::string> kFailed = {"FAILED",    "TIMEOUT",   "OUT_OF_MEMORY",
                                                "NODE_FAIL", "BOOT_FAIL", "DEADLINE"};
  if (line.state == RunState::Complete || line.state == RunState::Running) return;
  if (state == "RUNNING" || state == "COMPLETING" || state == "CONFIGURING") {
    line.state = RunState::Running;
    line.detail = "Slurm task starting";
  } else if (kFailed.count(state) && line.state != RunState::Failed) {
    line.state = RunState::Failed;
    line.detail = "its Slurm task ended " + state + " (its log: slurm/logs/)";
  } else if (state == "PENDING" && line.state == RunState::Pending) {
    line.detail = "queued on Slurm";
  }
}

}  // namespace

SweepStatus sweep_status(const std::string& out) {
  const SweepPlan plan = read_sweep_index(out);
  SweepStatus status;
  status.out = out;
  status.plan_hash = plan.plan_hash;
  status.slurm = slurm_task_states(out);
  for (const auto& run : plan.runs) {
    RunStatusLine line = folder_state(run);
    if (const auto it = status.slurm.state.find(run.index); it != status.slurm.state.end())
      apply_slurm(line, it->second);
    switch (line.state) {
      case RunState::Complete:
        ++status.complete;
        break;
      case RunState::Running:
        ++status.running;
        break;
      case RunState::Interrupted:
        ++status.interrupted;
        break;
      case RunState::Failed:
        ++status.failed;
        break;
      case RunState::Pending:
        ++status.pending;
        break;
    }
    status.runs.push_back(std::move(line));
  }
  return status;
}

std::string status_text(const SweepStatus& s) {
  std::string text =
      fmt::format("{}: {} runs: {} complete, {} running, {} interrupted, {} failed, {} pending\n",
                  s.out, s.total(), s.complete, s.running, s.interrupted, s.failed, s.pending);
  for (const auto& line : s.runs) {
    if (line.state == RunState::Complete) continue;
    text += fmt::format("  {:<11} {:>3} {}", run_state_name(line.state), line.index, line.folder);
    if (!line.detail.empty()) text += ": " + line.detail;
    if (!line.slurm.empty()) text += " [Slurm " + line.slurm + "]";
    text += "\n";
  }
  if (s.slurm.queried) {
    std::string counts;
    for (const auto& [state, n] : s.slurm.counts)
      counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, state);
    std::string jobs;
    for (const auto& job : s.slurm.jobs) jobs += (jobs.empty() ? "" : ", ") + job;
    text += fmt::format("slurm: job{} {}: {}\n", s.slurm.jobs.size() == 1 ? "" : "s", jobs,
                        counts.empty() ? std::string("no task queued or running") : counts);
  }
  for (const auto& note : s.slurm.notes) text += "slurm: " + note + "\n";
  return text;
}

nlohmann::ordered_json status_json(const SweepStatus& s) {
  nlohmann::ordered_json j;
  j["out"] = s.out;
  j["plan_hash"] = s.plan_hash;
  j["total"] = s.total();
  j["complete"] = s.complete;
  j["running"] = s.running;
  j["interrupted"] = s.interrupted;
  j["failed"] = s.failed;
  j["pending"] = s.pending;
  auto runs = nlohmann::ordered_json::array();
  for (const auto& line : s.runs) {
    nlohmann::ordered_json r;
    r["index"] = line.index;
    r["folder"] = line.folder;
    r["state"] = run_state_name(line.state);
    r["detail"] = line.detail;
    r["slurm"] =
        line.slurm.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(line.slurm);
    runs.push_back(std::move(r));
  }
  j["runs"] = std::move(runs);
  nlohmann::ordered_json slurm;
  slurm["jobs"] = s.slurm.jobs;
  slurm["queried"] = s.slurm.queried;
  slurm["states"] = s.slurm.counts;
  slurm["notes"] = s.slurm.notes;
  j["slurm"] = std::move(slurm);
  return j;
}

}  // namespace mindgraph::experiment
