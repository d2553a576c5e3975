#include "mindgraph/live/session.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <variant>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/yaml_json.hpp"
#include "mindgraph/memory.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph::live {

using Clock = std::chrono::steady_clock;

LiveSession::LiveSession(SessionOptions options) : options_(options) {
  if (!(options_.max_fps > 0)) options_.max_fps = 30;
  if (!(options_.answer_timeout_seconds > 0)) options_.answer_timeout_seconds = 5;
  if (options_.check_every < 1) options_.check_every = 1;
  countdown_ = options_.check_every;
  if (options_.start_paused) paused_.store(true);
  update_active();
}

LiveSession::~LiveSession() = default;

void LiveSession::attach(experiment::Experiment* exp) {
  if (exp == nullptr) {
    if (exp_ == nullptr) return;
    // The run ended (or failed): the last state stays on the page, marked done. Requests
    // queued meanwhile are answered while the mind is still there.
    run_tasks();
    {
      std::lock_guard<std::mutex> lock(task_mutex_);
      tasks_closed_ = true;
    }
    capture(false);
    back_.done = true;
    back_.paused = false;
    publish(true);
    {
      std::lock_guard<std::mutex> lock(frame_mutex_);
      detached_ = true;
    }
    exp_ = nullptr;
    {
      std::lock_guard<std::mutex> lock(break_mutex_);
      mind_ = nullptr;
    }
    return;
  }
  exp_ = exp;
  mind_ = &exp->mind();
  mutable_mind_ = &exp->mind();
  {
    std::lock_guard<std::mutex> lock(layout_mutex_);
    architecture_obj_ = describe(*exp);
    architecture_ = architecture_obj_.dump();
    slots_ = value_layout(*mind_);
    slot_names_.clear();
    for (const ValueSlot& s : slots_) slot_names_.push_back(s.memory->name());
  }
  // What station breakpoints read: the protocol's current place, named by its world's
  // stations (the grid) or places (any world).
  places_ = nullptr;
  station_names_.clear();
  {
    const nlohmann::ordered_json world = exp->protocol().describe_world();
    if (world.is_object() && world.contains("stations"))
      for (const auto& st : world["stations"]) station_names_.push_back(st.value("name", ""));
    else if (world.is_object() && world.contains("places"))
      for (const auto& p : world["places"])
        station_names_.push_back(p.is_string() ? p.get<std::string>() : std::string{});
    if (!station_names_.empty()) places_ = &exp->protocol();
  }
  watches_.clear();
  watches_.reserve(kMaxWatches);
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
  back_.procs.assign(mind_->nodes().size(), 0);
  back_.activation.assign(mind_->nodes().size(), 0.0);
  back_.threshold.assign(mind_->nodes().size(), 0.0);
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
  {
    std::lock_guard<std::mutex> lock(task_mutex_);
    tasks_closed_ = false;
  }
  for (const std::string& text : options_.breakpoints) {
    try {
      add_breakpoint(text);
    } catch (const BreakpointError& e) {
      throw InputError(diagnostic_at("--live-break", e.what(), ""));
    } catch (const ControlError& e) {
      throw InputError(diagnostic_at("--live-break", e.what(), ""));
    }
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
  if (tasks_pending_.load(std::memory_order_acquire)) run_tasks();
  if (cycle_breaks_.load(std::memory_order_relaxed)) check_cycle_breaks();
  auto now = Clock::now();
  const double speed = speed_.load(std::memory_order_relaxed);
  if (speed > 0) {
    // Slowed down to watch: one cycle every 1/speed s (catching up at most one second).
    next_cycle_due_ +=
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / speed));
    if (next_cycle_due_ + std::chrono::seconds(1) < now) next_cycle_due_ = now;
    if (next_cycle_due_ > now) {
      std::this_thread::sleep_until(next_cycle_due_);
      const auto slept = Clock::now();
      add_held(slept - now);
      now = slept;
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
  const bool hit = check_episode_breaks(e);
  if (step_episode_.exchange(false, std::memory_order_acq_rel) || hit) {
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
  const auto since = Clock::now();
  std::unique_lock<std::mutex> lock(control_mutex_);
  while (paused_.load(std::memory_order_acquire) &&
         step_budget_.load(std::memory_order_acquire) <= 0 &&
         !step_episode_.load(std::memory_order_acquire)) {
    // A stop (SIGINT) must not wait for a resume: the run goes on to the episode boundary.
    if (exp_ != nullptr && exp_->stop_requested()) break;
    if (tasks_pending_.load(std::memory_order_acquire)) {
      // An inspector or an edit of the held mind: answered now, the frame shows the edit.
      lock.unlock();
      run_tasks();
      capture(true);
      publish(true);
      lock.lock();
      continue;
    }
    control_cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
  lock.unlock();
  add_held(Clock::now() - since);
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
  // A vector sized by its first write (q_values) after attach(): the layout is made again,
  // once (it allocates; a size that stays is never checked again at a cost).
  for (const ValueSlot& s : slots_)
    if (s.kind == ValueSlot::Kind::Vector &&
        static_cast<std::size_t>(static_cast<const MemoryOf<Vector>*>(s.memory)->value.size()) !=
            s.size) {
      relayout();
      break;
    }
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
    f.procs[i] = nodes[i].codelet->proc_count();
    f.activation[i] = nodes[i].codelet->activation();
    f.threshold[i] = nodes[i].codelet->threshold();
  }
  record_watches();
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
  active_.store(paused_.load(std::memory_order_relaxed) ||
                    speed_.load(std::memory_order_relaxed) > 0 ||
                    cycle_breaks_.load(std::memory_order_relaxed) ||
                    tasks_pending_.load(std::memory_order_relaxed),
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

std::string LiveSession::architecture_json() const {
  std::lock_guard<std::mutex> lock(layout_mutex_);
  return architecture_;
}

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
  std::unique_lock<std::mutex> layout(layout_mutex_);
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
  layout.unlock();
  j["memories"] = std::move(memories);
  json codelets = json::array();
  for (std::size_t i = 0; i < codelet_names_.size() && i < f.runs.size(); ++i)
    codelets.push_back({{"name", codelet_names_[i]},
                        {"runs", f.runs[i]},
                        {"procs", i < f.procs.size() ? f.procs[i] : 0},
                        {"activation", f.activation[i]},
                        {"threshold", i < f.threshold.size() ? f.threshold[i] : 0.0}});
  j["codelets"] = std::move(codelets);
  if (f.breakpoint < 0) {
    j["breakpoint"] = nullptr;
  } else {
    std::string text;
    {
      std::lock_guard<std::mutex> lock(break_mutex_);
      for (const auto& b : breaks_)
        if (b.id == f.breakpoint) text = b.bp.text;
    }
    j["breakpoint"] = {{"id", f.breakpoint},
                       {"expr", text},
                       {"cycle", f.breakpoint_cycle},
                       {"hits", f.breakpoint_hits}};
  }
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

// --- layout, held time -----------------------------------------------------------------------

void LiveSession::relayout() {
  std::lock_guard<std::mutex> lock(layout_mutex_);
  slots_ = value_layout(*mind_);
  slot_names_.clear();
  for (const ValueSlot& s : slots_) slot_names_.push_back(s.memory->name());
  // Only the memories' slots change: patched into the description made by attach() (no
  // describe() again, nor dot: this runs inside the run, once).
  std::map<std::string, const ValueSlot*> by_name;
  for (const ValueSlot& s : slots_) by_name[s.memory->name()] = &s;
  static constexpr const char* kKinds[] = {"double", "int", "bool", "vector"};
  for (auto& m : architecture_obj_["memories"]) {
    const auto it = by_name.find(m["name"].get<std::string>());
    if (it == by_name.end()) continue;
    m["value"] = {{"kind", kKinds[static_cast<int>(it->second->kind)]},
                  {"offset", it->second->offset},
                  {"size", it->second->size}};
  }
  architecture_obj_["values_size"] = slots_.empty() ? 0 : slots_.back().offset + slots_.back().size;
  architecture_ = architecture_obj_.dump();
  back_.values.assign(slots_.empty() ? 0 : slots_.back().offset + slots_.back().size, 0.0);
}

void LiveSession::add_held(Clock::duration d) {
  // The experiment keeps the account: its run folder leaves the held time out of the rate.
  if (exp_ != nullptr)
    exp_->add_held_seconds(exp_->protocol().phase(), std::chrono::duration<double>(d).count());
}

// --- work on the mind's thread -----------------------------------------------------------------

nlohmann::json LiveSession::on_mind(std::function<nlohmann::json()> fn) {
  Task task;
  task.fn = std::move(fn);
  {
    std::lock_guard<std::mutex> lock(task_mutex_);
    if (tasks_closed_)
      throw ControlError("the run has ended (or has not started): there is no mind to ask");
    tasks_.push_back(&task);
    tasks_pending_.store(true, std::memory_order_release);
  }
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    update_active();
  }
  control_cv_.notify_all();
  std::unique_lock<std::mutex> lock(task_mutex_);
  const auto timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.answer_timeout_seconds));
  if (!task_cv_.wait_for(lock, timeout, [&] { return task.done; })) {
    tasks_.erase(std::remove(tasks_.begin(), tasks_.end(), &task), tasks_.end());
    throw ControlError(
        "the mind did not reach the end of a cycle in time: it is not running (or is inside a "
        "long cycle); try again, or pause it first");
  }
  if (!task.error.empty()) throw ControlError(task.error);
  return std::move(task.result);
}

void LiveSession::run_tasks() {
  {
    std::lock_guard<std::mutex> lock(task_mutex_);
    for (Task* t : tasks_) {
      try {
        t->result = t->fn();
      } catch (const std::exception& e) {
        t->error = e.what();  // handed to the server's thread, which answers 400 with it
      }
      t->done = true;
    }
    tasks_.clear();
    tasks_pending_.store(false, std::memory_order_release);
  }
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    update_active();
  }
  task_cv_.notify_all();
}

