// mindgraph sweep ARCH... : every architecture x seed as an independent run on a pool of
// workers. Each run is exactly what `mindgraph run` would do alone (same code path, its own
// Mind and random stream), so its files do not depend on --jobs. Runs already complete in
// the output folder are skipped, so an interrupted sweep resumes where it stopped.
#include <fmt/format.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "protocol/run_job.hpp"
#include "protocol/run_options.hpp"

namespace {
using namespace mindgraph;
namespace fs = std::filesystem;

struct SweepOptions {
  std::vector<std::string> architectures;
  std::string seeds = "42,11,37,59,17";
  unsigned jobs = 0;
  std::string out = "results";
  protocol::RunRequest base;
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

bool completed(const fs::path& dir) {
  std::ifstream in(dir / "run.json");
  if (!in) return false;
  const auto json = nlohmann::json::parse(in, nullptr, false);
  return !json.is_discarded() && json.value("completed", false);
}

int run_sweep(const SweepOptions& o) {
  const auto seeds = parse_seeds(o.seeds);
  // Load every architecture once, up front, in this thread: bad files fail before any
  // run starts, and plugins are loaded before the workers exist.
  std::vector<std::pair<std::string, std::string>> files;  // (path, name)
  for (const auto& file : o.architectures)
    files.emplace_back(file, load_architecture(file, o.base.overrides).name);
  struct Job {
    protocol::RunRequest request;
  };
  std::vector<Job> jobs;
  int skipped = 0;
  for (const auto& [file, name] : files) {
    for (auto seed : seeds) {
      protocol::RunRequest r = o.base;
      r.architecture = file;
      r.seed = seed;
      r.out_dir = (fs::path(o.out) / name / fmt::format("seed{}", seed)).string();
      if (completed(r.out_dir)) {
        std::cout << fmt::format("{} seed {}: complete in {}, skipped\n", name, seed, r.out_dir);
        ++skipped;
        continue;
      }
      jobs.push_back({std::move(r)});
    }
  }
  const unsigned workers = std::max(1u, std::min<unsigned>(
      o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency()),
      static_cast<unsigned>(std::max<std::size_t>(1, jobs.size()))));
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  std::exception_ptr first_error;
  int failed = 0;
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < jobs.size(); i = next++) {
        try {
          const auto summary = protocol::execute_run(jobs[i].request);
          std::lock_guard lock(print_mutex);
          std::cout << protocol::summary_line(summary) << std::endl;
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
  std::cout << fmt::format("sweep: {} runs done, {} skipped (complete), {} failed; {} workers\n",
                           jobs.size() - static_cast<std::size_t>(failed), skipped, failed, workers);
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
  protocol::add_run_options(*sub, o->base);
  sub->remove_option(sub->get_option("--seed"));
  return cli::Action{sub, [o] { return run_sweep(*o); }};
}};

}  // namespace
