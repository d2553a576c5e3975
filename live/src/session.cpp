#include "mindgraph/live/session.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::live {

using Clock = std::chrono::steady_clock;

LiveSession::LiveSession(SessionOptions options) : options_(options) {
  if (!(options_.max_fps > 0)) options_.max_fps = 30;
  if (options_.check_every < 1) options_.check_every = 1;
  countdown_ = options_.check_every;
  if (options_.start_paused) paused_.store(true);
  update_active();
}

LiveSession::~LiveSession() = default;

void LiveSession::attach(experiment::Experiment* exp) {
  if (exp == nullptr) {
    if (exp_ == nullptr) return;
    // The run ended (or failed): the last state stays on the page, marked done.
    capture(false);
    back_.done = true;
    back_.paused = false;
    publish(true);
    {
      std::lock_guard<std::mutex> lock(frame_mutex_);
      detached_ = true;
    }
    exp_ = nullptr;
    mind_ = nullptr;
    return;
  }
  exp_ = exp;
  mind_ = &exp->mind();
  architecture_ = describe(*exp).dump();
  slots_ = value_layout(*mind_);
  slot_names_.clear();
  for (const ValueSlot& s : slots_) slot_names_.push_back(s.memory->name());
  for (const experiment::Phase p : {experiment::Phase::Train, experiment::Phase::Test}) {
    auto& names = measure_names_[static_cast<std::size_t>(p)];
    names.clear();
    for (const auto& m : exp->protocol().episode_measures(p)) names.push_back(m.name);
  }
  codelet_names_.clear();
  for (const auto& n : mind_->nodes()) codelet_names_.push_back(n.codelet->name());

  std::size_t values = slots_.empty() ? 0 : slots_.back().offset + slots_.back().size;
  back_ = Frame{};
  back_.values.assign(values, 0.0);
  back_.runs.assign(mind_->nodes().size(), 0);
  back_.activation.assign(mind_->nodes().size(), 0.0);
  back_.world = WorldCopy(exp->protocol().make_world_snapshot());
  // Room for any phase's measures: copying an episode's values then never allocates.
  constexpr std::size_t kMeasureRoom = 16;
  back_.last_episode.values.reserve(kMeasureRoom);
  last_episode_.values.reserve(kMeasureRoom);
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    front_ = back_;  // same sizes from now on: later copies do not allocate
    front_.last_episode.values.reserve(kMeasureRoom);
    detached_ = false;
  }
  exp->on_cycle([this](const Mind&) { on_cycle(); });
  exp->on_episode_end([this](const experiment::EpisodeStats& e) { on_episode_end(e); });
  last_rate_ = last_publish_ = Clock::now();
  last_rate_cycle_ = mind_->context().cycle;
  capture(false);
  publish(true);
}

// --- the mind's thread ---------------------------------------------------------------------

void LiveSession::on_cycle() {
  // The fast path: one relaxed load and a countdown.
  if (!active_.load(std::memory_order_relaxed) && --countdown_ > 0) return;
  slow_path();
}

void LiveSession::slow_path() {
  countdown_ = options_.check_every;
  auto now = Clock::now();
  const double speed = speed_.load(std::memory_order_relaxed);
  if (speed > 0) {
    // Slowed down to watch: one cycle every 1/speed s (catching up at most one second).
    next_cycle_due_ +=
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / speed));
    if (next_cycle_due_ + std::chrono::seconds(1) < now) next_cycle_due_ = now;
    if (next_cycle_due_ > now) {
      std::this_thread::sleep_until(next_cycle_due_);
      now = Clock::now();
    }
  }
  bool holding = false;
  if (paused_.load(std::memory_order_acquire)) {
    std::int64_t budget = step_budget_.load(std::memory_order_acquire);
    if (budget > 0) {
      budget = step_budget_.fetch_sub(1, std::memory_order_acq_rel) - 1;  // this cycle ran
    }
    holding = budget <= 0;
  }
  const auto interval = std::chrono::duration<double>(1.0 / options_.max_fps);
  if (holding) {
    capture(true);
    publish(true);
    hold();
  } else if (now - last_publish_ >= interval) {
    capture(false);
    publish(false);
  }
}

void LiveSession::on_episode_end(const experiment::EpisodeStats& e) {
  ++episodes_ended_;
  last_episode_ = e;
  if (step_episode_.exchange(false, std::memory_order_acq_rel)) {
    {
      std::lock_guard<std::mutex> lock(control_mutex_);
      step_budget_.store(0, std::memory_order_release);
      paused_.store(true, std::memory_order_release);
      update_active();
    }
    capture(true);
    publish(true);
    hold();
  }
}

