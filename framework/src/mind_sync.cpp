// The synchronous, deterministic scheduler: step(), run(), settle(). The hot path is
// run_cycle(): per plain codelet one direct call to its proc() and one compare of the
// dispatch epoch; the checks a codelet's state needs (enabled, activation >= threshold)
// and its run counters are done once per change of that state, not per cycle. Everything
// else goes through run_list(): per codelet a few predictable branches and one virtual
// call. No lock, no allocation, no clock read (unless profiling), no signal call unless
// an observer is connected (flags checked, not Signals2's empty(), which locks).
#include <algorithm>
#include <chrono>
#include <set>

#include "mind_worker.hpp"
#include "mindgraph/mind.hpp"

namespace mindgraph {
namespace {
std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

bool Mind::inputs_changed(const Codelet& c) const {
  for (const auto& [memory, seen] : watched_[c.index_])
    if (memory->version() != seen) return true;
  return false;
}

void Mind::snapshot_inputs(const Codelet& c) {
  // Taken after the run, so the codelet's own writes to what it reads do not wake it.
  for (auto& [memory, seen] : watched_[c.index_]) seen = memory->version();
}

void Mind::run_steps(Codelet& c) {
  if (c.overrides_access_) c.access_memory_objects();
  if (c.overrides_activation_) c.calculate_activation();
  run_proc(c);
}

void Mind::run_proc(Codelet& c) {
  Codelet::add_to(c.runs_, 1);
  if (c.activation_.load(std::memory_order_relaxed) >=
      c.threshold_.load(std::memory_order_relaxed)) {
    if (profiling_) [[unlikely]] {
      const std::int64_t t0 = steady_now_ns();
      c.proc();
      Codelet::add_to(c.time_ns_, steady_now_ns() - t0);
    } else {
      c.proc();
    }
    Codelet::add_to(c.procs_, 1);
  }
}

void Mind::rethrow_wrapped(const Codelet& c, std::uint64_t when, bool threaded) {
  try {
    throw;
  } catch (const CodeletError&) {
    throw;  // already names a codelet (a nested mind)
  } catch (const std::exception& e) {
    std::throw_with_nested(CodeletError(c.name(), c.type_name(), when, e.what(), threaded));
  } catch (...) {
    std::throw_with_nested(
        CodeletError(c.name(), c.type_name(), when, "unknown exception", threaded));
  }
}

// Flattened: run_steps() is inlined into this loop (the threaded workers call it too), which
// saves a call per codelet per cycle; the only call left is the virtual proc().
[[gnu::flatten]] void Mind::run_list(std::span<Codelet* const> list) {
  for (Codelet* c : list) {
    if (!c->enabled_.load(std::memory_order_relaxed)) continue;
    if (c->plain_) [[likely]] {
      // The common codelet: proc() only, every cycle. Nothing else to check for it.
      try {
        run_proc(*c);
      } catch (...) {
        rethrow_wrapped(*c, context_.cycle, false);
      }
    } else {
      const bool on_change = c->run_mode_ == RunMode::OnChange;
      if (on_change && !inputs_changed(*c)) continue;
      try {  // zero cost unless something throws
        run_steps(*c);
      } catch (...) {
        rethrow_wrapped(*c, context_.cycle, false);
      }
      if (on_change) snapshot_inputs(*c);
    }
    // Outside the try: an observer's exception is the observer's, not the codelet's.
    if (observers_.codelets_) [[unlikely]]
      observers_.codelet_ran_(*c);
  }
}

void Mind::set_profiling(bool on) {
  profiling_ = on;
  dispatch_epoch_.fetch_add(1, std::memory_order_relaxed);  // the list does not time
}

void Mind::detach_dispatch() {
  for (Dispatch& d : dispatch_) {
    if (d.proc == nullptr) continue;
    Codelet& c = *d.codelet;
    const std::uint64_t n = c.batched();
    Codelet::add_to(c.runs_, n);
    Codelet::add_to(c.procs_, n);
    c.batch_ = nullptr;
    d.proc = nullptr;
  }
  dispatch_epoch_.fetch_add(1, std::memory_order_relaxed);  // rebuilt by the next cycle
}

void Mind::rebuild_dispatch() {
  detach_dispatch();
  dispatch_seen_ = dispatch_epoch_.load(std::memory_order_relaxed);
  const std::uint64_t now = dispatch_cycles_.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < order_.size(); ++i) {
    Codelet& c = *order_[i];
    Dispatch& d = dispatch_[i];
    d.codelet = &c;
    if (!c.dispatch_eligible()) continue;  // the general path
    d.proc = c.proc_fn_ != nullptr ? c.proc_fn_ : [](Codelet& x) { x.proc(); };
    c.batch_ = &dispatch_cycles_;
    c.batch_base_ = now;
  }
}

void Mind::credit_dispatched(std::size_t end) {
  for (std::size_t i = 0; i < end; ++i) {
    if (dispatch_[i].proc == nullptr) continue;  // counted by the general path
    Codelet::add_to(dispatch_[i].codelet->runs_, 1);
    Codelet::add_to(dispatch_[i].codelet->procs_, 1);
  }
}

// Not flattened: the loop keeps its few values in registers only when the general path
// (run_list, with its observers and signals) stays out of line.
void Mind::run_cycle() {
  if (profiling_ || observers_.codelets_) [[unlikely]] {
    run_list(order_);
    return;
  }
  if (dispatch_epoch_.load(std::memory_order_relaxed) != dispatch_seen_) [[unlikely]]
    rebuild_dispatch();
  const std::uint64_t epoch = dispatch_seen_;
  const Dispatch* const begin = dispatch_.data();
  const Dispatch* const end = begin + dispatch_.size();
  const Dispatch* d = begin;
  try {  // zero cost unless something throws
    for (; d != end; ++d) {
      if (d->proc != nullptr) [[likely]]
        d->proc(*d->codelet);
      else
        run_general(*d->codelet);
      if (dispatch_epoch_.load(std::memory_order_relaxed) != epoch) [[unlikely]]
        break;
    }
  } catch (...) {
    dispatch_failed(static_cast<std::size_t>(d - begin));
  }
  if (d != end) [[unlikely]] {
    // Run d changed some codelet's state (disabled one, moved a threshold): the rest of
    // this cycle sees it at once, as in run_list(). The list is rebuilt next cycle.
    const auto i = static_cast<std::size_t>(d - begin);
    credit_dispatched(i + 1);
    run_list(std::span<Codelet* const>(order_).subspan(i + 1));
    return;
  }
  Codelet::add_to(dispatch_cycles_, 1);
}

void Mind::run_general(Codelet& c) {
  Codelet* const one[] = {&c};
  run_list(one);
}

void Mind::dispatch_failed(std::size_t i) {
  credit_dispatched(i);
  const Dispatch& d = dispatch_[i];
  if (d.proc == nullptr) throw;          // from run_list(): already a CodeletError
  Codelet::add_to(d.codelet->runs_, 1);  // it ran; its proc() did not finish
  rethrow_wrapped(*d.codelet, context_.cycle, false);
}

void Mind::start_clock() {
  clock_.cycle = context_.cycle;
  if (wall_clock_) clock_.wall_ns = steady_now_ns();
}

void Mind::step() {
  if (running_) [[unlikely]]
    check_not_running("step()");
  if (threaded_cycles_) [[unlikely]] {
    step_threaded();
    return;
  }
  if (!prepared_) [[unlikely]]
    prepare();
  start_clock();
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_begin_(*this, context_.cycle);
  run_cycle();
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_end_(*this, context_.cycle);
  ++context_.cycle;
  ++context_.episode_step;
}

void Mind::run(std::uint64_t cycles) {
  for (std::uint64_t i = 0; i < cycles; ++i) step();
}

void Mind::settle(const Memory& changed) {
  check_not_running("settle()");
  if (!prepared_) prepare();
  auto it = settle_lists_.find(&changed);
  if (it == settle_lists_.end()) {
    // Downstream closure over current-cycle reads, excluding the memory's own writers.
    // Computed once per memory (cached until the mind changes).
    std::set<const Memory*> dirty{&changed};
    const Memory* container_of = changed.parent();
    if (container_of) dirty.insert(container_of);
    std::vector<Codelet*> list;
    for (Codelet* c : order_) {
      const CodeletNode& node = nodes_[c->index_];
      const auto has = [&](const std::vector<Memory*>& v) {
        return std::find(v.begin(), v.end(), &changed) != v.end();
      };
      // Its writer (of the memory, or of that container member) keeps the outside value.
      const bool writes_changed = has(node.writes) || has(node.targets);
      const bool reads_dirty = std::any_of(node.reads.begin(), node.reads.end(),
                                           [&](const Memory* m) { return dirty.count(m) != 0; });
      if (writes_changed || !reads_dirty) continue;
      list.push_back(c);
      dirty.insert(node.writes.begin(), node.writes.end());
    }
    it = settle_lists_.emplace(&changed, std::move(list)).first;
  }
  start_clock();
  context_.settling = true;
  try {
    run_list(it->second);
  } catch (...) {
    context_.settling = false;
    throw;
  }
  context_.settling = false;
}

void Mind::begin_episode() {
  check_not_running("begin_episode()");
  ++context_.episode;
  context_.episode_step = 0;
  for (auto& n : nodes_) n.codelet->on_episode_begin();
  observers_.episode_begin_(*this, context_.episode);
}

void Mind::end_episode() {
  check_not_running("end_episode()");
  for (auto& n : nodes_) n.codelet->on_episode_end();
  observers_.episode_end_(*this, context_.episode);
}

}  // namespace mindgraph
