// The protocol multi_agent (multi_agent.hpp, docs/multi-agent.md): several minds, one grid.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "grid_builtin_parts.hpp"
#include "mindgraph/codelets/percepts.hpp"
#include "mindgraph/experiment/episodic_driver.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/grid/perception.hpp"
#include "mindgraph/grid/test_starts.hpp"

namespace mindgraph::experiment {

void resolve_station_capacity(const Architecture& arch, const grid::GridWorldConfig& world,
                              InteractionRules& rules, Diagnostics& d);

namespace {
namespace fs = std::filesystem;

// The experiment files whose agents are being built on this thread, outermost first.
// Loading an agent's file checks its own `agents:` (if it has one) by building that
// protocol too, so an agent that extends the file that lists it, or two experiment files
// whose agents extend each other, would recurse until the stack overflows. Plain `extends:`
// cycles are caught by the loader (architecture_extends.cpp), but an agent's `extends` is a
// separate load_architecture() with a chain of its own: this stack spans those loads.
thread_local std::vector<std::string> expanding;
// Without a cycle the nesting ends with the files, but each level loads and builds its
// agents twice (load and build check agents:): a bound keeps a chain of distinct files from
// doubling the work per level. (An agent with agents: of its own is refused anyway: an
// agent runs grid_episodic.)
constexpr std::size_t kMaxAgentNesting = 8;

std::string file_id(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : canonical.string();
}

struct Expanding {
  explicit Expanding(std::string id) { expanding.push_back(std::move(id)); }
  ~Expanding() { expanding.pop_back(); }
  Expanding(const Expanding&) = delete;
  Expanding& operator=(const Expanding&) = delete;
};

/// "exp.yaml -> b.yaml -> exp.yaml" when `id` is being built (the whole chain from the
/// outermost file, which may lead into the cycle), else empty.
std::string cycle_to(const std::string& id) {
  if (std::find(expanding.begin(), expanding.end(), id) == expanding.end()) return {};
  std::string cycle;
  for (const std::string& file : expanding) cycle += fs::path(file).filename().string() + " -> ";
  return cycle + fs::path(id).filename().string();
}

/// The shared grid: what every agent's world must agree on (its needs are its own body).
std::string grid_difference(const grid::GridWorldConfig& a, const grid::GridWorldConfig& b) {
  if (a.width != b.width || a.height != b.height)
    return fmt::format("a {}x{} grid, not {}x{}", b.width, b.height, a.width, a.height);
  if (a.stations != b.stations) return "other stations (positions, recharge, closed windows)";
  if (a.field_of_view != b.field_of_view) return "another field of view";
  if (a.distance != b.distance) return "another distance";
  if (a.slip_probability != b.slip_probability) return "another slip probability";
  if (a.needs.size() != b.needs.size()) return "another number of needs";
  return {};
}

// As the single-agent protocols do (grid_protocol.cpp), each agent's numbers are looked
// at once per episode, the world's first: a drive or reward beyond a double's range makes
// the weights NaN too, and its cause is the agent's world (metabolism: 1e308).
[[noreturn]] void agent_diverged(Phase phase, std::int64_t episode, const Agent& a,
                                 const std::string& quantity, double value, const char* cause) {
  throw RunDiverged(
      fmt::format("the run diverged in {} episode {}: agent '{}' ({}): {} is {} ({}). The "
                  "numbers are meaningless from here, so the run stops (incomplete) and no "
                  "agent's files are written; running it again would diverge at the same "
                  "episode",
                  phase_name(phase), episode, a.spec.name, a.arch.file, quantity, value, cause),
      phase_name(phase), episode, "agent '" + a.spec.name + "': " + quantity, value);
}

/// Agent `a`'s numbers at the end of an episode: finite, or RunDiverged naming the agent.
void check_agent_finite(Phase phase, std::int64_t episode, const Agent& a) {
  const double drive = a.b.drive->value;
  if (!std::isfinite(drive)) agent_diverged(phase, episode, a, "the drive", drive, kWorldCause);
  if (!std::isfinite(a.row.reward))
    agent_diverged(phase, episode, a, "the episode's reward", a.row.reward, kWorldCause);
  if (phase == Phase::Test && !std::isfinite(a.drive_sum))
    agent_diverged(phase, episode, a, "the episode's summed drive", a.drive_sum, kWorldCause);
  constexpr double kAbsurd = 1e150;
  const bool world_absurd = std::fabs(drive) > kAbsurd || std::fabs(a.row.reward) > kAbsurd;
  const auto& w = a.b.weights->value;
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!std::isfinite(w.data()[i]))
      agent_diverged(phase, episode, a, "a weight", w.data()[i],
                     world_absurd ? kWorldCause : kLearningCause);
}

}  // namespace

