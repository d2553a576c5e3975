// The protocol `episodic` (episodic_protocol.hpp): its manifest, registration and state
// machine. Per cycle it reads a handful of values the world already holds (no allocation:
// the rows and accumulators are sized at the phase's start).
#include "mindgraph/experiment/episodic_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "builtin_parts.hpp"
#include "mindgraph/architecture.hpp"
#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/checkpoint.hpp"
#include "mindgraph/experiment/count_key.hpp"
#include "mindgraph/experiment/episodic_driver.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph::experiment {
namespace {

using detail::now_ns;
using detail::seconds_since;

// The fixed columns of each phase's table; the needs' and places' follow.
constexpr const char* kTrainColumns[] = {"episode", "steps", "reward",   "discounted_reward",
                                         "epsilon", "died",  "truncated"};
constexpr const char* kTestColumns[] = {"test", "start",     "steps",     "reward",
                                        "died", "truncated", "mean_drive"};
constexpr std::size_t kFixed = 7;  // both lists
static_assert(std::size(kTrainColumns) == kFixed && std::size(kTestColumns) == kFixed);

std::vector<std::string> columns_of(const char* const (&fixed)[kFixed], const World& world) {
  std::vector<std::string> c(std::begin(fixed), std::end(fixed));
  for (const WorldNeed& n : world.needs()) c.push_back("mean_" + n.name);
  for (const WorldNeed& n : world.needs()) c.push_back("final_" + n.name);
  for (const std::string& p : world.places()) c.push_back("in_" + p);
  return c;
}

[[noreturn]] void diverged(Phase phase, std::int64_t episode, const std::string& quantity,
                           double value) {
  throw RunDiverged(
      fmt::format("the run diverged in {} episode {}: {} is {} (the TD updates grew without "
                  "bound, or a value of the world is beyond a double's range). The numbers are "
                  "meaningless from here, so the run stops (incomplete)",
                  phase_name(phase), episode, quantity, value),
      phase_name(phase), episode, quantity, value);
}

}  // namespace

const ProtocolManifest& episodic_manifest() {
  static const ProtocolManifest m = [] {
    ProtocolManifest p;
    p.name = "episodic";
    p.doc =
        "Training then test episodes over any world that implements the World interface "
        "(docs/worlds.md, \"Any world\"): training episodes start where the world draws "
        "them (learning, exploring), test episodes at the world's fixed test starts when it "
        "has them (greedy, no learning). An episode ends when the world terminates or "
        "truncates it, or at the phase's step limit. Writes train.csv, test.csv, "
        "test_trace.csv and, with `weights` bound, the weights (docs/outputs.md).";
    ProtocolSettings defaults;
    defaults.episodes = 1000;
    defaults.max_steps = 1000;
    defaults.test_episodes = 10;
    defaults.test_max_steps = 1000;
    add_settings_keys(p, defaults,
                      {{"test_episodes",
                        "test episodes (the world's test starts, cycled; drawn starts when it "
                        "has none)"}});
    p.add_key(count_key("checkpoint_every", kDefaultCheckpointEvery,
                        "training episodes between two checkpoints (0: none; "
                        "docs/robustness.md)"));
    p.add_role<std::int64_t>("world",
                             "the world's step counter (declare it external: true): written "
                             "by motor.world after each step and by the protocol at each "
                             "reset, read by the world's sensors (sensing.observation, "
                             "sensing.need), so that they run after the world changed")
        .add_role<double>("reward", "the reward of each step (summed per episode)")
        .add_role<double>("epsilon", "the exploration rate (train.csv)", false)
        .add_role<double>("drive", "a drive, averaged over each test (test.csv)", false)
        .add_role<std::int64_t>("action", "the action executed (test_trace.csv)", false)
        .add_role<Matrix>("weights",
                          "the learner's weights (weights_last.csv, weights_best.csv; "
                          "evaluate loads them here); its writer's gamma discounts the reward",
                          false);
    p.train_measures = {
        {"discounted_reward", "the sum of gamma^t r_t over the episode (the learner's gamma)"},
        {"epsilon", "the exploration rate at the episode's start (0 when unbound)"},
        {"truncated", "1 when the world cut the episode short (its own time limit)"}};
    p.test_measures = {
        {"truncated", "1 when the world cut the episode short (its own time limit)"},
        {"mean_drive", "the bound drive averaged over the test's steps (0 when unbound)"}};
    return p;
  }();
  return m;
}

