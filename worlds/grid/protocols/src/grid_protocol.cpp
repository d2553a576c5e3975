#include "mindgraph/experiment/grid_protocol.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "mindgraph/experiment/atomic_file.hpp"
#include "mindgraph/experiment/grid_checkpoint.hpp"
#include "mindgraph/experiment/recorder.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/grid/test_starts.hpp"

namespace mindgraph::experiment {
namespace {
using detail::now_ns;
using detail::seconds_since;

[[noreturn]] void diverged(Phase phase, std::int64_t episode, const std::string& quantity,
                           double value, const char* cause) {
  throw RunDiverged(fmt::format("the run diverged in {} episode {}: {} is {} ({}). The numbers "
                                "are meaningless from here, so the run stops (incomplete); "
                                "resuming would diverge again at the same episode",
                                phase_name(phase), episode, quantity, value, cause),
                    phase_name(phase), episode, quantity, value);
}
}  // namespace

// Non-finite values are looked for once per episode (a few hundred numbers), not per step:
// once a weight is NaN every later Q-value, choice and weight is too, so the episode where
// it shows is the one to name.
// The world's numbers are looked at first: a drive or reward beyond a double's range makes
// the weights NaN too, and its cause is the world (metabolism: 1e308), not the learning rate.
void GridProtocol::check_finite(std::int64_t episode) const {
  const double drive = b_.drive->value;
  if (!std::isfinite(drive)) diverged(phase_, episode, "the drive", drive, kWorldCause);
  if (!std::isfinite(row_.reward))
    diverged(phase_, episode, "the episode's reward", row_.reward, kWorldCause);
  if (phase_ == Phase::Test && !std::isfinite(drive_sum_))
    diverged(phase_, episode, "the episode's summed drive", drive_sum_, kWorldCause);
  // Finite but beyond any homeostatic scale (metabolism: 1e308 gives a reward of -1e308,
  // whose TD update overflows the weights): the world, not the learning rate, is the cause.
  constexpr double kAbsurd = 1e150;
  const bool world_absurd = std::fabs(drive) > kAbsurd || std::fabs(row_.reward) > kAbsurd;
  const auto& w = b_.weights->value;
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!std::isfinite(w.data()[i]))
      diverged(phase_, episode, "a weight", w.data()[i],
               world_absurd ? kWorldCause : kLearningCause);
}

namespace {
// The measures of an episode, in the order of EpisodeStats::values (train, then test):
// the manifest's train_measures and test_measures (settings.cpp).
enum TrainMeasure { kDiscounted, kWant, kLike, kEpsilon, kTrainMeasures };
enum TestMeasure { kMeanDrive, kFinalEnergy, kTestMeasures };
}  // namespace

GridProtocol::GridProtocol(Mind& mind, const grid::GridWorldConfig& world, Bindings bindings,
                           ProtocolSettings settings)
    : mind_(mind), world_(world), b_(bindings), s_(settings) {}

std::int64_t GridProtocol::episodes_done() const {
  switch (phase_) {
    case Phase::Train:
      return static_cast<std::int64_t>(train_.episodes.size());
    case Phase::Test:
      return static_cast<std::int64_t>(test_.tests.size());
    case Phase::Done:
      return 0;
  }
  return 0;
}

std::int64_t GridProtocol::episodes_planned() const { return planned_episodes(s_, phase_); }

void GridProtocol::restart(const ProtocolSettings& settings, Phase phase) {
  EpisodicDriver::restart(*this, settings, phase);
}

void GridProtocol::resume_training(TrainRecord rec) {
  const std::size_t n_stations = world_.stations.size();
  const std::size_t cells = static_cast<std::size_t>(world_.width) * world_.height;
  const auto first = static_cast<std::int64_t>(rec.episodes.size());
  if (first > s_.episodes || rec.stations != n_stations || rec.cell_visits.size() != cells ||
      rec.station_visits.size() != static_cast<std::size_t>(first) * n_stations ||
      rec.best_weights.rows() != b_.weights->value.rows() ||
      rec.best_weights.cols() != b_.weights->value.cols())
    throw std::invalid_argument(fmt::format(
        "the training record to continue ({} episodes, {} stations, {} cells) does not fit "
        "this run ({} episodes, {} stations, {} cells)",
        first, rec.stations, rec.cell_visits.size(), s_.episodes, n_stations, cells));
  EpisodicDriver::adopt_training(*this, std::move(rec));
}

