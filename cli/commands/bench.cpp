// mindgraph bench: cycles per second of the composed M1 (EXP04) and M2 (EXP10) graphs in
// training mode against the same mathematics as one fused hand-written loop, with a
// per-codelet breakdown. A benchmark program, not a test: it reports figures.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_arena.hpp"
#include "bench_print.hpp"
#include "command.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/data_files.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/fused_loop.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "plugin_options.hpp"
#include "run_options.hpp"

namespace {
using namespace mindgraph;
using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::string m1 = "architectures/experiments/exp04.yaml";
  std::string m2 = "architectures/experiments/exp10.yaml";
  std::string agents = "architectures/multi_agent/two_m1_different.yaml";
  std::string arena = "architectures/arena/m1_one_need.yaml";  // bench_arena.hpp
  bool arena_only = false;
  std::int64_t episodes = 2000;
  std::int64_t max_steps = 5000;
  int repetitions = 5;
  std::uint64_t seed = 42;
  bool json = false;
  bool allow_plugins = false;
};

// The targets (issue "Speed"; docs/performance.md), for the composed M1 and M2 graphs.
constexpr double kTargetCyclesPerSecond = 5e6;
constexpr double kTargetRatio = 1.5;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Composed {
  double seconds = 0;
  std::int64_t steps = 0;
  Matrix weights;
};

/// What timing one proc() costs by itself: the profiled run reads the clock before and after
/// each codelet, so each figure of the breakdown includes about one clock call (from the
/// read inside the first call to the read inside the second). The median cost of one call.
double clock_call_ns() {
  std::vector<double> samples;
  for (int r = 0; r < 21; ++r) {
    constexpr int kPairs = 20000;
    const auto t0 = Clock::now();
    for (int i = 0; i < kPairs; ++i) {
      (void)Clock::now();  // an opaque call (vDSO): not optimised away
      (void)Clock::now();
    }
    const double total = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    samples.push_back(total / (2.0 * kPairs));
  }
  return median(samples);
}

Composed run_composed(const Architecture& arch, const BenchOptions& o, bool profile,
                      nlohmann::ordered_json* breakdown) {
  auto mind = build_mind(arch, o.seed);
  const auto& world = *mind->find_service<grid::GridWorldConfig>();
  experiment::GridProtocol run(*mind, world, experiment::resolve_bindings(*mind, arch));
  mind->set_profiling(profile);
  experiment::ProtocolSettings s;
  s.episodes = o.episodes;
  s.max_steps = o.max_steps;
  s.seed = o.seed;
  const auto rec = run.train(s);
  Composed c{rec.wall_seconds, rec.total_steps,
             experiment::resolve_bindings(*mind, arch).weights->value};
  if (breakdown) {
    for (const Codelet* codelet : mind->order()) {
      const double timed = codelet->proc_count() ? static_cast<double>(codelet->proc_time_ns()) /
                                                       static_cast<double>(codelet->proc_count())
                                                 : 0.0;
      (*breakdown)[codelet->name()] = {{"type", codelet->type_name()}, {"ns_per_cycle", timed}};
    }
  }
  return c;
}