std::vector<std::string> world_trace_columns(const World& world) {
  std::vector<std::string> out;
  for (const WorldTraceField& f : world.trace_fields()) {
    if (!f.vector)
      out.push_back(f.name);
    else
      for (std::size_t i = 0; i < f.size; ++i) out.push_back(fmt::format("{}_{}", f.name, i));
  }
  return out;
}

EpisodicProtocol::EpisodicProtocol(Mind& mind, World& world, const RunConfig& config)
    : mind_(mind), world_(world) {
  s_ = settings_from(config);
  world_steps_ = config.bound<std::int64_t>("world");
  reward_ = config.bound<double>("reward");
  epsilon_ = config.bound<double>("epsilon");
  drive_ = config.bound<double>("drive");
  action_ = config.bound<std::int64_t>("action");
  weights_ = config.bound<Matrix>("weights");
  gamma_ = learner_gamma(mind, weights_);
  need_sums_.assign(world_.needs().size(), 0.0);
  place_steps_.assign(world_.places().size(), 0.0);
  last_.values.reserve(8);
  for (const WorldTraceField& f : world_.trace_fields())
    world_state_.resize(world_state_.size() + f.size, 0.0);
}

std::int64_t EpisodicProtocol::episodes_done() const {
  switch (phase_) {
    case Phase::Train:
      return static_cast<std::int64_t>(train_.episodes.rows());
    case Phase::Test:
      return static_cast<std::int64_t>(test_.rows());
    case Phase::Done:
      return 0;
  }
  return 0;
}

std::int64_t EpisodicProtocol::episodes_planned() const { return planned_episodes(s_, phase_); }

void EpisodicProtocol::resume_training(EpisodicTrainRecord record) {
  const auto columns = columns_of(kTrainColumns, world_);
  const auto done = static_cast<std::int64_t>(record.episodes.rows());
  if (record.episodes.columns != columns || done > s_.episodes ||
      (weights_ != nullptr && (record.best_weights.rows() != weights_->value.rows() ||
                               record.best_weights.cols() != weights_->value.cols())))
    throw std::invalid_argument(fmt::format(
        "the training record to continue ({} episodes, {} columns) does not fit this run ({} "
        "episodes, {} columns)",
        done, record.episodes.columns.size(), s_.episodes, columns.size()));
  EpisodicDriver::adopt_training(*this, std::move(record));
}

void EpisodicProtocol::skip_training() { EpisodicDriver::skip_training(*this); }

void EpisodicProtocol::begin_phase() {
  CycleContext& ctx = mind_.context();
  mind_.set_wall_clock(false);
  phase_t0_ns_ = now_ns();
  if (phase_ == Phase::Train) {
    if (!resumed_) {
      train_ = EpisodicTrainRecord{};
      train_.episodes.columns = columns_of(kTrainColumns, world_);
      if (weights_ != nullptr) train_.best_weights = weights_->value;
      wall_before_ = 0;
    }
    train_.episodes.values.reserve(static_cast<std::size_t>(s_.episodes) *
                                   train_.episodes.columns.size());
    row_.assign(train_.episodes.columns.size(), 0.0);
    if (sample_train_world_ && !world_state_.empty())
      train_.world_rows.reserve(3 * static_cast<std::size_t>(s_.max_steps + 1) *
                                (2 + world_state_.size()));
    ctx.learning = true;
    ctx.exploring = true;
    ctx.episodes_planned = s_.episodes;
    if (recorder_) recorder_->begin_train(s_.episodes);
  } else {
    test_ = EpisodeTable{};
    test_.columns = columns_of(kTestColumns, world_);
    test_.values.reserve(static_cast<std::size_t>(s_.test_episodes) * test_.columns.size());
    row_.assign(test_.columns.size(), 0.0);
    ctx.learning = false;
    ctx.exploring = false;
    ctx.episodes_planned = s_.test_episodes;
    if (trace_) {
      std::string header = "test,step,action,reward";
      for (const WorldNeed& n : world_.needs()) header += "," + n.name;
      header += ",place\n";
      trace_->write(header);
    }
    if (world_trace_ != nullptr && !world_.trace_fields().empty()) {
      std::string header = "test,step";
      for (const std::string& c : world_trace_columns(world_)) header += "," + c;
      world_trace_->write(header + "\n");
    }
    if (recorder_) recorder_->begin_test();
  }
  last_.measures = &episode_measures(phase_);
  last_.values.assign(last_.measures->size(), 0.0);
  phase_started_ = true;
}

