#pragma once
// Several agents in one grid world (docs/multi-agent.md): the protocol `multi_agent`, run on
// an experiment file whose top-level `agents:` key lists the agents, each a Mind built from
// its own architecture. The rules of the shared world, in one place:
//  - one grid: every agent's architecture must describe the same grid and stations (its
//    needs, i.e. its body: metabolism, homeostasis, may differ);
//  - cells are shared: agents never block each other's moves;
//  - a station serves at most `capacity` agents at once (interaction.capacity, default 1,
//    per station in interaction.stations); the agents it serves are the ones that arrived
//    first (ties: the lower agent index, who acted first); an agent on a full station gets
//    no recharge until a place frees, and perceives the station as held;
//  - agents act in a fixed order within a step, agent 0 first: each agent's cycle is one
//    indivisible sense-act-learn pass, so agent i sees agents < i where they moved to this
//    step and agents > i where they were;
//  - a dead agent leaves the world (frees its station, is no longer seen) until the episode
//    ends; an episode ends when every agent is dead or at the step limit.
// Each agent has its own learner, epsilon schedule and random stream (seeded from the run
// seed and its index). No allocation per step.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::experiment {

const ProtocolManifest& multi_agent_manifest();

/// One entry of `agents:`.
struct AgentSpec {
  std::string name;              // letters, digits, '.', '_', '-' (a folder name)
  std::string file;              // its architecture (`extends:`, relative to the experiment)
  std::vector<std::string> set;  // `set:` overrides of its architecture ("path=value")
  std::int64_t seed_offset = 0;  // added to its derived seed
  bool fixed_start = false;      // `start: [x, y]`: every episode (train and test) starts there
  int start_x = 0, start_y = 0;
  std::int64_t test_offset = -1;  // test episode k starts at test start (k + offset) mod 50;
                                  // -1: index * 50 / agents
  SourceLocation where;
};

/// `interaction:`: how many agents a station serves at once (0: any number).
struct InteractionRules {
  std::int64_t capacity = 1;
  std::vector<std::int64_t> station_capacity;  // per station, filled from capacity
};

/// `agents:` and `interaction:` of an experiment file, checked (problems added with
/// file:line:col; the agents' own files are loaded and checked too).
struct MultiAgentSpec {
  std::vector<AgentSpec> agents;
  InteractionRules rules;
};
MultiAgentSpec read_multi_agent_spec(const Architecture& arch, Diagnostics& problems);

/// The seed of agent `index`'s stream: a splitmix of the run seed and the index, plus the
/// agent's seed_offset. Distinct agents get unrelated streams; the same run, the same ones.
std::uint64_t agent_seed(std::uint64_t run_seed, std::size_t index, std::int64_t offset);

/// What the protocol counts of the interaction, per episode and station.
struct InteractionRow {
  Phase phase = Phase::Train;
  std::int64_t episode = 0;
  std::int64_t encounters = 0;  // steps at which two living agents shared a cell
  // Per station: steps at which more agents were in it than it serves (someone was
  // denied), and per station x agent (row-major): steps held, steps denied.
  std::vector<std::int64_t> contested;
  std::vector<std::int64_t> held;
  std::vector<std::int64_t> denied;
};

/// One agent of the run: its mind and what was recorded of it.
struct Agent {
  AgentSpec spec;
  Architecture arch;
  std::unique_ptr<Mind> mind;
  Bindings b;
  const grid::GridWorldConfig* world = nullptr;  // its mind's (the shared grid, its needs)
  TrainRecord train;
  TestRecord test;
  // Within an episode:
  bool alive = false;
  std::int64_t steps = 0;
  EpisodeRow row;
  TestRow test_row;
  double discount = 1;
  double drive_sum = 0;
  int held_station = -1;  // the station it holds (is served by), -1 none
};

struct EpisodicDriver;  // the phase state machine of step() and run_episode()