// --- inspectors ----------------------------------------------------------------------------------

namespace {
enum class ValueKind { Double, Int, Bool, Vector, Matrix, Other };

ValueKind kind_of(const Memory& m) {
  const std::type_index t = m.type().index;
  if (t == typeid(double)) return ValueKind::Double;
  if (t == typeid(std::int64_t)) return ValueKind::Int;
  if (t == typeid(bool)) return ValueKind::Bool;
  if (t == typeid(Vector)) return ValueKind::Vector;
  if (t == typeid(Matrix)) return ValueKind::Matrix;
  return ValueKind::Other;
}

/// The number of elements of a numeric memory (0 for others), and its shape.
std::size_t elements(const Memory& m, std::size_t& rows, std::size_t& cols) {
  rows = cols = 1;
  switch (kind_of(m)) {
    case ValueKind::Double:
    case ValueKind::Int:
    case ValueKind::Bool:
      return 1;
    case ValueKind::Vector:
      rows = static_cast<std::size_t>(static_cast<const MemoryOf<Vector>&>(m).value.size());
      return rows;
    case ValueKind::Matrix: {
      const Matrix& x = static_cast<const MemoryOf<Matrix>&>(m).value;
      rows = static_cast<std::size_t>(x.rows());
      cols = static_cast<std::size_t>(x.cols());
      return rows * cols;
    }
    case ValueKind::Other:
      break;
  }
  rows = cols = 0;
  return 0;
}

/// Copies a numeric memory's elements (row-major) into out[0..n).
void copy_elements(const Memory& m, double* out, std::size_t n) {
  switch (kind_of(m)) {
    case ValueKind::Double:
      out[0] = static_cast<const MemoryOf<double>&>(m).value;
      return;
    case ValueKind::Int:
      out[0] = static_cast<double>(static_cast<const MemoryOf<std::int64_t>&>(m).value);
      return;
    case ValueKind::Bool:
      out[0] = static_cast<const MemoryOf<bool>&>(m).value ? 1.0 : 0.0;
      return;
    case ValueKind::Vector: {
      const Vector& v = static_cast<const MemoryOf<Vector>&>(m).value;
      for (std::size_t k = 0; k < n; ++k) out[k] = v[static_cast<Eigen::Index>(k)];
      return;
    }
    case ValueKind::Matrix: {
      const Matrix& x = static_cast<const MemoryOf<Matrix>&>(m).value;
      for (std::size_t k = 0; k < n; ++k) out[k] = x.data()[k];  // row-major
      return;
    }
    case ValueKind::Other:
      return;
  }
}

nlohmann::json value_json(const Memory& m) {
  using json = nlohmann::json;
  switch (kind_of(m)) {
    case ValueKind::Double:
      return static_cast<const MemoryOf<double>&>(m).value;
    case ValueKind::Int:
      return static_cast<const MemoryOf<std::int64_t>&>(m).value;
    case ValueKind::Bool:
      return static_cast<const MemoryOf<bool>&>(m).value;
    case ValueKind::Vector: {
      const Vector& v = static_cast<const MemoryOf<Vector>&>(m).value;
      return std::vector<double>(v.data(), v.data() + v.size());
    }
    case ValueKind::Matrix: {
      const Matrix& x = static_cast<const MemoryOf<Matrix>&>(m).value;
      json rows = json::array();
      for (Eigen::Index r = 0; r < x.rows(); ++r)
        rows.push_back(std::vector<double>(x.data() + r * x.cols(), x.data() + (r + 1) * x.cols()));
      return rows;
    }
    case ValueKind::Other:
      break;
  }
  if (m.type().index == typeid(std::string))
    return static_cast<const MemoryOf<std::string>&>(m).value;
  if (m.type().to_yaml) return json(experiment::yaml_to_json(m.type().to_yaml(m)));
  // Other structs show through their type's YAML form above (the grid's and the codelet
  // library's register one: the page's tables), or not at all.
  return nullptr;
}

const char* kind_text(const Memory& m) {
  if (m.is_container()) return "container";
  switch (kind_of(m)) {
    case ValueKind::Double:
    case ValueKind::Int:
    case ValueKind::Bool:
      return "scalar";
    case ValueKind::Vector:
      return "vector";
    case ValueKind::Matrix:
      return "matrix";
    case ValueKind::Other:
      break;
  }
  return m.type().index == typeid(std::string) ? "string" : "struct";
}

std::string names_of(const Mind& mind) {
  std::string out;
  for (const auto& m : mind.memories()) out += (out.empty() ? "" : ", ") + m->name();
  return out;
}
}  // namespace