void GridProtocol::skip_training() { EpisodicDriver::skip_training(*this); }

void GridProtocol::begin_phase() {
  CycleContext& ctx = mind_.context();
  mind_.set_wall_clock(false);  // nobody reads wall stamps in a run; saves a clock per cycle
  phase_t0_ns_ = now_ns();
  if (phase_ == Phase::Train) {
    const std::size_t n_stations = world_.stations.size();
    if (!resumed_) {
      train_ = TrainRecord{};
      train_.stations = n_stations;
      train_.cell_visits.assign(static_cast<std::size_t>(world_.width) * world_.height, 0);
      train_.best_weights = b_.weights->value;
      wall_before_ = 0;
    }
    train_.episodes.reserve(static_cast<std::size_t>(s_.episodes));
    train_.station_visits.resize(static_cast<std::size_t>(s_.episodes) * n_stations, 0);
    ctx.learning = true;
    ctx.exploring = true;
    ctx.episodes_planned = s_.episodes;
    if (recorder_) recorder_->begin_train(s_.episodes);
    last_.values.assign(kTrainMeasures, 0.0);
  } else {
    test_ = TestRecord{};
    test_.tests.reserve(static_cast<std::size_t>(s_.test_episodes));  // no growth per episode
    ctx.learning = false;
    ctx.exploring = false;
    ctx.episodes_planned = s_.test_episodes;
    if (trace_) trace_->write("test,step,x,y,action,energy,drive,reward\n");
    if (recorder_) recorder_->begin_test();
    last_.values.assign(kTestMeasures, 0.0);
  }
  last_.measures = &episode_measures(phase_);
  phase_started_ = true;
}

void GridProtocol::begin_episode() {
  grid::GridState& state = b_.world->value;
  t_ = 0;
  if (phase_ == Phase::Train) {
    const auto e = static_cast<std::int64_t>(train_.episodes.size());
    mind_.begin_episode();
    grid::reset(world_, state, mind_.rng());
    b_.world->touch();
    mind_.settle(*b_.world);
    row_ = EpisodeRow{};
    row_.epsilon = b_.epsilon ? b_.epsilon->value : 0.0;
    station_row_ = train_.station_visits.data() + e * static_cast<std::int64_t>(train_.stations);
    discount_ = 1.0;
  } else {
    const auto i = static_cast<std::int64_t>(test_.tests.size());
    const auto [x, y] = grid::kTestStarts[static_cast<std::size_t>(i) % grid::kTestStarts.size()];
    mind_.begin_episode();
    grid::place_at_homeostasis(world_, state, x, y);
    b_.world->touch();
    mind_.settle(*b_.world);
    test_row_ = TestRow{};
    test_row_.test = static_cast<int>(i);
    test_row_.start_x = x;
    test_row_.start_y = y;
    test_row_.station_visits.assign(world_.stations.size(), 0);
    drive_sum_ = 0;
    row_ = EpisodeRow{};
  }
  in_episode_ = true;
}

inline void GridProtocol::notify_cycle() const {
  if (observers_ != nullptr)
    for (const auto& f : observers_->cycle) f(mind_);
}

inline bool GridProtocol::cycle() {
  const grid::GridState& state = b_.world->value;
  mind_.step();
  ++t_;
  if (phase_ == Phase::Train) {
    ++train_.cell_visits[static_cast<std::size_t>(state.x * world_.height + state.y)];
    if (state.station >= 0) ++station_row_[state.station];
    const double reward = b_.reward->value;
    row_.reward += reward;
    row_.discounted_reward += discount_ * reward;
    discount_ *= b_.gamma;
    if (b_.reward_want) row_.reward_want += b_.reward_want->value;
    if (b_.reward_like) row_.reward_like += b_.reward_like->value;
    if (recorder_) recorder_->train_step();
  } else {
    if (state.station >= 0) ++test_row_.station_visits[static_cast<std::size_t>(state.station)];
    drive_sum_ += b_.drive->value;
    row_.reward += b_.reward->value;
    if (trace_) {
      fmt::format_to(std::back_inserter(trace_buffer_), "{},{},{},{},{},{},{},{}\n", test_row_.test,
                     t_, state.x, state.y, b_.action->value, state.energy(), b_.drive->value,
                     b_.reward->value);
      if (trace_buffer_.size() > (1 << 20)) flush_trace();
    }
    if (recorder_) recorder_->test_step(test_row_.test, t_);
  }
  notify_cycle();
  const std::int64_t limit = phase_ == Phase::Train ? s_.max_steps : s_.test_max_steps;
  return state.dead || t_ >= limit;
}