const ProtocolManifest& multi_agent_manifest() {
  static const ProtocolManifest m = [] {
    ProtocolManifest p;
    p.name = "multi_agent";
    p.doc =
        "Several agents in one grid world (docs/multi-agent.md): the agents listed under the "
        "file's top-level `agents:` key, each a mind built from its own architecture, train "
        "in the same episodes (random starts from each agent's own stream; an episode ends "
        "when every agent is dead or at the step limit), then test together from fixed "
        "starts. Agents act in index order within a step, share cells, and a station serves "
        "at most `interaction.capacity` agents (default 1: the first there keeps it; the "
        "others get no recharge). Writes run.json, interactions.csv and agents/<name>/ with "
        "the single-agent files (docs/outputs.md). Roles are each agent's own `run: "
        "bindings:`.";
    p.runs_file_mind = false;
    add_settings_keys(
        p, ProtocolSettings{},
        {{"test_episodes", "test episodes (the 50 fixed starts, cycled, offset per agent)"},
         {"seed", "the run's seed: agent i's stream is seeded from it and i"}});
    return p;
  }();
  return m;
}

std::int64_t MultiAgentProtocol::train_steps() const {
  std::int64_t steps = 0;
  for (const Agent& a : agents_) steps += a.train.total_steps;
  return steps;
}

RunEstimate MultiAgentProtocol::estimate(bool /*training*/, std::int64_t /*every*/) const {
  throw InputError(Diagnostic{experiment_->locate("run.protocol"),
                              "protocol 'multi_agent' runs with `mindgraph run` only in this "
                              "version (no sweep, evaluate or run estimate)",
                              "mindgraph run FILE [--seed N], once per seed",
                              {}});
}

MultiAgentProtocol::MultiAgentProtocol(const Architecture& experiment, const RunConfig& config)
    : experiment_(&experiment), s_(settings_from(config)) {
  Diagnostics d;
  MultiAgentSpec spec = read_multi_agent_spec(experiment, d);
  d.throw_if_any();
  rules_ = spec.rules;
  agents_.reserve(spec.agents.size());
  const Expanding guard(file_id(experiment.file));
  for (std::size_t i = 0; i < spec.agents.size(); ++i) {
    AgentSpec& as = spec.agents[i];
    if (const std::string cycle = cycle_to(file_id(as.file)); !cycle.empty()) {
      d.error(experiment.locate("agents[" + std::to_string(i) + "].extends"),
              "extends cycle through agents: agent '" + as.name + "' extends '" +
                  fs::path(as.file).filename().string() +
                  "', which lists it (or leads back to it): " + cycle,
              "an agent architecture (a single-agent file, run by grid_episodic) that does not "
              "lead back to the experiment file");
      continue;
    }
    if (expanding.size() >= kMaxAgentNesting) {
      d.error(experiment.locate("agents[" + std::to_string(i) + "].extends"),
              "agents nested more than " + std::to_string(kMaxAgentNesting) +
                  " experiment files deep (from " +
                  fs::path(expanding.front()).filename().string() + ")",
              "an agent architecture (a single-agent file, run by grid_episodic)");
      continue;
    }
    Agent a;
    try {
      a.arch = load_architecture(as.file, as.set);
      a.mind = build_mind(a.arch, agent_seed(s_.seed, i, as.seed_offset));
      const RunConfig own = resolve_run_config(a.arch, *a.mind);
      if (own.protocol != "grid_episodic")
        throw InputError(Diagnostic{a.arch.locate("run.protocol"),
                                    "agent '" + as.name + "' runs protocol '" + own.protocol + "'",
                                    "an agent architecture for grid_episodic (its roles are "
                                    "the agent's)",
                                    {}});
      a.b = bindings_from(*a.mind, own);
    } catch (const InputError& e) {
      // Each problem names the agent's file; say which entry brought it in.
      for (Diagnostic p : e.diagnostics()) {
        p.message = "agent '" + as.name + "' (" + as.where.file + ":" +
                    std::to_string(as.where.line) + "): " + p.message;
        d.add(std::move(p));
      }
      continue;
    }
    a.world = a.mind->find_service<grid::GridWorldConfig>();
    if (a.world == nullptr) {
      d.error(as.where, "agent '" + as.name + "' has no grid world",
              "an architecture with world: {type: grid, ...}");
      continue;
    }
    if (as.fixed_start && (as.start_x < 0 || as.start_x >= a.world->width || as.start_y < 0 ||
                           as.start_y >= a.world->height))
      d.error(experiment.locate("agents[" + std::to_string(i) + "].start"),
              fmt::format("agent '{}' starts at ({}, {}), outside the {}x{} grid", as.name,
                          as.start_x, as.start_y, a.world->width, a.world->height),
              "a cell of the world");
    if (as.test_offset < 0)
      as.test_offset = static_cast<std::int64_t>(i * grid::kTestStarts.size() / spec.agents.size());
    a.spec = as;
    agents_.push_back(std::move(a));
  }
  d.throw_if_any();
  const grid::GridWorldConfig& shared = *agents_.front().world;
  for (std::size_t i = 1; i < agents_.size(); ++i) {
    const std::string diff = grid_difference(shared, *agents_[i].world);
    if (!diff.empty())
      d.error(agents_[i].arch.locate("world"),
              "agent '" + agents_[i].spec.name + "' has " + diff + " than agent '" +
                  agents_.front().spec.name + "' (" + agents_.front().arch.file + ")",
              "one grid for every agent: the same size and stations (only the needs, the "
              "agent's body, may differ)");
  }
  if (shared.stations.size() > static_cast<std::size_t>(grid::kMaxSharedStations))
    d.error(agents_.front().arch.locate("world.stations"),
            fmt::format("a shared world of {} stations", shared.stations.size()),
            fmt::format("at most {} stations", grid::kMaxSharedStations));
  resolve_station_capacity(experiment, shared, rules_, d);
  d.throw_if_any();
  holders_.assign(shared.stations.size(), 0);
}