void LiveSession::record_watches() {
  for (Watch& w : watches_) {
    std::size_t rows = 0, cols = 0;
    if (elements(*w.memory, rows, cols) != w.size) continue;  // resized: the next ask remakes it
    copy_elements(*w.memory, w.ring.data() + w.next * w.size, w.size);
    w.cycles[w.next] = back_.cycle;
    w.next = (w.next + 1) % kHistoryFrames;
    w.count = std::min(w.count + 1, kHistoryFrames);
  }
}

nlohmann::json LiveSession::memory_now(const std::string& name) {
  using json = nlohmann::json;
  const Memory* m = mind_->find_memory(name);
  if (m == nullptr)
    throw ControlError("no memory '" + name + "' in the mind (memories: " + names_of(*mind_) + ")");
  json j;
  j["name"] = name;
  j["type"] = m->type().name;
  j["kind"] = kind_text(*m);
  j["cycle"] = mind_->context().cycle;
  j["version"] = m->version();
  if (m->is_container()) {
    // Reading a container picks a member (and may draw a random number): not done here.
    j["value"] = nullptr;
    j["shape"] = json::array();
    j["history"] = nullptr;
    j["note"] = "a container: reading it would change its pick, so its value is not shown";
    return j;
  }
  j["value"] = value_json(*m);
  std::size_t rows = 0, cols = 0;
  const std::size_t n = elements(*m, rows, cols);
  j["shape"] = kind_of(*m) == ValueKind::Matrix   ? json::array({rows, cols})
               : kind_of(*m) == ValueKind::Vector ? json::array({rows})
                                                  : json::array();
  if (n == 0 && kind_of(*m) == ValueKind::Other) {
    j["history"] = nullptr;
    return j;
  }
  if (n > kMaxHistoryElements) {
    j["history"] = nullptr;
    j["note"] = "more than " + std::to_string(kMaxHistoryElements) + " elements: no history kept";
    return j;
  }
  // The history: kept from the first ask on, in a ring sized now (here, not per cycle).
  auto it =
      std::find_if(watches_.begin(), watches_.end(), [&](const Watch& w) { return w.memory == m; });
  if (it != watches_.end() && it->size != n) {
    watches_.erase(it);
    it = watches_.end();
  }
  if (it == watches_.end()) {
    if (watches_.size() >= kMaxWatches)
      watches_.erase(
          std::min_element(watches_.begin(), watches_.end(),
                           [](const Watch& a, const Watch& b) { return a.asked < b.asked; }));
    Watch w;
    w.memory = m;
    w.size = n;
    w.rows = rows;
    w.cols = cols;
    w.ring.assign(kHistoryFrames * n, 0.0);
    w.cycles.assign(kHistoryFrames, 0);
    watches_.push_back(std::move(w));
    it = watches_.end() - 1;
  }
  it->asked = ++watch_clock_;
  json cycles = json::array(), values = json::array();
  for (std::size_t k = 0; k < it->count; ++k) {
    const std::size_t slot = (it->next + kHistoryFrames - it->count + k) % kHistoryFrames;
    cycles.push_back(it->cycles[slot]);
    const double* v = it->ring.data() + slot * n;
    values.push_back(n == 1 ? json(v[0]) : json(std::vector<double>(v, v + n)));
  }
  j["history"] = {
      {"frames", kHistoryFrames}, {"cycles", std::move(cycles)}, {"values", std::move(values)}};
  return j;
}