void GridProtocol::flush_trace() {
  if (trace_ && !trace_buffer_.empty()) trace_->write(trace_buffer_);
  trace_buffer_.clear();
}

void GridProtocol::end_episode() {
  const grid::GridState& state = b_.world->value;
  in_episode_ = false;
  last_.phase = phase_;
  last_.steps = t_;
  last_.died = state.dead;
  check_finite(phase_ == Phase::Train ? static_cast<std::int64_t>(train_.episodes.size())
                                      : static_cast<std::int64_t>(test_.tests.size()));
  if (phase_ == Phase::Train) {
    row_.steps = t_;
    row_.died = state.dead;
    if (!b_.reward_want) row_.reward_want = row_.reward;
    train_.total_steps += t_;
    mind_.end_episode();
    last_.episode = static_cast<std::int64_t>(train_.episodes.size());
    train_.episodes.push_back(row_);
    const double per_step = t_ > 0 ? row_.reward / static_cast<double>(t_) : row_.reward;
    if (per_step > train_.best_reward_per_step) {
      train_.best_reward_per_step = per_step;
      train_.best_weights = b_.weights->value;  // same shape: no allocation
    }
    train_.wall_seconds = wall_before_ + seconds_since(phase_t0_ns_);
    if (recorder_) recorder_->end_train_episode(last_.episode);
    last_.reward = row_.reward;
    last_.values[kDiscounted] = row_.discounted_reward;
    last_.values[kWant] = row_.reward_want;
    last_.values[kLike] = row_.reward_like;
    last_.values[kEpsilon] = row_.epsilon;
  } else {
    test_row_.steps = t_;
    test_row_.mean_drive = t_ > 0 ? drive_sum_ / static_cast<double>(t_) : 0.0;
    test_row_.final_energy = state.energy();
    mind_.end_episode();
    last_.episode = test_row_.test;
    last_.reward = row_.reward;
    last_.values[kMeanDrive] = test_row_.mean_drive;
    last_.values[kFinalEnergy] = test_row_.final_energy;
    test_.tests.push_back(std::move(test_row_));
  }
  if (observers_ != nullptr)
    for (const auto& f : observers_->episode) f(last_);
  const bool phase_over = phase_ == Phase::Train
                              ? static_cast<std::int64_t>(train_.episodes.size()) >= s_.episodes
                              : static_cast<std::int64_t>(test_.tests.size()) >= s_.test_episodes;
  if (phase_over) end_phase();
}

bool GridProtocol::step() { return EpisodicDriver::step(*this); }

bool GridProtocol::run_episode() { return EpisodicDriver::run_episode(*this); }

void GridProtocol::save_state(std::ostream& out) const { write_train_record(out, train_); }

void GridProtocol::load_state(std::istream& in) { resume_training(read_train_record(in)); }

// --- whole phases ---------------------------------------------------------------------------

TrainRecord GridProtocol::train(const ProtocolSettings& s, const ProgressFn& progress,
                                const std::atomic<bool>* stop) {
  TrainHooks hooks;
  hooks.stop = stop;
  return train(s, progress, hooks);
}

TrainRecord GridProtocol::train(const ProtocolSettings& s, const ProgressFn& progress,
                                const TrainHooks& hooks) {
  return EpisodicDriver::train(*this, s, progress, hooks);
}

TestRecord GridProtocol::test(const ProtocolSettings& s, AtomicFile* trace,
                              const std::atomic<bool>* stop) {
  test_.interrupted = EpisodicDriver::test(*this, s, trace, stop);
  return test_;
}

}  // namespace mindgraph::experiment