void LiveSession::hold() {
  std::unique_lock<std::mutex> lock(control_mutex_);
  while (paused_.load(std::memory_order_acquire) &&
         step_budget_.load(std::memory_order_acquire) <= 0 &&
         !step_episode_.load(std::memory_order_acquire)) {
    // A stop (SIGINT) must not wait for a resume: the run goes on to the episode boundary.
    if (exp_ != nullptr && exp_->stop_requested()) return;
    control_cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
  lock.unlock();
  next_cycle_due_ = Clock::now();
  // Show the first frames after a resume at once.
  last_publish_ = Clock::time_point{};
}

void LiveSession::capture(bool holding) {
  Frame& f = back_;
  const experiment::Protocol& p = exp_->protocol();
  f.phase = p.phase();
  f.episode = p.episodes_done();
  f.episodes_planned = p.episodes_planned();
  f.step = p.episode_step();
  f.cycle = mind_->context().cycle;
  f.paused = holding;
  f.done = false;
  f.speed = speed_.load(std::memory_order_relaxed);
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_rate_).count();
  if (since >= 0.5 || holding) {
    measured_rate_ =
        since > 0 ? static_cast<double>(f.cycle - last_rate_cycle_) / since : measured_rate_;
    if (holding) measured_rate_ = 0;
    last_rate_ = now;
    last_rate_cycle_ = f.cycle;
  }
  f.cycles_per_second = measured_rate_;
  for (const ValueSlot& s : slots_) {
    double* out = f.values.data() + s.offset;
    switch (s.kind) {
      case ValueSlot::Kind::Double:
        *out = static_cast<const MemoryOf<double>*>(s.memory)->value;
        break;
      case ValueSlot::Kind::Int:
        *out = static_cast<double>(static_cast<const MemoryOf<std::int64_t>*>(s.memory)->value);
        break;
      case ValueSlot::Kind::Bool:
        *out = static_cast<const MemoryOf<bool>*>(s.memory)->value ? 1.0 : 0.0;
        break;
      case ValueSlot::Kind::Vector: {
        const Vector& v = static_cast<const MemoryOf<Vector>*>(s.memory)->value;
        const std::size_t n = std::min(s.size, static_cast<std::size_t>(v.size()));
        for (std::size_t k = 0; k < n; ++k) out[k] = v[static_cast<Eigen::Index>(k)];
        for (std::size_t k = n; k < s.size; ++k) out[k] = std::nan("");
        break;
      }
    }
  }
  const auto& nodes = mind_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    f.runs[i] = nodes[i].codelet->run_count();
    f.activation[i] = nodes[i].codelet->activation();
  }
  if (f.world) f.world.get()->capture(f.phase);
  f.episodes_ended = episodes_ended_;
  f.last_episode = last_episode_;
}

void LiveSession::publish(bool wait) {
  std::unique_lock<std::mutex> lock(frame_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    if (!wait) return;  // the server is reading: this frame is skipped, the mind goes on
    lock.lock();
  }
  back_.seq = seq_.load(std::memory_order_relaxed) + 1;
  front_ = back_;  // equal sizes: element copies, no allocation
  seq_.store(back_.seq, std::memory_order_release);
  last_publish_ = Clock::now();
}

// --- controls --------------------------------------------------------------------------------

void LiveSession::update_active() {
  active_.store(
      paused_.load(std::memory_order_relaxed) || speed_.load(std::memory_order_relaxed) > 0,
      std::memory_order_release);
}

void LiveSession::pause() {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    step_budget_.store(0, std::memory_order_release);
    step_episode_.store(false, std::memory_order_release);
    paused_.store(true, std::memory_order_release);
    update_active();
  }
  control_cv_.notify_all();
}

void LiveSession::resume() {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    step_budget_.store(0, std::memory_order_release);
    step_episode_.store(false, std::memory_order_release);
    paused_.store(false, std::memory_order_release);
    update_active();
  }
  control_cv_.notify_all();
}

void LiveSession::step(std::int64_t cycles) {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    step_episode_.store(false, std::memory_order_release);
    // Running free: the steps are counted from the next cycle, then the mind pauses.
    step_budget_.store(std::max<std::int64_t>(cycles, 1), std::memory_order_release);
    paused_.store(true, std::memory_order_release);
    update_active();
  }
  control_cv_.notify_all();
}

void LiveSession::step_episode() {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    step_budget_.store(0, std::memory_order_release);
    paused_.store(false, std::memory_order_release);
    step_episode_.store(true, std::memory_order_release);
    update_active();
  }
  control_cv_.notify_all();
}

void LiveSession::set_speed(double cycles_per_second) {
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    speed_.store(cycles_per_second > 0 ? cycles_per_second : 0.0, std::memory_order_release);
    update_active();
  }
  control_cv_.notify_all();
}