nlohmann::json LiveSession::codelet_now(const std::string& name) {
  using json = nlohmann::json;
  const auto& nodes = mind_->nodes();
  const auto it = std::find_if(nodes.begin(), nodes.end(),
                               [&](const CodeletNode& n) { return n.codelet->name() == name; });
  if (it == nodes.end()) {
    std::string names;
    for (const auto& n : nodes) names += (names.empty() ? "" : ", ") + n.codelet->name();
    throw ControlError("no codelet '" + name + "' in the mind (codelets: " + names + ")");
  }
  if (!profiling_) {
    // Time per run: measured from the first codelet inspector on (two clock reads per codelet
    // and cycle; the run's results do not change).
    mutable_mind_->set_profiling(true);
    profiling_ = true;
  }
  const Codelet& c = *it->codelet;
  json j;
  j["name"] = name;
  j["type"] = c.type_name();
  j["groups"] = it->wiring.groups;
  j["cycle"] = mind_->context().cycle;
  j["runs"] = c.run_count();
  j["procs"] = c.proc_count();
  j["activation"] = c.activation();
  j["threshold"] = c.threshold();
  j["enabled"] = c.enabled();
  j["timing"] = true;
  j["proc_time_ns"] = c.proc_time_ns();
  j["params"] = json::object();
  // As built: checked, converted, defaults filled in.
  for (const auto& [key, value] : it->params)
    std::visit([&, k = key](const auto& x) { j["params"][k] = x; }, value);
  json bound = json::array();
  for (const auto& b : it->wiring.param_memories) {
    const Memory* m = mind_->find_memory(b.memory);
    bound.push_back(
        {{"param", b.port}, {"memory", b.memory}, {"value", m ? value_json(*m) : json()}});
    if (m) j["params"][b.port] = {{"memory", b.memory}, {"value", value_json(*m)}};
  }
  j["bound"] = std::move(bound);
  return j;
}