std::int64_t MultiAgentProtocol::episodes_done() const {
  return phase_ == Phase::Done ? 0 : episode_;
}

std::int64_t MultiAgentProtocol::episodes_planned() const { return planned_episodes(s_, phase_); }

void MultiAgentProtocol::skip_training() {
  if (phase_ != Phase::Train) return;
  if (in_episode_) throw std::logic_error("skip_training() in the middle of an episode");
  if (phase_started_) interactions_.resize(phase_first_row_ + static_cast<std::size_t>(episode_));
  phase_ = Phase::Test;
  phase_started_ = false;
  episode_ = 0;
}

void MultiAgentProtocol::begin_phase() {
  const std::size_t n_stations = world().stations.size();
  const std::size_t n = agents_.size();
  const bool train = phase_ == Phase::Train;
  const std::int64_t planned = train ? s_.episodes : s_.test_episodes;
  for (Agent& a : agents_) {
    CycleContext& ctx = a.mind->context();
    a.mind->set_wall_clock(false);
    ctx.learning = train;
    ctx.exploring = train;
    ctx.episodes_planned = planned;
    if (train) {
      a.train = TrainRecord{};
      a.train.stations = n_stations;
      a.train.cell_visits.assign(static_cast<std::size_t>(a.world->width) * a.world->height, 0);
      a.train.best_weights = a.b.weights->value;
      a.train.episodes.reserve(static_cast<std::size_t>(planned));
      a.train.station_visits.assign(static_cast<std::size_t>(planned) * n_stations, 0);
    } else {
      // Every row made now, so that an episode's end copies into one (no allocation);
      // the rows not run are dropped at the phase's end.
      a.test = TestRecord{};
      TestRow blank;
      blank.station_visits.assign(n_stations, 0);
      a.test.tests.assign(static_cast<std::size_t>(planned), blank);
      a.test_row = blank;
    }
  }
  // The same for the interaction rows: made at the phase's start, filled in place.
  if (train) interactions_.clear();
  phase_first_row_ = interactions_.size();
  InteractionRow blank;
  blank.phase = phase_;
  blank.contested.assign(n_stations, 0);
  blank.held.assign(n_stations * n, 0);
  blank.denied.assign(n_stations * n, 0);
  interactions_.resize(interactions_.size() + static_cast<std::size_t>(planned), blank);
  irow_ = blank;
  episode_ = 0;
  phase_started_ = true;
}