nlohmann::ordered_json bench_one(const std::string& file, const BenchOptions& o) {
  const Architecture arch =
      load_architecture(experiment::find_data_file(file), {}, cli::load_options(o.allow_plugins));
  // Composed and fused runs alternate, and each repetition gives its own ratio: the machine's
  // speed drifts (a shared VM, frequency scaling), and a ratio of two medians taken minutes
  // apart would mix that drift into the framework's overhead.
  std::vector<double> composed_rate, fused_rate, ratio;
  Composed composed;
  experiment::FusedResult fused;
  const experiment::FusedConfig cfg = [&] {
    auto mind = build_mind(arch, o.seed);
    return experiment::fused_config_from(*mind);
  }();
  for (int r = 0; r < o.repetitions; ++r) {
    composed = run_composed(arch, o, false, nullptr);
    composed_rate.push_back(static_cast<double>(composed.steps) / composed.seconds);
    const auto t0 = Clock::now();
    fused = experiment::run_fused(cfg, o.seed, o.episodes, o.max_steps, o.episodes);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    fused_rate.push_back(static_cast<double>(fused.steps) / seconds);
    ratio.push_back(fused_rate.back() / composed_rate.back());
  }
  nlohmann::ordered_json breakdown = nlohmann::ordered_json::object();
  run_composed(arch, o, true, &breakdown);
  const double c = median(composed_rate), f = median(fused_rate);
  nlohmann::ordered_json j;
  j["architecture"] = file;
  j["cycles"] = composed.steps;
  j["composed_cycles_per_s"] = c;
  j["composed_min_max"] = {*std::min_element(composed_rate.begin(), composed_rate.end()),
                           *std::max_element(composed_rate.begin(), composed_rate.end())};
  j["fused_cycles_per_s"] = f;
  j["fused_min_max"] = {*std::min_element(fused_rate.begin(), fused_rate.end()),
                        *std::max_element(fused_rate.begin(), fused_rate.end())};
  j["ratio"] = median(ratio);  // composed time per cycle / fused time per cycle, paired
  j["ratio_min_max"] = {*std::min_element(ratio.begin(), ratio.end()),
                        *std::max_element(ratio.begin(), ratio.end())};
  j["repetitions"] = o.repetitions;
  // The targets of docs/performance.md, checked on these figures.
  j["targets"] = {{"composed_cycles_per_s_at_least", kTargetCyclesPerSecond},
                  {"ratio_at_most", kTargetRatio},
                  {"met", c >= kTargetCyclesPerSecond && median(ratio) <= kTargetRatio}};
  j["identical_results"] = composed.steps == fused.steps && composed.weights == fused.weights;
  j["codelet_ns_per_cycle"] = breakdown;
  j["clock_call_ns"] = clock_call_ns();  // about this much is in each breakdown figure
  return j;
}

/// Two agents in one world (docs/multi-agent.md): agent-cycles per second of the
/// multi_agent protocol's training, against the same architecture alone (each agent's own
/// file, composed) in the same repetition: the cost of sharing the world, per agent-cycle.
nlohmann::ordered_json bench_agents(const std::string& file, const BenchOptions& o) {
  std::vector<double> rate, alone_rate, ratio;
  std::int64_t cycles = 0;
  std::string agent_file;
  for (int r = 0; r < o.repetitions; ++r) {
    experiment::ExperimentOptions eo;
    eo.seed = o.seed;
    eo.run_values = {{"episodes", std::to_string(o.episodes)},
                     {"max_steps", std::to_string(o.max_steps)},
                     {"test_episodes", "0"}};
    experiment::Experiment exp(experiment::find_data_file(file), eo);
    const auto t0 = Clock::now();
    exp.run_phase();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    cycles = exp.protocol().train_steps();  // agent-cycles
    rate.push_back(static_cast<double>(cycles) / seconds);
    // The first agent's own file, composed alone.
    Diagnostics problems;
    const experiment::MultiAgentSpec spec =
        experiment::read_multi_agent_spec(exp.architecture(), problems);
    problems.throw_if_any();
    agent_file = spec.agents.front().file;
    const Composed alone = run_composed(load_architecture(agent_file), o, false, nullptr);
    alone_rate.push_back(static_cast<double>(alone.steps) / alone.seconds);
    ratio.push_back(alone_rate.back() / rate.back());
  }
  nlohmann::ordered_json j;
  j["architecture"] = file;
  j["agent_cycles"] = cycles;
  j["agent_cycles_per_s"] = median(rate);
  j["agent_cycles_min_max"] = {*std::min_element(rate.begin(), rate.end()),
                               *std::max_element(rate.begin(), rate.end())};
  j["alone_architecture"] = agent_file;
  j["alone_cycles_per_s"] = median(alone_rate);
  j["ratio"] = median(ratio);  // time per agent-cycle, shared world / alone, paired
  j["repetitions"] = o.repetitions;
  return j;
}

void print_agents(const nlohmann::ordered_json& j) {
  fmt::print("two agents ({}): {} agent-cycles per repetition\n",
             j["architecture"].get<std::string>(), j["agent_cycles"].get<std::int64_t>());
  fmt::print("  shared    {:>8.2f} M agent-cycles/s  (min {:.2f}, max {:.2f})\n",
             j["agent_cycles_per_s"].get<double>() / 1e6,
             j["agent_cycles_min_max"][0].get<double>() / 1e6,
             j["agent_cycles_min_max"][1].get<double>() / 1e6);
  fmt::print("  alone     {:>8.2f} M cycles/s  ({})\n", j["alone_cycles_per_s"].get<double>() / 1e6,
             j["alone_architecture"].get<std::string>());
  fmt::print(
      "  ratio     {:>8.3f} (time per agent-cycle, shared world / alone, median of {} "
      "paired repetitions)\n",
      j["ratio"].get<double>(), j["repetitions"].get<int>());
}