nlohmann::json LiveSession::memory(std::string_view name) {
  const std::string n(name);
  if (n.empty()) throw ControlError("GET /api/memory: expected ?name=MEMORY");
  return on_mind([this, n] { return memory_now(n); });
}

nlohmann::json LiveSession::codelet(std::string_view name) {
  const std::string n(name);
  if (n.empty()) throw ControlError("GET /api/codelet: expected ?name=CODELET");
  return on_mind([this, n] { return codelet_now(n); });
}

// --- edits ---------------------------------------------------------------------------------------

nlohmann::json LiveSession::edit_now(const nlohmann::json& body) {
  using json = nlohmann::json;
  std::string name;
  json where = json::object();
  if (body.contains("codelet") || body.contains("param")) {
    if (!body.contains("codelet") || !body["codelet"].is_string() || !body.contains("param") ||
        !body["param"].is_string())
      throw ControlError(
          "a parameter's edit: expected {\"codelet\": NAME, \"param\": NAME, \"value\": ...}");
    const std::string c = body["codelet"].get<std::string>(), p = body["param"].get<std::string>();
    const auto& nodes = mind_->nodes();
    const auto it = std::find_if(nodes.begin(), nodes.end(),
                                 [&](const CodeletNode& n) { return n.codelet->name() == c; });
    if (it == nodes.end()) throw ControlError("no codelet '" + c + "' in the mind");
    for (const auto& b : it->wiring.param_memories)
      if (b.port == p) name = b.memory;
    if (name.empty())
      throw ControlError("parameter '" + p + "' of codelet '" + c +
                         "' is not bound to a memory: only a bound parameter (" + p +
                         ": {memory: NAME}) can be edited while the mind runs");
    where["codelet"] = c;
    where["param"] = p;
  } else {
    if (!body.contains("name") || !body["name"].is_string())
      throw ControlError(
          "expected a JSON object {\"name\": MEMORY, \"value\": ...} (or {\"codelet\", \"param\", "
          "\"value\"} for a bound parameter)");
    name = body["name"].get<std::string>();
  }
  if (!body.contains("value")) throw ControlError("'" + name + "': no \"value\" to set");
  const json& v = body["value"];
  Memory* m = mind_->find_memory(name);
  if (m == nullptr)
    throw ControlError("no memory '" + name + "' in the mind (memories: " + names_of(*mind_) + ")");
  if (m->is_container())
    throw ControlError("'" + name + "' is a container: edit one of its members");
  const std::string type = m->type().name;
  const auto number = [&](const json& x, const std::string& what) {
    if (!x.is_number())
      throw ControlError("'" + name + "' (" + type + "): " + what + " must be a number, got " +
                         x.dump());
    const double d = x.get<double>();
    if (!std::isfinite(d)) throw ControlError("'" + name + "': " + what + " must be finite");
    return d;
  };
  json old = value_json(*m);
  const bool indexed = body.contains("index");
  switch (kind_of(*m)) {
    case ValueKind::Double:
      if (indexed) throw ControlError("'" + name + "' is a double: no \"index\"");
      m->set<double>(number(v, "the value"));
      break;
    case ValueKind::Int:
      if (indexed) throw ControlError("'" + name + "' is an int: no \"index\"");
      if (!v.is_number_integer())
        throw ControlError("'" + name + "' (int): the value must be an integer, got " + v.dump());
      m->set<std::int64_t>(v.get<std::int64_t>());
      break;
    case ValueKind::Bool:
      if (indexed) throw ControlError("'" + name + "' is a bool: no \"index\"");
      if (!v.is_boolean())
        throw ControlError("'" + name + "' (bool): the value must be true or false, got " +
                           v.dump());
      m->set<bool>(v.get<bool>());
      break;
    case ValueKind::Vector: {
      auto& x = m->mutable_ref<Vector>();
      const auto n = x.size();
      if (indexed) {
        const json& k = body["index"];
        if (!k.is_number_integer() || k.get<std::int64_t>() < 0 || k.get<std::int64_t>() >= n)
          throw ControlError("'" + name + "' (vector of " + std::to_string(n) +
                             "): \"index\" must be an integer in 0.." + std::to_string(n - 1));
        const double d = number(v, "the value");
        x[static_cast<Eigen::Index>(k.get<std::int64_t>())] = d;
        where["index"] = k;
      } else {
        if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != n)
          throw ControlError("'" + name + "' (vector): expected an array of " + std::to_string(n) +
                             " numbers (its size), got " +
                             (v.is_array() ? std::to_string(v.size()) + " elements" : v.dump()));
        Vector next(n);
        for (Eigen::Index k = 0; k < n; ++k)
          next[k] = number(v[static_cast<std::size_t>(k)], "element " + std::to_string(k));
        x = next;  // same size: no reallocation of the memory's storage
      }
      m->touch();
      break;
    }
    case ValueKind::Matrix: {
      auto& x = m->mutable_ref<Matrix>();
      const auto rows = x.rows(), cols = x.cols();
      const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
      if (indexed) {
        const json& k = body["index"];
        if (!k.is_array() || k.size() != 2 || !k[0].is_number_integer() ||
            !k[1].is_number_integer() || k[0].get<std::int64_t>() < 0 ||
            k[0].get<std::int64_t>() >= rows || k[1].get<std::int64_t>() < 0 ||
            k[1].get<std::int64_t>() >= cols)
          throw ControlError("'" + name + "' (matrix " + shape +
                             "): \"index\" must be [row, column] within its shape");
        x(static_cast<Eigen::Index>(k[0].get<std::int64_t>()),
          static_cast<Eigen::Index>(k[1].get<std::int64_t>())) = number(v, "the value");
        where["index"] = k;
      } else {
        if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != rows)
          throw ControlError("'" + name + "' (matrix " + shape + "): expected " +
                             std::to_string(rows) + " rows of " + std::to_string(cols) +
                             " numbers");
        Matrix next(rows, cols);
        for (Eigen::Index r = 0; r < rows; ++r) {
          const json& row = v[static_cast<std::size_t>(r)];
          if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
            throw ControlError("'" + name + "' (matrix " + shape + "): row " + std::to_string(r) +
                               " must be an array of " + std::to_string(cols) + " numbers");
          for (Eigen::Index c = 0; c < cols; ++c)
            next(r, c) = number(row[static_cast<std::size_t>(c)],
                                "element [" + std::to_string(r) + "][" + std::to_string(c) + "]");
        }
        x = next;
      }
      m->touch();
      break;
    }
    case ValueKind::Other:
      throw ControlError("'" + name + "' is a " + type +
                         ": only double, int, bool, vector and matrix memories can be edited");
  }
  const experiment::Protocol& p = exp_->protocol();
  json j = {{"ok", true},
            {"memory", name},
            {"type", type},
            {"cycle", mind_->context().cycle},
            {"phase", experiment::phase_name(p.phase())},
            {"episode", p.episodes_done()},
            {"step", p.episode_step()}};
  for (auto w = where.begin(); w != where.end(); ++w) j[w.key()] = w.value();
  json now = value_json(*m);
  if (indexed && kind_of(*m) == ValueKind::Vector) {
    const auto k = body["index"].get<std::size_t>();
    old = old[k];
    now = now[k];
  } else if (indexed) {
    const auto r = body["index"][0].get<std::size_t>(), c = body["index"][1].get<std::size_t>();
    old = old[r][c];
    now = now[r][c];
  }
  j["old"] = std::move(old);
  j["new"] = std::move(now);
  return j;
}

