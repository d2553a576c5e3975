#include "mindgraph/experiment/slurm.hpp"

#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "subprocess.hpp"

namespace mindgraph::experiment {
namespace fs = std::filesystem;
namespace {

InputError flag_error(const std::string& flag, const std::string& message,
                      const std::string& expected) {
  Diagnostic d;
  d.where.file = flag;
  d.message = message;
  d.expected = expected;
  return InputError(std::move(d));
}

/// 'text' for the shell, whatever it holds.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void check_line(const std::string& flag, const std::string& value) {
  if (value.find_first_of("\n\r") != std::string::npos)
    throw flag_error(flag, "'" + value + "' holds a line break", "one line");
}

/// A path as one argument of an `#SBATCH` line. sbatch splits those lines at blank space
/// outside double quotes and takes a backslash as an escape (src/sbatch/opt.c), so the
/// path goes in double quotes with `"` escaped; `%` doubled, as `--output` expands `%A`,
/// `%a` (and `%%` is a literal '%'). A backslash cannot be carried: sbatch turns off the
/// `%A_%a` expansion for a file name that holds one, and every task would write one log.
std::string sbatch_path(const std::string& flag, const std::string& path,
                        const std::string& pattern) {
  if (path.find_first_of("\n\r") != std::string::npos)
    throw flag_error(flag, "'" + path + "' holds a line break, which an #SBATCH line cannot carry",
                     "an --out folder whose absolute path is one line");
  if (path.find('\\') != std::string::npos)
    throw flag_error(flag,
                     "'" + path +
                         "' holds a backslash, which an #SBATCH --output line cannot carry "
                         "(sbatch would then not expand %A_%a in the log names)",
                     "an --out folder whose absolute path has no backslash");
  std::string quoted = "\"";
  for (const char c : path) {
    if (c == '"') quoted += '\\';
    quoted += c;
    if (c == '%') quoted += '%';
  }
  return quoted + pattern + "\"";
}

fs::path slurm_dir(const std::string& out) {
  return fs::absolute(out).lexically_normal() / "slurm";
}

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

nlohmann::ordered_json read_jobs(const std::string& out) {
  const fs::path file = slurm_dir(out) / "jobs.json";
  std::ifstream in(file);
  if (!in) return {{"jobs", nlohmann::ordered_json::array()}};
  auto j = nlohmann::ordered_json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("jobs") || !j["jobs"].is_array())
    throw flag_error(file.string(), "not the job list a sweep writes",
                     "the jobs.json of `mindgraph sweep --slurm` (remove it to start a new list)");
  return j;
}

/// "12_3|RUNNING" lines: (job, task, state) of array tasks; ranges ("12_[4-7]") are skipped.
void parse_task_lines(const std::string& text, const std::string& job,
                      std::map<std::size_t, std::string>& states) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    const std::string id = line.substr(0, bar);
    std::string state = line.substr(bar + 1);
    state = state.substr(0, state.find(' '));  // "CANCELLED by 0"
    const auto under = id.find('_');
    if (under == std::string::npos || id.substr(0, under) != job) continue;
    const std::string task = id.substr(under + 1);
    if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) continue;
    states[static_cast<std::size_t>(std::stoull(task))] = state;
  }
}

}  // namespace

std::string slurm_array_spec(const std::vector<std::size_t>& indices, unsigned max_parallel) {
  std::string spec;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += j == i ? fmt::format("{}", indices[i]) : fmt::format("{}-{}", indices[i], indices[j]);
    i = j + 1;
  }
  if (max_parallel > 0) spec += fmt::format("%{}", max_parallel);
  return spec;
}