void EpisodicProtocol::begin_episode() {
  t_ = 0;
  mind_.begin_episode();
  if (phase_ == Phase::Train) {
    world_.reset(mind_.rng());
    epsilon0_ = epsilon_ != nullptr ? epsilon_->value : 0.0;
    const auto e = static_cast<std::int64_t>(train_.episodes.rows());
    sampling_ = sample_train_world_ && !world_state_.empty() &&
                (e == 0 || e == (s_.episodes - 1) / 2 || e == s_.episodes - 1);
    if (sampling_) {
      // Room for the whole episode's rows now, so its steps do not grow the vector (capped:
      // a huge step limit only grows it past the cap).
      const auto steps = static_cast<std::size_t>(std::min<std::int64_t>(s_.max_steps, 1 << 16));
      train_.world_rows.reserve(train_.world_rows.size() + (steps + 1) * (2 + world_state_.size()));
    }
    world_sample_row();  // step 0: the start
  } else {
    test_index_ = static_cast<std::int64_t>(test_.rows());
    const std::size_t starts = world_.test_start_count();
    if (starts > 0)
      world_.reset_to_test_start(static_cast<std::size_t>(test_index_) % starts);
    else
      world_.reset(mind_.rng());
    drive_sum_ = 0;
    world_trace_row();  // step 0: the start
  }
  world_steps_->value = 0;
  world_steps_->touch();
  mind_.settle(*world_steps_);
  reward_sum_ = 0;
  discounted_ = 0;
  discount_ = 1.0;
  std::fill(need_sums_.begin(), need_sums_.end(), 0.0);
  std::fill(place_steps_.begin(), place_steps_.end(), 0.0);
  in_episode_ = true;
}

inline bool EpisodicProtocol::cycle() {
  mind_.step();
  ++t_;
  const double reward = reward_->value;
  reward_sum_ += reward;
  const auto levels = world_.need_levels();
  for (std::size_t i = 0; i < need_sums_.size() && i < levels.size(); ++i)
    need_sums_[i] += levels[i];
  const int place = world_.place();
  if (place >= 0 && static_cast<std::size_t>(place) < place_steps_.size())
    place_steps_[static_cast<std::size_t>(place)] += 1;
  if (phase_ == Phase::Train) {
    discounted_ += discount_ * reward;
    discount_ *= gamma_;
    if (recorder_) recorder_->train_step();
    if (sampling_) world_sample_row();
  } else {
    if (drive_ != nullptr) drive_sum_ += drive_->value;
    if (trace_) {
      fmt::format_to(std::back_inserter(trace_buffer_), "{},{},{},{}", test_index_, t_,
                     action_ != nullptr ? action_->value : -1, reward);
      for (const double level : levels)
        fmt::format_to(std::back_inserter(trace_buffer_), ",{}", level);
      fmt::format_to(std::back_inserter(trace_buffer_), ",{}\n", place);
      if (trace_buffer_.size() > (1 << 20)) flush_trace();
    }
    world_trace_row();
    if (recorder_) recorder_->test_step(test_index_, t_);
  }
  if (observers_ != nullptr)
    for (const auto& f : observers_->cycle) f(mind_);
  const std::int64_t limit = phase_ == Phase::Train ? s_.max_steps : s_.test_max_steps;
  return world_.terminated() || world_.truncated() || t_ >= limit;
}

void EpisodicProtocol::flush_trace() {
  if (trace_ && !trace_buffer_.empty()) trace_->write(trace_buffer_);
  trace_buffer_.clear();
  if (world_trace_ != nullptr && !world_buffer_.empty()) world_trace_->write(world_buffer_);
  world_buffer_.clear();
}

void EpisodicProtocol::world_sample_row() {
  if (!sampling_) return;
  world_.trace_state(world_state_);
  std::vector<double>& rows = train_.world_rows;
  rows.push_back(static_cast<double>(train_.episodes.rows()));
  rows.push_back(static_cast<double>(t_));
  rows.insert(rows.end(), world_state_.begin(), world_state_.end());
}