void MultiAgentProtocol::begin_episode() {
  t_ = 0;
  const bool train = phase_ == Phase::Train;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = agents_[i];
    grid::GridState& s = a.b.world->value;
    a.mind->begin_episode();
    if (a.spec.fixed_start) {
      if (train) {
        grid::reset(*a.world, s, a.mind->rng());  // the need levels (and the same draws)
        const std::array<double, grid::kMaxNeeds> levels = s.level;  // place() clears s
        grid::place(*a.world, s, a.spec.start_x, a.spec.start_y, levels);
      } else {
        grid::place_at_homeostasis(*a.world, s, a.spec.start_x, a.spec.start_y);
      }
    } else if (train) {
      grid::reset(*a.world, s, a.mind->rng());
    } else {
      const auto k =
          static_cast<std::size_t>(episode_ + a.spec.test_offset) % grid::kTestStarts.size();
      const auto [x, y] = grid::kTestStarts[k];
      grid::place_at_homeostasis(*a.world, s, x, y);
    }
    a.alive = true;
    a.steps = 0;
    a.row = EpisodeRow{};
    a.row.epsilon = a.b.epsilon ? a.b.epsilon->value : 0.0;
    a.discount = 1.0;
    a.drive_sum = 0;
    a.held_station = -1;
    if (!train) {
      a.test_row.test = static_cast<int>(episode_);
      a.test_row.start_x = s.x;
      a.test_row.start_y = s.y;
      std::fill(a.test_row.station_visits.begin(), a.test_row.station_visits.end(), 0);
    }
  }
  std::fill(holders_.begin(), holders_.end(), 0);
  // The starts, in agent order: an agent starting in a station with a free place holds it.
  for (std::size_t i = 0; i < agents_.size(); ++i) update_holding(i);
  // Everyone's percepts of the start, the others included.
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = agents_[i];
    show_others(i);
    a.b.world->touch();
    a.mind->settle(*a.b.world);
  }
  irow_.phase = phase_;
  irow_.episode = episode_;
  irow_.encounters = 0;
  std::fill(irow_.contested.begin(), irow_.contested.end(), 0);
  std::fill(irow_.held.begin(), irow_.held.end(), 0);
  std::fill(irow_.denied.begin(), irow_.denied.end(), 0);
  in_episode_ = true;
}

void MultiAgentProtocol::show_others(std::size_t i) {
  grid::GridState& s = agents_[i].b.world->value;
  s.others = 0;
  s.occupied = 0;
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (k == i || !agents_[k].alive) continue;
    const grid::GridState& o = agents_[k].b.world->value;
    s.other_x[static_cast<std::size_t>(s.others)] = static_cast<std::int16_t>(o.x);
    s.other_y[static_cast<std::size_t>(s.others)] = static_cast<std::int16_t>(o.y);
    ++s.others;
  }
  const int mine = agents_[i].held_station;
  for (std::size_t j = 0; j < holders_.size(); ++j) {
    const std::int64_t cap = rules_.station_capacity[j];
    const int others = holders_[j] - (mine == static_cast<int>(j) ? 1 : 0);
    if (cap > 0 && others >= cap) s.occupied |= 1u << j;
  }
}

void MultiAgentProtocol::update_holding(std::size_t i) {
  Agent& a = agents_[i];
  const grid::GridState& s = a.b.world->value;
  const int now = a.alive && !s.dead ? s.station : -1;
  if (a.held_station >= 0 && a.held_station != now) {  // left it, or died
    --holders_[static_cast<std::size_t>(a.held_station)];
    a.held_station = -1;
  }
  if (now >= 0 && a.held_station != now) {
    const std::int64_t cap = rules_.station_capacity[static_cast<std::size_t>(now)];
    if (cap == 0 || holders_[static_cast<std::size_t>(now)] < cap) {
      ++holders_[static_cast<std::size_t>(now)];
      a.held_station = now;
    }
  }
}

bool MultiAgentProtocol::cycle() {
  const bool train = phase_ == Phase::Train;
  const std::size_t n = agents_.size();
  bool any_alive = false;
  for (std::size_t i = 0; i < n; ++i) {
    Agent& a = agents_[i];
    if (!a.alive) continue;
    show_others(i);
    const grid::GridState& s = a.b.world->value;
    a.mind->step();
    ++a.steps;
    if (s.station >= 0 && ((s.occupied >> s.station) & 1u) != 0)
      ++irow_.denied[static_cast<std::size_t>(s.station) * n + i];
    if (train) {
      ++a.train.cell_visits[static_cast<std::size_t>(s.x * a.world->height + s.y)];
      if (s.station >= 0)
        ++a.train.station_visits[static_cast<std::size_t>(episode_) * a.train.stations +
                                 static_cast<std::size_t>(s.station)];
      const double r = a.b.reward->value;
      a.row.reward += r;
      a.row.discounted_reward += a.discount * r;
      a.discount *= a.b.gamma;
      if (a.b.reward_want) a.row.reward_want += a.b.reward_want->value;
      if (a.b.reward_like) a.row.reward_like += a.b.reward_like->value;
    } else {
      if (s.station >= 0) ++a.test_row.station_visits[static_cast<std::size_t>(s.station)];
      a.drive_sum += a.b.drive->value;
      a.row.reward += a.b.reward->value;
    }
    if (s.dead) a.alive = false;  // leaves the world: frees its station, is no longer seen
    update_holding(i);
    const std::int64_t limit = train ? s_.max_steps : s_.test_max_steps;
    any_alive = any_alive || (a.alive && a.steps < limit);
  }
  ++t_;
  // What this step's end looks like: who holds which station, contests, encounters.
  for (std::size_t i = 0; i < n; ++i)
    if (agents_[i].held_station >= 0)
      ++irow_.held[static_cast<std::size_t>(agents_[i].held_station) * n + i];
  for (std::size_t j = 0; j < holders_.size(); ++j) {
    int inside = 0;
    for (const Agent& a : agents_)
      if (a.alive && a.b.world->value.station == static_cast<int>(j)) ++inside;
    const std::int64_t cap = rules_.station_capacity[j];
    if (cap > 0 && inside > cap) ++irow_.contested[j];
  }
  bool met = false;
  for (std::size_t i = 0; i < n && !met; ++i)
    for (std::size_t k = i + 1; k < n && !met; ++k)
      met = agents_[i].alive && agents_[k].alive &&
            agents_[i].b.world->value.x == agents_[k].b.world->value.x &&
            agents_[i].b.world->value.y == agents_[k].b.world->value.y;
  if (met) ++irow_.encounters;
  if (observers_ != nullptr)
    for (const auto& f : observers_->cycle) f(*agents_.front().mind);
  return !any_alive;
}