nlohmann::json LiveSession::edit(const nlohmann::json& body) {
  if (!body.is_object())
    throw ControlError("expected a JSON object {\"name\": MEMORY, \"value\": ...}");
  nlohmann::json reply = on_mind([this, body] { return edit_now(body); });
  if (!options_.edits_log.empty()) {
    // One line per edit: the cycle after which it was applied, the memory, old and new.
    nlohmann::json line = reply;
    line.erase("ok");
    std::error_code ec;
    const std::filesystem::path log(options_.edits_log);
    if (log.has_parent_path()) std::filesystem::create_directories(log.parent_path(), ec);
    std::ofstream out(log, std::ios::app);
    out << line.dump() << '\n';
    out.flush();
    if (!out)
      throw SourceIOError("the edit of '" + reply["memory"].get<std::string>() +
                          "' was applied after cycle " +
                          std::to_string(reply["cycle"].get<std::uint64_t>()) +
                          " but could not be logged in " + options_.edits_log);
    reply["log"] = options_.edits_log;
  }
  return reply;
}

// --- breakpoints
// -----------------------------------------------------------------------------------

std::int64_t LiveSession::add_breakpoint(const std::string& text) {
  ActiveBreak b;
  b.bp = parse_breakpoint(text);
  // Under break_mutex_ throughout: the mind (read here on the server's thread) is not let
  // go by attach(nullptr) meanwhile.
  std::lock_guard<std::mutex> lock(break_mutex_);
  if (mind_ == nullptr) throw ControlError("breakpoint '" + b.bp.text + "': no mind to watch");
  if (b.bp.kind == Breakpoint::Kind::Compare) {
    const Memory* m = mind_->find_memory(b.bp.memory);
    if (m == nullptr)
      throw ControlError("breakpoint '" + b.bp.text + "': no memory '" + b.bp.memory +
                         "' in the mind (memories: " + names_of(*mind_) + ")");
    const ValueKind k = kind_of(*m);
    if (m->is_container() || k == ValueKind::Other || k == ValueKind::Matrix)
      throw ControlError("breakpoint '" + b.bp.text + "': '" + b.bp.memory + "' is a " +
                         m->type().name +
                         ": expected a double, int or bool memory, or a vector's element");
    if ((k == ValueKind::Vector) != (b.bp.index >= 0))
      throw ControlError(
          "breakpoint '" + b.bp.text + "': " +
          (k == ValueKind::Vector
               ? "'" + b.bp.memory + "' is a vector: name an element, " + b.bp.memory + "[K]"
               : "'" + b.bp.memory + "' is not a vector: no [K]"));
    b.memory = m;
  } else if (b.bp.kind == Breakpoint::Kind::Station) {
    if (places_ == nullptr)
      throw ControlError("breakpoint '" + b.bp.text +
                         "': this run's world has no stations or places to enter");
    if (!b.bp.station.empty()) {
      const auto it = std::find(station_names_.begin(), station_names_.end(), b.bp.station);
      if (it == station_names_.end()) {
        std::string names;
        for (const auto& n : station_names_) names += (names.empty() ? "" : ", ") + n;
        throw ControlError("breakpoint '" + b.bp.text + "': no station '" + b.bp.station +
                           "' (stations: " + names + ")");
      }
      b.station = static_cast<int>(it - station_names_.begin());
    }
  }
  b.id = next_break_id_++;
  breaks_.push_back(std::move(b));
  bool per_cycle = false;
  for (const auto& x : breaks_)
    per_cycle = per_cycle || x.bp.kind == Breakpoint::Kind::Compare ||
                x.bp.kind == Breakpoint::Kind::Station;
  cycle_breaks_.store(per_cycle, std::memory_order_release);
  {
    std::lock_guard<std::mutex> control(control_mutex_);
    update_active();
  }
  return breaks_.back().id;
}