void EpisodicProtocol::world_trace_row() {
  if (world_trace_ == nullptr || world_state_.empty()) return;
  world_.trace_state(world_state_);
  fmt::format_to(std::back_inserter(world_buffer_), "{},{}", test_index_, t_);
  for (const double v : world_state_) fmt::format_to(std::back_inserter(world_buffer_), ",{}", v);
  world_buffer_.push_back('\n');
  if (world_buffer_.size() > (1 << 20)) flush_trace();
}

void EpisodicProtocol::check_finite(std::int64_t episode) const {
  if (weights_ != nullptr) {
    const Matrix& w = weights_->value;
    for (Eigen::Index i = 0; i < w.size(); ++i)
      if (!std::isfinite(w.data()[i])) diverged(phase_, episode, "a weight", w.data()[i]);
  }
  if (!std::isfinite(reward_sum_)) diverged(phase_, episode, "the episode's reward", reward_sum_);
  for (const double s : need_sums_)
    if (!std::isfinite(s)) diverged(phase_, episode, "a need's summed level", s);
}

void EpisodicProtocol::end_episode() {
  in_episode_ = false;
  const bool died = world_.died();
  const bool truncated = world_.truncated();
  const double steps = static_cast<double>(t_);
  const auto levels = world_.need_levels();
  const std::size_t needs = need_sums_.size();
  const bool training = phase_ == Phase::Train;
  const std::int64_t index =
      training ? static_cast<std::int64_t>(train_.episodes.rows()) : test_index_;
  check_finite(index);
  row_[0] = static_cast<double>(index);
  if (training) {  // episode, steps, reward, discounted_reward, epsilon, died, truncated
    row_[1] = steps;
    row_[2] = reward_sum_;
    row_[3] = discounted_;
    row_[4] = epsilon0_;
    row_[5] = died ? 1.0 : 0.0;
    row_[6] = truncated ? 1.0 : 0.0;
  } else {  // test, start, steps, reward, died, truncated, mean_drive
    const std::size_t starts = world_.test_start_count();
    row_[1] = starts > 0 ? static_cast<double>(static_cast<std::size_t>(index) % starts) : -1.0;
    row_[2] = steps;
    row_[3] = reward_sum_;
    row_[4] = died ? 1.0 : 0.0;
    row_[5] = truncated ? 1.0 : 0.0;
    row_[6] = t_ > 0 ? drive_sum_ / steps : 0.0;
  }
  for (std::size_t i = 0; i < needs; ++i) {
    row_[kFixed + i] = t_ > 0 ? need_sums_[i] / steps : 0.0;
    row_[kFixed + needs + i] = i < levels.size() ? levels[i] : 0.0;
  }
  for (std::size_t p = 0; p < place_steps_.size(); ++p)
    row_[kFixed + 2 * needs + p] = place_steps_[p];
  mind_.end_episode();

  last_.phase = phase_;
  last_.episode = index;
  last_.steps = t_;
  last_.reward = reward_sum_;
  last_.died = died;
  if (training) {
    train_.episodes.values.insert(train_.episodes.values.end(), row_.begin(), row_.end());
    train_.total_steps += t_;
    if (weights_ != nullptr) {
      const double per_step = t_ > 0 ? reward_sum_ / steps : reward_sum_;
      if (per_step > train_.best_reward_per_step) {
        train_.best_reward_per_step = per_step;
        train_.best_weights = weights_->value;  // same shape: no allocation
      }
    }
    train_.wall_seconds = wall_before_ + seconds_since(phase_t0_ns_);
    if (recorder_) recorder_->end_train_episode(index);
    last_.values[0] = discounted_;
    last_.values[1] = epsilon0_;
    last_.values[2] = truncated ? 1.0 : 0.0;
  } else {
    test_.values.insert(test_.values.end(), row_.begin(), row_.end());
    last_.values[0] = truncated ? 1.0 : 0.0;
    last_.values[1] = row_[6];
  }
  if (observers_ != nullptr)
    for (const auto& f : observers_->episode) f(last_);
  if (episodes_done() >= episodes_planned()) end_phase();
}

bool EpisodicProtocol::step() { return EpisodicDriver::step(*this); }

bool EpisodicProtocol::run_episode() { return EpisodicDriver::run_episode(*this); }

// --- checkpoints ----------------------------------------------------------------------------