void MultiAgentProtocol::end_episode() {
  in_episode_ = false;
  const bool train = phase_ == Phase::Train;
  last_.phase = phase_;
  last_.reward = 0;
  last_.died = false;
  last_.episode = episode_;
  last_.steps = t_;
  for (const Agent& a : agents_) check_agent_finite(phase_, episode_, a);
  for (Agent& a : agents_) {
    const grid::GridState& s = a.b.world->value;
    a.mind->end_episode();
    if (train) {
      a.row.steps = a.steps;
      a.row.died = s.dead;
      if (!a.b.reward_want) a.row.reward_want = a.row.reward;
      a.train.total_steps += a.steps;
      a.train.episodes.push_back(a.row);
      const double per_step =
          a.steps > 0 ? a.row.reward / static_cast<double>(a.steps) : a.row.reward;
      if (per_step > a.train.best_reward_per_step) {
        a.train.best_reward_per_step = per_step;
        a.train.best_weights = a.b.weights->value;
      }
    } else {
      a.test_row.steps = a.steps;
      a.test_row.mean_drive = a.steps > 0 ? a.drive_sum / static_cast<double>(a.steps) : 0.0;
      a.test_row.final_energy = s.energy();
      a.test.tests[static_cast<std::size_t>(episode_)] = a.test_row;  // same sizes: a copy
    }
    last_.reward += a.row.reward;
    last_.died = last_.died || s.dead;
  }
  interactions_[phase_first_row_ + static_cast<std::size_t>(episode_)] = irow_;  // in place
  ++episode_;
  if (observers_ != nullptr)
    for (const auto& f : observers_->episode) f(last_);
  if (episode_ >= episodes_planned()) end_phase();
}

void MultiAgentProtocol::end_phase() {
  const Phase ended = phase_;
  // Rows made for episodes that did not run (a phase ended early) are dropped.
  interactions_.resize(phase_first_row_ + static_cast<std::size_t>(episode_));
  if (ended == Phase::Test)
    for (Agent& a : agents_) a.test.tests.resize(static_cast<std::size_t>(episode_));
  phase_ = ended == Phase::Train ? Phase::Test : Phase::Done;
  phase_started_ = false;
  episode_ = 0;
  if (observers_ != nullptr)
    for (const auto& f : observers_->phase) f(ended);
}

bool MultiAgentProtocol::step() { return EpisodicDriver::step(*this); }

bool MultiAgentProtocol::run_episode() { return EpisodicDriver::run_episode(*this); }

void MultiAgentProtocol::save_state(std::ostream& /*out*/) const {
  throw std::logic_error("protocol multi_agent has no checkpoints in this version");
}

void MultiAgentProtocol::load_state(std::istream& /*in*/) {
  throw std::logic_error("protocol multi_agent has no checkpoints in this version");
}

ProtocolType multi_agent_protocol_type() {
  return ProtocolType{
      multi_agent_manifest(), false,
      [](Mind& /*mind*/, const RunConfig& config) -> std::unique_ptr<Protocol> {
        if (config.architecture == nullptr)
          throw std::logic_error("protocol multi_agent: the run config names no architecture");
        return std::make_unique<MultiAgentProtocol>(*config.architecture, config);
      }};
}

}  // namespace mindgraph::experiment
