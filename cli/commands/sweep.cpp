// mindgraph sweep ARCH... : every architecture x seed as an independent run on a pool of
// workers. Each run is exactly what `mindgraph run` would do alone (same code path, its own
// Mind and random stream), so its files do not depend on --jobs. Runs already complete in
// the output folder are skipped and interrupted ones continue from their checkpoint, so an
// interrupted sweep resumes where it stopped, and its files are those of an uninterrupted
// one. SIGINT/SIGTERM stop every running job at an episode boundary (docs/robustness.md).
#include <fmt/format.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/interrupt.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "run_options.hpp"

namespace {
using namespace mindgraph;
namespace fs = std::filesystem;

struct SweepOptions {
  std::vector<std::string> architectures;
  std::string seeds = "42,11,37,59,17";
  unsigned jobs = 0;
  std::string out = "results";
  experiment::RunRequest base;
};

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    std::uint64_t v = 0;
    try {
      v = std::stoull(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || item.front() == '-')
      throw InputError(Diagnostic{{"--seeds", 0, 0, {}}, "seed '" + item + "' is not a whole number",
                                  "a comma-separated list of whole numbers, e.g. 42,11,37", {}});
    seeds.push_back(v);
  }
  if (seeds.empty())
    throw InputError(Diagnostic{{"--seeds", 0, 0, {}}, "no seeds given", "e.g. --seeds 42,11", {}});
  return seeds;
}


int run_sweep(const SweepOptions& o) {
  const auto seeds = parse_seeds(o.seeds);
  // Load every architecture once, up front, in this thread: bad files fail before any
  // run starts, and plugins are loaded before the workers exist.
  std::vector<std::pair<std::string, std::string>> files;  // (path, name)
  for (const auto& file : o.architectures)
    files.emplace_back(
        file, load_architecture(file, o.base.overrides, cli::load_options(o.base.allow_plugins)).name);
  struct Job {
    experiment::RunRequest request;
  };
  std::vector<Job> jobs;
  int skipped = 0;
  int resumed = 0;
  for (const auto& [file, name] : files) {
    for (auto seed : seeds) {
      experiment::RunRequest r = o.base;
      r.architecture = file;
      r.seed = seed;
      r.out_dir = (fs::path(o.out) / name / fmt::format("seed{}", seed)).string();
      if (experiment::run_completed(r.out_dir)) {
        std::cout << fmt::format("{} seed {}: complete in {}, skipped\n", name, seed, r.out_dir);
        ++skipped;
        continue;
      }
      // An interrupted run continues from its checkpoint (the same run: a checkpoint of
      // other settings is an error for that run, reported below).
      std::error_code ec;
      if (fs::exists(experiment::checkpoint_path(r.out_dir), ec)) {
        r.resume_dir = r.out_dir;
        ++resumed;
      }
      jobs.push_back({std::move(r)});
    }
  }
  // Limits: every run's estimate before any run starts (a typo in --episodes must not
  // start 60 runs that cannot finish); the sum against the output folder's free space.
  if (!jobs.empty()) {
    experiment::RunEstimate total;
    std::map<std::string, experiment::RunEstimate> per_file;
    for (const auto& job : jobs) {
      const auto& r = job.request;
      auto it = per_file.find(r.architecture);
      if (it == per_file.end()) {
        it = per_file.emplace(r.architecture, experiment::estimate_request(r)).first;
        experiment::check_limits(it->second, r.architecture, r.out_dir, r.force);
      }
      total.steps += it->second.steps;
      total.seconds += it->second.seconds;
      total.disk_bytes += it->second.disk_bytes;
      total.memory_bytes = std::max(total.memory_bytes, it->second.memory_bytes);
    }
    std::cerr << fmt::format("sweep: {} runs, {} (all runs, one worker)\n", jobs.size(),
                             experiment::describe(total));
    if (!o.base.force) {
      std::error_code ec;
      fs::create_directories(o.out, ec);
      const auto space = fs::space(o.out, ec);
      if (!ec && static_cast<double>(space.available) < total.disk_bytes)
        throw InputError(Diagnostic{
            {o.out, 0, 0, {}},
            fmt::format("the sweep writes ~{:.1f} GiB but '{}' has {:.1f} GiB free",
                        total.disk_bytes / (1u << 30), o.out,
                        static_cast<double>(space.available) / (1u << 30)),
            "fewer runs, episodes or steps, another --out, or --force", {}});
    }
  }
  const unsigned workers = std::max(1u, std::min<unsigned>(
      o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency()),
      static_cast<unsigned>(std::max<std::size_t>(1, jobs.size()))));
  if (resumed > 0)
    std::cout << fmt::format("sweep: {} interrupted runs continue from their checkpoints\n",
                             resumed);
  // SIGINT/SIGTERM: every worker stops its run at the next episode boundary (checkpoint,
  // outputs so far); runs not started yet are not started. Exit 130/143.
  const std::atomic<bool>& stop = experiment::install_interrupt_handlers();
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  std::exception_ptr first_error;
  int failed = 0;
  std::atomic<int> interrupted{0};
  std::atomic<int> done{0};
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < jobs.size(); i = next++) {
        if (stop.load()) break;
        try {
          const auto summary = experiment::execute_run(jobs[i].request, &stop);
          if (summary.interrupted) ++interrupted;
          else ++done;
          std::lock_guard lock(print_mutex);
          std::cout << experiment::summary_line(summary) << std::endl;
        } catch (...) {
          std::lock_guard lock(print_mutex);
          ++failed;
          if (!first_error) first_error = std::current_exception();
          try {
            throw;
          } catch (const std::exception& e) {
            std::cerr << "run " << jobs[i].request.out_dir << " failed: " << e.what() << '\n';
          }
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  const std::size_t not_started =
      jobs.size() - static_cast<std::size_t>(done.load() + interrupted.load() + failed);
  std::cout << fmt::format("sweep: {} runs done, {} skipped (complete), {} failed; {} workers\n",
                           done.load(), skipped, failed, workers);
  if (stop.load()) {
    std::cout << fmt::format(
        "sweep: interrupted ({} runs stopped at a checkpoint, {} not started); run the same "
        "sweep command again to continue\n",
        interrupted.load(), not_started);
    if (first_error) std::rethrow_exception(first_error);
    return experiment::interrupted_exit_code();
  }
  if (first_error) std::rethrow_exception(first_error);
  return 0;
}

const cli::CommandRegistration sweep_command{50, [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "sweep", "Run every architecture x seed on a pool of workers (resumable)");
  auto o = std::make_shared<SweepOptions>();
  sub->add_option("ARCH", o->architectures, "architecture files")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--seeds", o->seeds, "comma-separated seeds (default: the authors' five)");
  sub->add_option("--jobs", o->jobs, "workers (default: all cores)")->check(CLI::PositiveNumber);
  sub->add_option("--out", o->out, "output folder: OUT/NAME/seedSEED per run (default results)");
  cli::add_run_options(*sub, o->base);
  sub->remove_option(sub->get_option("--seed"));
  return cli::Action{sub, [o] { return run_sweep(*o); }};
}};

}  // namespace