void EpisodicProtocol::save_state(std::ostream& out) const {
  using namespace state_io;
  put<std::uint64_t>(out, train_.episodes.columns.size());
  for (const std::string& c : train_.episodes.columns) put_string(out, c);
  put<std::uint64_t>(out, train_.episodes.values.size());
  for (const double v : train_.episodes.values) put(out, v);
  put(out, train_.total_steps);
  put(out, train_.wall_seconds);
  put(out, train_.best_reward_per_step);
  put_dense(out, train_.best_weights);
  put<std::uint64_t>(out, train_.recorded_episodes.size());
  for (const std::int64_t e : train_.recorded_episodes) put(out, e);
  put<std::uint64_t>(out, train_.recorded_values.size());
  for (const double v : train_.recorded_values) put(out, v);
  put<std::uint64_t>(out, train_.world_rows.size());
  for (const double v : train_.world_rows) put(out, v);
}

void EpisodicProtocol::load_state(std::istream& in) { resume_training(read_record(in)); }

EpisodicTrainRecord EpisodicProtocol::read_record(std::istream& in) {
  using namespace state_io;
  EpisodicTrainRecord r;
  const auto limit = [&in](std::uint64_t n, std::size_t size) {
    return checked_count(in, n, size);
  };
  r.episodes.columns.resize(limit(get<std::uint64_t>(in), 8));
  for (std::string& c : r.episodes.columns) c = get_string(in);
  r.episodes.values.resize(limit(get<std::uint64_t>(in), 8));
  for (double& v : r.episodes.values) get(in, v);
  if (!r.episodes.columns.empty() && r.episodes.values.size() % r.episodes.columns.size() != 0)
    throw std::runtime_error("the training table is not a whole number of rows");
  get(in, r.total_steps);
  get(in, r.wall_seconds);
  get(in, r.best_reward_per_step);
  get_dense_resized(in, r.best_weights);
  r.recorded_episodes.resize(limit(get<std::uint64_t>(in), 8));
  for (std::int64_t& e : r.recorded_episodes) get(in, e);
  r.recorded_values.resize(limit(get<std::uint64_t>(in), 8));
  for (double& v : r.recorded_values) get(in, v);
  // The sampled training episodes' world rows (checkpoints written before them end here).
  if (in.peek() != std::char_traits<char>::eof()) {
    r.world_rows.resize(limit(get<std::uint64_t>(in), 8));
    for (double& v : r.world_rows) get(in, v);
  }
  return r;
}

// --- what the layers above ask --------------------------------------------------------------

RunEstimate EpisodicProtocol::estimate(bool training, std::int64_t checkpoint_every) const {
  RunEstimate e;
  const double train_steps =
      training ? static_cast<double>(s_.episodes) * static_cast<double>(s_.max_steps) : 0.0;
  const double test_steps =
      static_cast<double>(s_.test_episodes) * static_cast<double>(s_.test_max_steps);
  e.steps = train_steps + test_steps;
  e.seconds = e.steps / kEstimatedStepsPerSecond;
  const double columns =
      static_cast<double>(kFixed + 2 * world_.needs().size() + world_.places().size());
  const double weights = weights_ != nullptr ? static_cast<double>(weights_->value.size()) : 0.0;
  const double record = (training ? static_cast<double>(s_.episodes) : 0.0) * columns * 8;
  // A trace row: the step's numbers as text, ~16 bytes each.
  const double trace = test_steps * (5.0 + static_cast<double>(world_.needs().size())) * 16;
  // test_world.csv and train_world.csv: the world's fields, when it shows its state.
  const double fields = static_cast<double>(world_state_.size());
  const double world_rows =
      fields > 0 ? (test_steps + (training ? 3.0 * static_cast<double>(s_.max_steps) : 0.0)) *
                       (2.0 + fields) * 16
                 : 0.0;
  const double checkpoint = checkpoint_every > 0 ? 2 * (record + 2 * weights * 8) : 0.0;
  e.disk_bytes = record * 3 + trace + world_rows + weights * 8 * 2 * 25 + checkpoint;
  e.memory_bytes = record + 2 * weights * 8 + checkpoint;
  return e;
}