nlohmann::json LiveSession::control(const nlohmann::json& request) {
  if (!request.is_object() || !request.contains("command") || !request["command"].is_string())
    throw ControlError(
        "expected a JSON object {\"command\": \"pause\" | \"resume\" | \"step\" | "
        "\"step_episode\" | \"speed\", ...}");
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    if (detached_) throw ControlError("the run has ended: there is nothing to control");
  }
  const std::string command = request["command"].get<std::string>();
  if (command == "pause") {
    pause();
  } else if (command == "resume") {
    resume();
  } else if (command == "step") {
    std::int64_t cycles = 1;
    if (request.contains("cycles")) {
      if (!request["cycles"].is_number_integer() || request["cycles"].get<std::int64_t>() < 1)
        throw ControlError("step: \"cycles\" must be an integer >= 1");
      cycles = request["cycles"].get<std::int64_t>();
    }
    step(cycles);
  } else if (command == "step_episode") {
    step_episode();
  } else if (command == "speed") {
    if (!request.contains("cycles_per_second") || !request["cycles_per_second"].is_number() ||
        !(request["cycles_per_second"].get<double>() >= 0) ||
        !std::isfinite(request["cycles_per_second"].get<double>()))
      throw ControlError("speed: expected \"cycles_per_second\": a number >= 0 (0: full speed)");
    set_speed(request["cycles_per_second"].get<double>());
  } else {
    throw ControlError("unknown command '" + command +
                       "': expected pause, resume, step, step_episode or speed");
  }
  return {{"ok", true}, {"command", command}, {"paused", paused_.load()}, {"speed", speed_.load()}};
}

// --- frames, on the server's thread ------------------------------------------------------------

Frame LiveSession::latest() {
  std::lock_guard<std::mutex> lock(frame_mutex_);
  return front_;
}

std::string LiveSession::architecture_json() const { return architecture_; }

std::string LiveSession::state_json() { return frame_json(latest()).dump(); }

bool LiveSession::frame_since(std::uint64_t& seen, std::string& out) {
  if (seq_.load(std::memory_order_acquire) == seen) return false;
  const Frame f = latest();
  seen = f.seq;
  out = frame_json(f).dump();
  return true;
}

nlohmann::json LiveSession::frame_json(const Frame& f) const {
  using json = nlohmann::json;
  json j;
  j["mode"] = "live";
  j["seq"] = f.seq;
  j["phase"] = f.done ? "done" : experiment::phase_name(f.phase);
  j["episode"] = f.episode;
  j["episodes_planned"] = f.episodes_planned;
  j["step"] = f.step;
  j["cycle"] = f.cycle;
  j["paused"] = f.paused;
  j["done"] = f.done;
  j["speed"] = f.speed;
  j["cycles_per_second"] = f.cycles_per_second;
  json memories = json::object();
  // Only the slots' offsets, sizes, kinds and the names copied at attach(): the memories
  // themselves may be gone (the run ended).
  for (std::size_t i = 0; i < slots_.size() && i < slot_names_.size(); ++i) {
    const ValueSlot& s = slots_[i];
    if (s.offset + s.size > f.values.size()) break;
    if (s.kind == ValueSlot::Kind::Vector)
      memories[slot_names_[i]] =
          std::vector<double>(f.values.begin() + static_cast<std::ptrdiff_t>(s.offset),
                              f.values.begin() + static_cast<std::ptrdiff_t>(s.offset + s.size));
    else
      memories[slot_names_[i]] = f.values[s.offset];
  }
  j["memories"] = std::move(memories);
  json codelets = json::array();
  for (std::size_t i = 0; i < codelet_names_.size() && i < f.runs.size(); ++i)
    codelets.push_back(
        {{"name", codelet_names_[i]}, {"runs", f.runs[i]}, {"activation", f.activation[i]}});
  j["codelets"] = std::move(codelets);
  if (f.world) {
    f.world.get()->to_json(j);
  } else {
    j["world"] = nullptr;
    j["visits"] = nullptr;
  }
  j["episodes_ended"] = f.episodes_ended;
  const auto& e = f.last_episode;
  if (f.episodes_ended == 0) {
    j["last_episode"] = nullptr;
  } else {
    json last = {{"phase", experiment::phase_name(e.phase)},
                 {"episode", e.episode},
                 {"steps", e.steps},
                 {"reward", e.reward},
                 {"died", e.died}};
    // The protocol's own measures (names copied at attach(): the protocol may be gone).
    const auto phase = static_cast<std::size_t>(e.phase);
    if (phase < measure_names_.size())
      for (std::size_t i = 0; i < measure_names_[phase].size() && i < e.values.size(); ++i)
        last[measure_names_[phase][i]] = e.values[i];
    j["last_episode"] = std::move(last);
  }
  return j;
}

}  // namespace mindgraph::live