nlohmann::json LiveSession::breakpoints(const nlohmann::json* body) {
  using json = nlohmann::json;
  const auto listing = [this] {
    json list = json::array();
    std::lock_guard<std::mutex> lock(break_mutex_);
    for (const auto& b : breaks_)
      list.push_back({{"id", b.id}, {"expr", b.bp.text}, {"hits", b.hits}});
    return list;
  };
  if (body == nullptr) return {{"breakpoints", listing()}};
  {
    std::lock_guard<std::mutex> lock(frame_mutex_);
    if (detached_) throw ControlError("the run has ended: there is nothing to break");
  }
  if (body->is_object() && body->contains("add") && (*body)["add"].is_string()) {
    std::int64_t id = 0;
    try {
      id = add_breakpoint((*body)["add"].get<std::string>());
    } catch (const BreakpointError& e) {
      throw ControlError(e.what());
    }
    return {{"ok", true}, {"id", id}, {"breakpoints", listing()}};
  }
  if (body->is_object() && body->contains("remove") && (*body)["remove"].is_number_integer()) {
    const std::int64_t id = (*body)["remove"].get<std::int64_t>();
    {
      std::lock_guard<std::mutex> lock(break_mutex_);
      const auto it = std::find_if(breaks_.begin(), breaks_.end(),
                                   [&](const ActiveBreak& b) { return b.id == id; });
      if (it == breaks_.end()) {
        std::string ids;
        for (const auto& b : breaks_) ids += (ids.empty() ? "" : ", ") + std::to_string(b.id);
        throw ControlError("no breakpoint " + std::to_string(id) +
                           " (breakpoints: " + (ids.empty() ? "none" : ids) + ")");
      }
      breaks_.erase(it);
      bool per_cycle = false;
      for (const auto& x : breaks_)
        per_cycle = per_cycle || x.bp.kind == Breakpoint::Kind::Compare ||
                    x.bp.kind == Breakpoint::Kind::Station;
      cycle_breaks_.store(per_cycle, std::memory_order_release);
    }
    {
      std::lock_guard<std::mutex> control(control_mutex_);
      update_active();
    }
    return {{"ok", true}, {"removed", id}, {"breakpoints", listing()}};
  }
  throw ControlError("expected {\"add\": EXPR} or {\"remove\": ID}");
}

