#pragma once
// The flags `run` and `sweep` share (one definition, so they cannot drift apart).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/run_flags.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "plugin_options.hpp"

namespace mindgraph::cli {

/// "<what> (default: the file's run.<key>, else <the protocol's default>)": the help shows
/// the default the run would use, read from the protocol's manifest (one source), and that
/// a file's own run: value wins over it.
inline std::string run_key_help(const std::string& what, const char* key) {
  const ParamSpec* spec = experiment::grid_episodic_manifest().key(key);
  const std::string def =
      spec && spec->default_value ? param_value_str(*spec->default_value) : std::string("none");
  return what + " (default: the file's run." + key + ", else " + def + ")";
}

/// --seed as written, range-checked (exit 2 naming the value): CLI11's own conversion to
/// an unsigned integer would wrap "-1" into 18446744073709551615.
inline CLI::Option* add_seed_option(CLI::App& sub, std::function<void(std::uint64_t)> set,
                                    const std::string& help) {
  return sub
      .add_option_function<std::string>(
          "--seed",
          [set = std::move(set)](const std::string& text) {
            const auto seed = experiment::parse_seed_text(text);
            if (!seed)
              throw CLI::ValidationError(
                  "--seed", "'" + text + "' is not a seed; expected " + experiment::kSeedExpected);
            set(*seed);
          },
          help)
      ->type_name("SEED");
}

inline void add_run_options(CLI::App& sub, mindgraph::experiment::RunRequest& r) {
  add_seed_option(
      sub, [&r](std::uint64_t seed) { r.seed = seed; },
      run_key_help("seed of the run's random stream", "seed"));
  sub.add_option("--episodes", r.episodes, run_key_help("training episodes", "episodes"))
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--max-steps", r.max_steps,
                 run_key_help("steps per training episode", "max_steps"))
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--test-episodes", r.test_episodes, run_key_help("test episodes", "test_episodes"))
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--test-max-steps", r.test_max_steps,
                 run_key_help("steps per test episode", "test_max_steps"))
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--set", r.overrides,
                 "override a value of the architecture: path=value "
                 "(repeatable; docs/yaml-reference.md)");
  sub.add_option("--checkpoint-every", r.checkpoint_every,
                 "write a checkpoint every K training episodes (default: the file's "
                 "run.checkpoint_every, else " +
                     std::to_string(experiment::kDefaultCheckpointEvery) +
                     "; 0: none; docs/robustness.md)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--record", r.record,
                 "record these memories too: NAME[,NAME...], NAME[i] for an element, "
                 "NAME:min+max for the training aggregates (docs/outputs.md)");
  sub.add_flag("--force", r.force,
               "run even when the estimate of time, disk or memory is beyond the limits");
  add_allow_plugins(sub, r.allow_plugins);
}

}  // namespace mindgraph::cli