void print_text(const std::string& label, const nlohmann::ordered_json& j) {
  fmt::print("{} ({}): {} cycles per repetition\n", label, j["architecture"].get<std::string>(),
             j["cycles"].get<std::int64_t>());
  fmt::print("  composed  {:>8.2f} M cycles/s  (min {:.2f}, max {:.2f})\n",
             j["composed_cycles_per_s"].get<double>() / 1e6,
             j["composed_min_max"][0].get<double>() / 1e6,
             j["composed_min_max"][1].get<double>() / 1e6);
  fmt::print("  fused     {:>8.2f} M cycles/s  (min {:.2f}, max {:.2f})\n",
             j["fused_cycles_per_s"].get<double>() / 1e6, j["fused_min_max"][0].get<double>() / 1e6,
             j["fused_min_max"][1].get<double>() / 1e6);
  cli::print_ratio_and_targets(j);
  fmt::print(
      "  per codelet (profiled run, ns per cycle; each includes ~{:.1f} ns, one clock "
      "call):\n",
      j["clock_call_ns"].get<double>());
  for (const auto& [name, c] : j["codelet_ns_per_cycle"].items())
    fmt::print("    {:<18} {:<26} {:>7.1f}\n", name, c["type"].get<std::string>(),
               c["ns_per_cycle"].get<double>());
}

const mindgraph::cli::CommandSetup bench_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "bench", "Cycles per second of the composed M1/M2 graphs vs a fused hand-written loop");
  auto o = std::make_shared<BenchOptions>();
  sub->add_option("--m1", o->m1, "M1 architecture (default: EXP04)");
  sub->add_option("--m2", o->m2, "M2 architecture (default: EXP10)");
  sub->add_option(
      "--agents", o->agents,
      "two-agent experiment (default: architectures/multi_agent/two_m1_different.yaml)");
  sub->add_option("--arena", o->arena,
                  "arena M1 architecture (default: architectures/arena/m1_one_need.yaml)");
  sub->add_flag("--arena-only", o->arena_only, "only the arena figures (docs/arena.md)");
  sub->add_option("--episodes", o->episodes, "training episodes per repetition")
      ->check(CLI::PositiveNumber);
  sub->add_option("--repetitions", o->repetitions, "repetitions (median reported)")
      ->check(CLI::PositiveNumber);
  cli::add_seed_option(
      *sub, [o](std::uint64_t seed) { o->seed = seed; }, "seed (default 42)");
  sub->add_flag("--json", o->json, "print one JSON object");
  cli::add_allow_plugins(*sub, o->allow_plugins);
  return cli::Action{sub, [o] {
                       nlohmann::ordered_json out;
                       // The arena's episodes are up to 1000 steps: a quarter of the grid's
                       // episodes give it a comparable number of cycles.
                       const auto arena = [&] {
                         return cli::bench_arena(o->arena,
                                                 std::max<std::int64_t>(1, o->episodes / 4), 1000,
                                                 o->repetitions, o->seed);
                       };
                       if (o->arena_only) {
                         out["arena"] = arena();
                         if (o->json)
                           std::cout << out.dump(2) << '\n';
                         else
                           cli::print_arena(out["arena"]);
                         return 0;
                       }
                       out["m1"] = bench_one(o->m1, *o);
                       out["m2"] = bench_one(o->m2, *o);
                       out["two_agents"] = bench_agents(o->agents, *o);
                       out["arena"] = arena();
                       if (o->json) {
                         std::cout << out.dump(2) << '\n';
                       } else {
                         print_text("M1", out["m1"]);
                         print_text("M2", out["m2"]);
                         print_agents(out["two_agents"]);
                         cli::print_arena(out["arena"]);
                       }
                       return 0;
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_bench_command(CLI::App& app) {
  return bench_command(app);
}