class MultiAgentProtocol final : public Protocol {
 public:
  /// Builds every agent's mind. Bad input (agents, their files, worlds that differ):
  /// InputError naming the file and line.
  MultiAgentProtocol(const Architecture& experiment, const RunConfig& config);

  const ProtocolManifest& manifest() const override { return multi_agent_manifest(); }
  Phase phase() const override { return phase_; }
  std::int64_t episodes_done() const override;
  std::int64_t episodes_planned() const override;
  bool in_episode() const override { return in_episode_; }
  std::int64_t episode_step() const override { return t_; }
  bool step() override;
  bool run_episode() override;
  void skip_training() override;
  void set_observers(const Observers* observers) override { observers_ = observers; }
  void set_recorder(Recorder* /*recorder*/) override {}  // record: is per single-agent run
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  const ProtocolSettings& settings() const override { return s_; }
  /// Agent-cycles of training so far.
  std::int64_t train_steps() const override;
  /// `mindgraph run` of a multi-agent experiment (run_job.cpp hands it over): runs the
  /// experiment (training, then test; stopped at an episode boundary when *run.stop becomes
  /// true) and writes its folder; run.json has the run's config_hash. An agent whose
  /// numbers diverge stops the run with RunDiverged (exit 4) naming the agent, recorded in
  /// run.json. No checkpoints, resume or evaluate in this version: InputError.
  RunSummary run_folder(FolderRun& run) override;  // multi_agent_outputs.cpp
  /// Refused: a multi-agent run has no sweep in this version (its run's own estimate:
  /// estimate_multi_agent_run()).
  RunEstimate estimate(bool training, std::int64_t checkpoint_every) const override;

  const std::vector<Agent>& agents() const { return agents_; }
  std::vector<Agent>& agents() { return agents_; }
  const InteractionRules& rules() const { return rules_; }
  const grid::GridWorldConfig& world() const { return *agents_.front().world; }
  /// Per episode of both phases; during a phase, its rows not yet run are there, empty.
  const std::vector<InteractionRow>& interactions() const { return interactions_; }

 private:
  friend struct EpisodicDriver;
  void begin_phase();
  void begin_episode();
  /// One step of the world: every living agent's cycle, in index order. True when the
  /// episode is over.
  bool cycle();
  void end_episode();
  void end_phase();
  /// Writes, into agent i's world state, the others' cells and the stations they hold.
  void show_others(std::size_t i);
  /// After agent i's cycle: what it holds now (arrivals, departures, deaths).
  void update_holding(std::size_t i);

  const Architecture* experiment_;  // the Experiment's: outlives the protocol
  std::vector<Agent> agents_;
  InteractionRules rules_;
  ProtocolSettings s_;
  Phase phase_ = Phase::Train;
  bool phase_started_ = false;
  bool in_episode_ = false;
  std::int64_t t_ = 0;
  std::int64_t episode_ = 0;  // in the current phase
  std::vector<int> holders_;  // per station: agents holding it now
  std::vector<InteractionRow> interactions_;
  std::size_t phase_first_row_ = 0;  // this phase's first row in interactions_
  InteractionRow irow_;
  const Observers* observers_ = nullptr;
  EpisodeStats last_;
};

struct RunEstimate;
/// What `mindgraph run` of the experiment will cost at most (estimate.hpp): every agent's
/// record and files, summed, and the interaction rows. The run refuses it beyond the limits
/// unless --force (docs/robustness.md, "Limits").
RunEstimate estimate_multi_agent_run(const MultiAgentProtocol& protocol);

/// Writes the run folder of a multi-agent run (docs/outputs.md, "Several agents"): run.json,
/// interactions.csv and agents/<name>/ with the single-agent files of each agent.
void write_multi_agent_outputs(const std::string& dir, const std::string& experiment_name,
                               const MultiAgentProtocol& protocol, double wall_seconds);

}  // namespace mindgraph::experiment

namespace mindgraph::experiment {
struct RunRequest;
struct RunSummary;
class Experiment;
}  // namespace mindgraph::experiment