void LiveSession::check_cycle_breaks() {
  std::int64_t hit = -1;
  {
    std::lock_guard<std::mutex> lock(break_mutex_);
    for (ActiveBreak& b : breaks_) {
      bool now = false;
      if (b.bp.kind == Breakpoint::Kind::Compare) {
        double x = std::nan("");
        const Memory& m = *b.memory;
        switch (kind_of(m)) {
          case ValueKind::Double:
            x = static_cast<const MemoryOf<double>&>(m).value;
            break;
          case ValueKind::Int:
            x = static_cast<double>(static_cast<const MemoryOf<std::int64_t>&>(m).value);
            break;
          case ValueKind::Bool:
            x = static_cast<const MemoryOf<bool>&>(m).value ? 1.0 : 0.0;
            break;
          case ValueKind::Vector: {
            const Vector& v = static_cast<const MemoryOf<Vector>&>(m).value;
            if (b.bp.index < v.size()) x = v[static_cast<Eigen::Index>(b.bp.index)];
            break;
          }
          default:
            break;
        }
        now = compare(b.bp.op, x, b.bp.value);
      } else if (b.bp.kind == Breakpoint::Kind::Station) {
        const int st = places_->current_place();
        now = b.station < 0 ? st >= 0 : st == b.station;
      } else {
        continue;
      }
      if (now && !b.was) {
        ++b.hits;
        if (hit < 0) hit = b.id;
      }
      b.was = now;
    }
  }
  if (hit >= 0) break_hit(hit);
}

bool LiveSession::check_episode_breaks(const experiment::EpisodeStats& e) {
  std::int64_t hit = -1;
  {
    std::lock_guard<std::mutex> lock(break_mutex_);
    for (ActiveBreak& b : breaks_)
      if (b.bp.kind == Breakpoint::Kind::EpisodeEnd ||
          (b.bp.kind == Breakpoint::Kind::Death && e.died)) {
        ++b.hits;
        if (hit < 0) hit = b.id;
      }
  }
  if (hit < 0) return false;
  break_hit(hit);
  return true;
}

void LiveSession::break_hit(std::int64_t id) {
  back_.breakpoint = id;
  back_.breakpoint_cycle = mind_->context().cycle;
  back_.breakpoint_hits = ++break_hits_;
  {
    std::lock_guard<std::mutex> lock(control_mutex_);
    step_budget_.store(0, std::memory_order_release);
    step_episode_.store(false, std::memory_order_release);
    paused_.store(true, std::memory_order_release);
    update_active();
  }
}

}  // namespace mindgraph::live
