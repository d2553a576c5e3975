// Trains EXP06 (or the architecture given) for 200 episodes through mindgraph's experiment
// library, then runs its test phase, and prints what the observers counted. The library
// does what `mindgraph run` does, in-process: no files are written.
//
//   train_with_observer ARCH.yaml [EPISODES]
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/standard_library.hpp"

int main(int argc, char** argv) {
  using namespace mindgraph::experiment;
  if (argc < 2) {
    std::cerr << "usage: train_with_observer ARCH.yaml [EPISODES]\n";
    return 2;
  }
  const std::string episodes = argc > 2 ? argv[2] : "200";
  StandardRegistry registry;  // every type the tree's architectures name
  try {
    ExperimentOptions options;
    options.run_values = {{"episodes", episodes}, {"test_episodes", "10"}};
    Experiment exp(argv[1], options);

    std::int64_t train_episodes = 0, train_steps = 0, deaths = 0, cycles = 0;
    std::int64_t test_episodes = 0, survived = 0;
    double best_reward = -1e300;
    exp.on_cycle([&](const mindgraph::Mind&) { ++cycles; });
    exp.on_episode_end([&](const EpisodeStats& e) {
      if (e.phase == Phase::Train) {
        ++train_episodes;
        train_steps += e.steps;
        deaths += e.died ? 1 : 0;
        if (e.reward > best_reward) best_reward = e.reward;
      } else {
        ++test_episodes;
        survived += e.died ? 0 : 1;
      }
    });
    exp.on_phase_end([&](Phase p) { std::cout << "phase " << phase_name(p) << " ended\n"; });

    // A few cycles by hand (the first episode starts on the first step), then the rest.
    exp.step(100);
    std::cout << "after 100 steps: episode " << exp.protocol().episodes_done() << ", step "
              << exp.protocol().episode_step() << " of it\n";
    exp.run();

    std::cout << "observer: " << train_episodes << " training episodes, " << train_steps
              << " steps, " << deaths << " deaths, best episode reward " << best_reward << "; "
              << test_episodes << " test episodes, " << survived << " survived; " << cycles
              << " cycles seen\n";
    return train_episodes == std::stoll(episodes) && cycles >= train_steps ? 0 : 1;
  } catch (const mindgraph::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