std::string slurm_script(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                         const SlurmOptions& o) {
  check_line("--partition", o.partition);
  check_line("--time", o.time);
  for (const auto& arg : o.sbatch_args) {
    check_line("--sbatch-arg", arg);
    if (arg.empty() || arg[0] != '-')
      throw flag_error("--sbatch-arg", "'" + arg + "' is not an sbatch option",
                       "an option as sbatch takes it, e.g. --sbatch-arg=--qos=low");
  }
  if (o.cpus_per_task == 0) throw flag_error("--cpus-per-task", "0 CPUs per task", "a number >= 1");
  if (o.program.empty()) throw flag_error("--slurm", "no mindgraph program to run", "its path");
  const fs::path out = fs::absolute(plan.out).lexically_normal();
  std::string s = "#!/bin/bash\n";
  s += "# mindgraph sweep on Slurm (docs/sweeps.md): array task I runs run I of sweep.json.\n";
  s += fmt::format("# Plan {}: {} runs; this job runs {} of them (the others are complete).\n",
                   plan.plan_hash, plan.runs.size(), indices.size());
  s += "# Submit the same `mindgraph sweep ... --slurm` command again to continue: complete\n"
       "# runs are left out, interrupted ones continue from their checkpoints.\n";
  std::string name = out.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  s += "#SBATCH --job-name=mindgraph-" + name + "\n";
  s += "#SBATCH --array=" + slurm_array_spec(indices, o.max_parallel) + "\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
  s += "#SBATCH --output=" + sbatch_path("--out", (out / "slurm" / "logs").string(), "/%A_%a.log") +
       "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  for (const auto& arg : o.sbatch_args) s += "#SBATCH " + arg + "\n";
  s += "set -eu\n";
  // exec: the run is the task's process, so scancel's SIGTERM reaches it and it stops at an
  // episode boundary with a checkpoint.
  s += fmt::format("exec {} sweep --task \"$SLURM_ARRAY_TASK_ID\" --plan-hash {} {}\n",
                   shell_quote(o.program), plan.plan_hash, shell_quote(out.string()));
  return s;
}

SlurmSubmission submit_to_slurm(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                                const SlurmOptions& options) {
  const std::string script = slurm_script(plan, indices, options);
  const fs::path dir = slurm_dir(plan.out);
  make_output_folder((dir / "logs").string());
  SlurmSubmission s;
  s.script_file = (dir / "sweep.sbatch").string();
  write_file_atomically(s.script_file, script);
  auto jobs = read_jobs(plan.out);  // a bad jobs.json is refused before submitting
  const auto result = detail::run_program({"sbatch", "--parsable", s.script_file});
  if (!result.found)
    throw flag_error("--slurm", "sbatch is not on PATH",
                     "a machine with the Slurm client commands (or --dry-run to see the script)");
  if (result.exit_code != 0)
    throw flag_error("sbatch",
                     fmt::format("sbatch refused the job (exit {}): {}", result.exit_code,
                                 result.err.empty() ? result.out : result.err),
                     "options the cluster accepts (--partition, --time, --sbatch-arg); the "
                     "script sbatch read is " +
                         s.script_file);
  s.job_id = result.out.substr(0, result.out.find_first_of(";\n"));
  if (s.job_id.empty() || s.job_id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch --parsable printed '" + result.out + "', not a job id");
  jobs["jobs"].push_back({{"job_id", s.job_id},
                          {"plan_hash", plan.plan_hash},
                          {"tasks", indices},
                          {"submitted", now_utc()}});
  write_file_atomically((dir / "jobs.json").string(), jobs.dump(2) + "\n");
  return s;
}

std::vector<std::string> slurm_jobs(const std::string& out) {
  std::vector<std::string> ids;
  const auto jobs = read_jobs(out);  // (a named object: the loop must not outlive it)
  for (const auto& job : jobs["jobs"]) ids.push_back(job.value("job_id", std::string{}));
  return ids;
}

SlurmTaskStates slurm_task_states(const std::string& out) {
  SlurmTaskStates result;
  const auto jobs = slurm_jobs(out);
  result.jobs = jobs;
  if (jobs.empty()) return result;
  bool squeue_missing = false, sacct_missing = false;
  std::string sacct_problem;
  for (const auto& job : jobs) {  // oldest first: a later job's state of a run wins
    std::map<std::size_t, std::string> states;
    if (!sacct_missing) {
      const auto r =
          detail::run_program({"sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State"});
      if (!r.found) {
        sacct_missing = true;
      } else if (r.exit_code != 0) {
        const std::string& said = r.err.empty() ? r.out : r.err;
        sacct_problem = said.substr(0, said.find('\n'));
      } else {
        parse_task_lines(r.out, job, states);
        result.queried = true;
      }
    }
    if (!squeue_missing) {
      // An ended job is unknown to squeue (an error, exit 1): only sacct knows it then.
      const auto r = detail::run_program({"squeue", "-h", "-r", "-j", job, "-o", "%i|%T"});
      if (!r.found) {
        squeue_missing = true;
      } else if (r.exit_code == 0) {
        parse_task_lines(r.out, job, states);
        result.queried = true;
      }
    }
    for (const auto& [index, state] : states) result.state[index] = state;
  }
  for (const auto& [index, state] : result.state) ++result.counts[state];
  if (squeue_missing) result.notes.push_back("squeue is not on PATH");
  if (sacct_missing) result.notes.push_back("sacct is not on PATH");
  if (!sacct_problem.empty()) result.notes.push_back("sacct: " + sacct_problem);
  return result;
}

}  // namespace mindgraph::experiment
