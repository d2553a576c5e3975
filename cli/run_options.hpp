#pragma once
// The flags `run` and `sweep` share (one definition, so they cannot drift apart).
#include <CLI/CLI.hpp>

#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::cli {

inline void add_run_options(CLI::App& sub, mindgraph::experiment::RunRequest& r) {
  sub.add_option("--seed", r.seed, "seed of the run's random stream (default: run.seed, 42)");
  sub.add_option("--episodes", r.episodes, "training episodes (default 25000)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--max-steps", r.max_steps, "steps per training episode (default 5000)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--test-episodes", r.test_episodes, "test episodes (default 50)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--test-max-steps", r.test_max_steps, "steps per test episode (default 8000)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--set", r.overrides, "override a value of the architecture: path=value "
                                       "(repeatable; docs/yaml-reference.md)");
  sub.add_option("--checkpoint-every", r.checkpoint_every,
                 "write a checkpoint every K training episodes (default 1000; 0: none; "
                 "docs/robustness.md)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--record", r.record,
                 "record these memories too: NAME[,NAME...], NAME[i] for an element, "
                 "NAME:min+max for the training aggregates (docs/outputs.md)");
  sub.add_flag("--force", r.force,
               "run even when the estimate of time, disk or memory is beyond the limits");
}

}  // namespace mindgraph::cli
