#include "mindgraph/experiment/grid_protocol.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "mindgraph/grid/test_starts.hpp"
#include "mindgraph/experiment/atomic_file.hpp"

namespace mindgraph::experiment {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

GridProtocol::GridProtocol(Mind& mind, const grid::GridWorldConfig& world, Bindings bindings)
    : mind_(mind), world_(world), b_(bindings) {}

TrainRecord GridProtocol::train(const ProtocolSettings& s, const ProgressFn& progress,
                                const std::atomic<bool>* stop) {
  TrainHooks hooks;
  hooks.stop = stop;
  return train(s, progress, hooks);
}

TrainRecord GridProtocol::train(const ProtocolSettings& s, const ProgressFn& progress,
                                const TrainHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::atomic<bool>* stop = hooks.stop;
  TrainRecord rec;
  const std::size_t n_stations = world_.stations.size();
  const std::size_t cells = static_cast<std::size_t>(world_.width) * world_.height;
  std::int64_t first = 0;
  double wall_before = 0;
  if (hooks.resume_from != nullptr) {
    rec = std::move(*hooks.resume_from);
    first = static_cast<std::int64_t>(rec.episodes.size());
    wall_before = rec.wall_seconds;
    if (first > s.episodes || rec.stations != n_stations || rec.cell_visits.size() != cells ||
        rec.station_visits.size() != static_cast<std::size_t>(first) * n_stations ||
        rec.best_weights.rows() != b_.weights->value.rows() ||
        rec.best_weights.cols() != b_.weights->value.cols())
      throw std::invalid_argument(fmt::format(
          "the training record to continue ({} episodes, {} stations, {} cells) does not fit "
          "this run ({} episodes, {} stations, {} cells)",
          first, rec.stations, rec.cell_visits.size(), s.episodes, n_stations, cells));
    rec.interrupted = false;
  } else {
    rec.stations = n_stations;
    rec.cell_visits.assign(cells, 0);
    rec.best_weights = b_.weights->value;
  }
  rec.episodes.reserve(static_cast<std::size_t>(s.episodes));
  rec.station_visits.resize(static_cast<std::size_t>(s.episodes) * n_stations, 0);
  const auto checkpoint = [&] {
    if (!hooks.checkpoint) return;
    rec.wall_seconds = wall_before + seconds_since(t0);
    hooks.checkpoint(rec);
  };

  CycleContext& ctx = mind_.context();
  ctx.learning = true;
  ctx.exploring = true;
  ctx.episodes_planned = s.episodes;
  mind_.set_wall_clock(false);  // nobody reads wall stamps in a run; saves a clock per cycle
  grid::GridState& state = b_.world->value;
  const double& reward = b_.reward->value;
  const double* want = b_.reward_want ? &b_.reward_want->value : nullptr;
  const double* like = b_.reward_like ? &b_.reward_like->value : nullptr;
  const std::int64_t height = world_.height;

  const std::int64_t every = hooks.checkpoint_every;
  // A fresh run checkpoints before its first episode too: the run's identity is on disk
  // from the start, so `--resume DIR` alone works however early the run was killed.
  if (every > 0 && hooks.resume_from == nullptr) checkpoint();
  for (std::int64_t e = first; e < s.episodes; ++e) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      rec.interrupted = true;
      checkpoint();
      break;
    }
    if (every > 0 && e > first && e % every == 0) checkpoint();
    mind_.begin_episode();
    grid::reset(world_, state, mind_.rng());
    b_.world->touch();
    mind_.settle(*b_.world);
    EpisodeRow row;
    row.epsilon = b_.epsilon ? b_.epsilon->value : 0.0;
    std::int64_t* station_row = rec.station_visits.data() + e * static_cast<std::int64_t>(n_stations);
    double discount = 1.0;
    std::int64_t t = 0;
    while (t < s.max_steps) {
      mind_.step();
      ++t;
      ++rec.cell_visits[static_cast<std::size_t>(state.x * height + state.y)];
      if (state.station >= 0) ++station_row[state.station];
      row.reward += reward;
      row.discounted_reward += discount * reward;
      discount *= b_.gamma;
      if (want) row.reward_want += *want;
      if (like) row.reward_like += *like;
      if (state.dead) break;
    }
    row.steps = t;
    row.died = state.dead;
    if (!want) row.reward_want = row.reward;
    rec.total_steps += t;
    mind_.end_episode();
    rec.episodes.push_back(row);
    const double per_step = t > 0 ? row.reward / static_cast<double>(t) : row.reward;
    if (per_step > rec.best_reward_per_step) {
      rec.best_reward_per_step = per_step;
      rec.best_weights = b_.weights->value;  // same shape: no allocation
    }
    if (progress && (e % 64 == 63 || e + 1 == s.episodes)) progress(e + 1, s.episodes, rec.total_steps);
  }
  if (!rec.interrupted && first < s.episodes && every > 0) checkpoint();  // training complete
  rec.wall_seconds = wall_before + seconds_since(t0);
  return rec;
}

TestRecord GridProtocol::test(const ProtocolSettings& s, AtomicFile* trace,
                              const std::atomic<bool>* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  TestRecord rec;
  CycleContext& ctx = mind_.context();
  ctx.learning = false;
  ctx.exploring = false;
  ctx.episodes_planned = s.test_episodes;
  grid::GridState& state = b_.world->value;
  fmt::memory_buffer buffer;
  if (trace) trace->write("test,step,x,y,action,energy,drive,reward\n");
  for (std::int64_t i = 0; i < s.test_episodes; ++i) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      rec.interrupted = true;
      break;
    }
    const auto [x, y] = grid::kTestStarts[static_cast<std::size_t>(i) % grid::kTestStarts.size()];
    mind_.begin_episode();
    grid::place_at_homeostasis(world_, state, x, y);
    b_.world->touch();
    mind_.settle(*b_.world);
    TestRow row;
    row.test = static_cast<int>(i);
    row.start_x = x;
    row.start_y = y;
    row.station_visits.assign(world_.stations.size(), 0);
    double drive_sum = 0;
    std::int64_t t = 0;
    while (t < s.test_max_steps) {
      mind_.step();
      ++t;
      if (state.station >= 0) ++row.station_visits[static_cast<std::size_t>(state.station)];
      drive_sum += b_.drive->value;
      if (trace) {
        fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{},{},{}\n", i, t, state.x,
                       state.y, b_.action->value, state.energy(), b_.drive->value,
                       b_.reward->value);
        if (buffer.size() > (1 << 20)) {
          trace->write(std::string_view(buffer.data(), buffer.size()));
          buffer.clear();
        }
      }
      if (state.dead) break;
    }
    row.steps = t;
    row.mean_drive = t > 0 ? drive_sum / static_cast<double>(t) : 0.0;
    row.final_energy = state.energy();
    mind_.end_episode();
    rec.tests.push_back(std::move(row));
  }
  if (trace) trace->write(std::string_view(buffer.data(), buffer.size()));
  rec.wall_seconds = seconds_since(t0);
  return rec;
}

}  // namespace mindgraph::experiment