nlohmann::ordered_json EpisodicProtocol::describe_world() const {
  nlohmann::ordered_json w;
  w["actions"] = world_.action_count();
  w["observation_size"] = world_.observation_size();
  nlohmann::ordered_json needs = nlohmann::ordered_json::array();
  for (const WorldNeed& n : world_.needs())
    needs.push_back(
        {{"name", n.name}, {"max", n.max}, {"min", n.min}, {"homeostasis", n.homeostasis}});
  w["needs"] = std::move(needs);
  w["places"] = world_.places();
  w["test_starts"] = world_.test_start_count();
  // The world's own picture (the arena's geometry) and the fields its frames carry.
  if (const std::string picture = world_.picture_json(); !picture.empty()) {
    w["picture"] = nlohmann::ordered_json::parse(picture);
    nlohmann::ordered_json fields = nlohmann::ordered_json::array();
    for (const WorldTraceField& f : world_.trace_fields())
      fields.push_back({{"name", f.name}, {"size", f.size}, {"vector", f.vector}});
    w["trace_fields"] = std::move(fields);
  }
  return w;
}

namespace {
// The live page's picture of any world: its need levels, the place the agent is in, the
// episode's step and death (copied: a frame outlives the run).
class NeedsSnapshot final : public WorldSnapshot {
 public:
  explicit NeedsSnapshot(const World& world)
      : world_(&world), levels_(world.needs().size(), 0.0), fields_(world.trace_fields()) {
    std::size_t n = 0;
    for (const WorldTraceField& f : fields_) n += f.size;
    state_.assign(n, 0.0);
  }
  void capture(Phase /*phase*/) override {
    const auto levels = world_->need_levels();
    for (std::size_t i = 0; i < levels_.size() && i < levels.size(); ++i) levels_[i] = levels[i];
    if (!state_.empty()) world_->trace_state(state_);
    place_ = world_->place();
    step_ = world_->steps();
    dead_ = world_->died();
  }
  void copy_from(const WorldSnapshot& other) override {
    const auto& o = static_cast<const NeedsSnapshot&>(other);
    std::copy(o.levels_.begin(), o.levels_.end(), levels_.begin());
    std::copy(o.state_.begin(), o.state_.end(), state_.begin());
    place_ = o.place_;
    step_ = o.step_;
    dead_ = o.dead_;
  }
  std::unique_ptr<WorldSnapshot> clone() const override {
    return std::make_unique<NeedsSnapshot>(*this);
  }
  void to_json(nlohmann::json& frame) const override {
    frame["world"] = {
        {"needs", levels_},
        {"energy", levels_.empty() ? nlohmann::json(nullptr) : nlohmann::json(levels_[0])},
        {"place", place_},
        {"step", step_},
        {"dead", dead_}};
    // The world's own fields (the arena: x, y, heading, rays, fill), by name.
    std::size_t j = 0;
    for (const WorldTraceField& f : fields_) {
      if (f.vector)
        frame["world"][f.name] =
            std::vector<double>(state_.begin() + static_cast<std::ptrdiff_t>(j),
                                state_.begin() + static_cast<std::ptrdiff_t>(j + f.size));
      else
        frame["world"][f.name] = state_[j];
      j += f.size;
    }
    frame["visits"] = nullptr;
  }

 private:
  const World* world_;  // read by capture() only, while the run lives
  std::vector<double> levels_;
  std::vector<WorldTraceField> fields_;  // a copy of the world's: a frame outlives the run
  std::vector<double> state_;            // its trace_state(), sized once
  int place_ = -1;
  std::int64_t step_ = 0;
  bool dead_ = false;
};

}  // namespace

ProtocolType episodic_protocol_type() {
  return ProtocolType{
      episodic_manifest(), false,
      [](Mind& mind, const RunConfig& config) -> std::unique_ptr<Protocol> {
        World* world = mind.find_service<World>();
        if (world == nullptr) {
          SourceLocation where;
          if (config.architecture != nullptr) where = config.architecture->locate("world");
          throw InputError(Diagnostic{where,
                                      "protocol 'episodic' drives a world that implements the "
                                      "World interface, and this file's world provides none",
                                      "world: {type: T} of a world type that offers the World "
                                      "service (`mindgraph worlds`), or run.protocol: "
                                      "grid_episodic for the grid",
                                      {}});
        }
        return std::make_unique<EpisodicProtocol>(mind, *world, config);
      }};
}

std::unique_ptr<WorldSnapshot> EpisodicProtocol::make_world_snapshot() const {
  return std::make_unique<NeedsSnapshot>(world_);
}

}  // namespace mindgraph::experiment
