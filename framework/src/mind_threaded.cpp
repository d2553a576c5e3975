// The threaded, asynchronous scheduler (CST's way of running): one thread per codelet,
// each looping on its own time step (RunMode::Cycle) or waiting for a change of one of its
// inputs (RunMode::OnChange). A run holds the mutexes of every memory the codelet uses,
// locked in id order (a total order: no deadlock), so memories are shared safely.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "mind_worker.hpp"

namespace mindgraph {
namespace detail {
thread_local Rng* worker_rng = nullptr;
}  // namespace detail

namespace {
// The listener of the running worker: a worker's own writes do not wake it.
thread_local const MemoryListener* current_worker = nullptr;

void add_memory_locks(const Memory* m, std::vector<const Memory*>& out) {
  out.push_back(m);
  if (m->is_container()) {
    const auto* c = static_cast<const MemoryContainer*>(m);
    for (std::size_t i = 0; i < c->size(); ++i) out.push_back(&c->member(i));
  }
  // A member's write also updates its container.
  if (m->parent() != nullptr) add_memory_locks(m->parent(), out);
}

/// Locks every mutex of a run, in the given (id) order; unlocks in reverse.
class LockAll {
 public:
  explicit LockAll(const std::vector<std::mutex*>& locks) : locks_(locks) {
    for (std::mutex* m : locks_) m->lock();
  }
  ~LockAll() {
    for (auto it = locks_.rbegin(); it != locks_.rend(); ++it) (*it)->unlock();
  }
  LockAll(const LockAll&) = delete;
  LockAll& operator=(const LockAll&) = delete;

 private:
  const std::vector<std::mutex*>& locks_;
};

template <class F>
void for_each_memory(const std::vector<std::unique_ptr<Memory>>& memories, F f) {
  for (const auto& m : memories) {
    f(*m);
    if (m->is_container()) {
      auto& c = static_cast<MemoryContainer&>(*m);
      for (std::size_t i = 0; i < c.size(); ++i) f(c.member(i));
    }
  }
}
}  // namespace

void Mind::Worker::memory_changed(const Memory&) {
  if (current_worker == this) return;  // its own writes do not wake it (as in step())
  {
    std::lock_guard lock(mutex);
    dirty = true;
  }
  wake.notify_one();
}

Mind::~Mind() {
  if (running_) {
    try {
      stop();
    } catch (const std::exception& e) {
      // A destructor must not throw; the error was the caller's to collect with stop().
      // Say so rather than lose it.
      std::fprintf(stderr, "mindgraph: error of the threaded mode, not collected by stop(): %s\n",
                   e.what());
    }
  }
  end_cycle_pool();  // its threads first: they run the codelets
  // Codelets go first, while the memories, clock and observers they may use still exist.
  nodes_.clear();
  writer_of_.clear();
  value_counts_.clear();
}

void Mind::start() {
  check_not_running("start()");
  if (threaded_cycles_)
    throw std::logic_error(
        "start() while threaded cycles are on (set_threaded_cycles(false) first)");
  if (!prepared_) prepare();
  detach_dispatch();  // the workers count each run themselves
  stop_requested_ = false;
  failed_ = false;
  first_error_ = nullptr;
  workers_.clear();
  clock_.cycle = context_.cycle;
  clock_.wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::steady_clock::now().time_since_epoch())
                       .count();
  for (const auto& node : nodes_) {
    auto worker = std::make_unique<Worker>();
    worker->codelet = node.codelet.get();
    worker->rng.reseed(rng_());  // in declaration order: the seeds are reproducible
    std::vector<const Memory*> used;
    for (const auto* list : {&node.reads, &node.previous_reads, &node.writes, &node.broadcast})
      for (const Memory* m : *list) add_memory_locks(m, used);
    std::sort(used.begin(), used.end(),
              [](const Memory* a, const Memory* b) { return a->id() < b->id(); });
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (const Memory* m : used) worker->locks.push_back(&m->mutex());
    if (node.codelet->run_mode() == RunMode::OnChange) {
      for (const auto* list : {&node.reads, &node.previous_reads})
        for (Memory* m : *list) worker->watched.push_back(m);  // a container: any member
    }
    workers_.push_back(std::move(worker));
  }
  // From here until stop(), nothing but the workers (under memory locks) touches memories'
  // listener lists or flags.
  for (auto& w : workers_)
    for (Memory* m : w->watched) {
      m->listeners_.push_back(w.get());
      m->update_slow();
    }
  for_each_memory(memories_, [](Memory& m) {
    m.live_clock_ = true;
    m.update_slow();
  });
  for (auto& w : workers_) w->codelet->rng_ = &w->rng;
  running_ = true;
  try {
    for (std::size_t i = 0; i < workers_.size(); ++i)
      workers_[i]->thread = std::thread([this, i] { thread_loop(i); });
  } catch (...) {  // could not create a thread: undo, report
    stop();
    throw;
  }
}

void Mind::thread_loop(std::size_t index) {
  Worker& w = *workers_[index];
  Codelet& c = *w.codelet;
  current_worker = &w;
  detail::worker_rng = &w.rng;
  const bool on_change = c.run_mode() == RunMode::OnChange;
  while (!stop_requested_.load(std::memory_order_acquire)) {
    if (on_change) {
      std::unique_lock lock(w.mutex);
      w.wake.wait(lock, [&] { return w.dirty || stop_requested_.load(); });
      if (stop_requested_) break;
      w.dirty = false;
    }
    if (c.enabled()) {
      const std::uint64_t run = c.run_count();
      try {
        LockAll locked(w.locks);
        try {
          run_steps(c);
        } catch (...) {
          rethrow_wrapped(c, run, true);
        }
        if (observers_.codelets_) observers_.codelet_ran_(c);
      } catch (...) {
        {
          std::lock_guard lock(error_mutex_);
          if (!first_error_) first_error_ = std::current_exception();
        }
        stop_requested_ = true;
        failed_.store(true, std::memory_order_release);
        for (auto& other : workers_) {
          if (other.get() == &w) continue;
          { std::lock_guard lock(other->mutex); }  // no lost wake-up
          other->wake.notify_all();
        }
        break;
      }
    }
    if (!on_change) {
      std::unique_lock lock(w.mutex);
      w.wake.wait_for(lock, c.time_step(), [&] { return stop_requested_.load(); });
    }
  }
  current_worker = nullptr;
  detail::worker_rng = nullptr;
}

void Mind::release_workers() {
  for (auto& w : workers_)
    for (Memory* m : w->watched) {
      auto& l = m->listeners_;
      l.erase(std::remove(l.begin(), l.end(), static_cast<MemoryListener*>(w.get())), l.end());
      m->update_slow();
    }
  for_each_memory(memories_, [](Memory& m) {
    m.live_clock_ = false;
    m.update_slow();
  });
  for (auto& w : workers_) w->codelet->rng_ = &rng_;
  workers_.clear();
}

void Mind::stop() {
  if (!running_) return;
  stop_requested_ = true;
  for (auto& w : workers_) {
    { std::lock_guard lock(w->mutex); }  // a worker between its check and its wait sees it
    w->wake.notify_all();
  }
  for (auto& w : workers_)
    if (w->thread.joinable()) w->thread.join();
  release_workers();
  running_ = false;
  failed_ = false;
  if (first_error_) {
    std::exception_ptr error = std::move(first_error_);
    first_error_ = nullptr;
    std::rethrow_exception(error);
  }
}

// --- threaded cycles --------------------------------------------------------------------

void Mind::set_threaded_cycles(bool on, std::chrono::microseconds period, ThreadedOrder order) {
  check_not_running("set_threaded_cycles()");
  if (period.count() < 0)
    throw std::invalid_argument("the period of threaded cycles is negative (" +
                                std::to_string(period.count()) + " us)");
  if (!on || order != threaded_order_) end_cycle_pool();  // the slots' `after` lists change
  threaded_cycles_ = on;
  threaded_order_ = order;
  cycle_period_ = period;
}

void Mind::end_cycle_pool() {
  if (!cycle_pool_) return;
  CyclePool& pool = *cycle_pool_;
  {
    std::lock_guard lock(pool.mutex);
    pool.quit = true;
  }
  pool.go.notify_all();
  for (auto& slot : pool.slots) slot->ready.notify_all();
  for (auto& slot : pool.slots)
    if (slot->thread.joinable()) slot->thread.join();
  for (auto& slot : pool.slots) slot->codelet->rng_ = &rng_;
  cycle_pool_.reset();
  dispatch_epoch_.fetch_add(1, std::memory_order_relaxed);  // the synchronous list again
}

void Mind::cycle_worker(std::size_t index) {
  CyclePool& pool = *cycle_pool_;
  CyclePool::Slot& slot = *pool.slots[index];
  Codelet& c = *slot.codelet;
  detail::worker_rng = &slot.rng;
  std::uint64_t seen = 0;
  for (;;) {
    bool skip = false;  // Dataflow: an earlier codelet of this cycle failed
    {
      std::unique_lock lock(pool.mutex);
      pool.go.wait(lock, [&] { return pool.quit || pool.generation != seen; });
      if (pool.quit) break;
      seen = pool.generation;
      // Dataflow: the earlier codelets it shares memories with run first. A failed cycle
      // runs nothing more (the ones already waiting give up), so no codelet reads what a
      // failed one left half-written.
      if (!slot.after.empty()) {
        slot.ready.wait(lock, [&] { return pool.quit || pool.error || slot.waiting == 0; });
        if (pool.quit) break;
        skip = static_cast<bool>(pool.error);
      }
    }
    std::exception_ptr error;
    if (c.enabled() && !skip) {
      LockAll locked(slot.locks);
      const bool on_change = c.run_mode() == RunMode::OnChange;
      if (!on_change || inputs_changed(c)) {
        try {
          try {
            run_steps(c);
          } catch (...) {
            rethrow_wrapped(c, context_.cycle, true);
          }
          if (on_change) snapshot_inputs(c);
          if (observers_.codelets_) observers_.codelet_ran_(c);
        } catch (...) {
          error = std::current_exception();
        }
      }
    }
    std::lock_guard lock(pool.mutex);
    // This thread's reference goes before the cycle is reported done: the stepping thread
    // then holds the only one, and the exception dies where it is caught (else this thread
    // could run its destructor while the catcher still reads it).
    const bool failed = error && !pool.error;
    if (failed) pool.error = std::move(error);
    error = nullptr;
    if (--pool.pending == 0) pool.done.notify_one();
    // Dataflow: wake the successors this one was the last to wait for, or, on a failure,
    // every waiting slot (they give up).
    if (failed) {
      for (auto& other : pool.slots) other->ready.notify_one();
    } else {
      for (const std::size_t s : slot.successors)
        if (--pool.slots[s]->waiting == 0) pool.slots[s]->ready.notify_one();
    }
  }
  detail::worker_rng = nullptr;
}

void Mind::order_dataflow(CyclePool& pool) {
  // What each codelet reads and writes (a container with its members, a member with its
  // container, as its locks), sorted for the intersections below.
  const std::size_t n = nodes_.size();
  std::vector<std::vector<const Memory*>> reads(n), writes(n);
  const auto sorted = [](std::vector<const Memory*>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  const auto meets = [](const std::vector<const Memory*>& a, const std::vector<const Memory*>& b) {
    auto i = a.begin();
    auto j = b.begin();
    while (i != a.end() && j != b.end()) {
      if (*i == *j) return true;
      if (*i < *j)
        ++i;
      else
        ++j;
    }
    return false;
  };
  std::vector<std::size_t> position(n, n);  // in order(); outside it: after everything
  const std::vector<Codelet*>& schedule = order();
  for (std::size_t k = 0; k < schedule.size(); ++k) position[schedule[k]->index_] = k;
  for (std::size_t i = 0; i < n; ++i) {
    const CodeletNode& node = nodes_[i];
    for (const auto* list : {&node.reads, &node.previous_reads, &node.broadcast})
      for (const Memory* m : *list) add_memory_locks(m, reads[i]);
    for (const auto* list : {&node.writes, &node.targets})
      for (const Memory* m : *list) add_memory_locks(m, writes[i]);
    sorted(reads[i]);
    sorted(writes[i]);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || position[j] > position[i] || (position[j] == position[i] && j > i)) continue;
      if (meets(writes[j], reads[i]) || meets(writes[j], writes[i]) || meets(reads[j], writes[i])) {
        pool.slots[i]->after.push_back(j);
        pool.slots[j]->successors.push_back(i);
      }
    }
}

void Mind::step_threaded() {
  if (!prepared_ || !cycle_pool_) {
    end_cycle_pool();  // the mind changed since the threads were made
    if (!prepared_) prepare();
    detach_dispatch();  // the threads count each run themselves
    auto pool = std::make_unique<CyclePool>();
    for (const auto& node : nodes_) {
      auto slot = std::make_unique<CyclePool::Slot>();
      slot->codelet = node.codelet.get();
      slot->rng.reseed(rng_());  // in declaration order: the seeds are reproducible
      std::vector<const Memory*> used;
      for (const auto* list : {&node.reads, &node.previous_reads, &node.writes, &node.broadcast})
        for (const Memory* m : *list) add_memory_locks(m, used);
      for (const Memory* m : node.targets) add_memory_locks(m, used);
      std::sort(used.begin(), used.end(),
                [](const Memory* a, const Memory* b) { return a->id() < b->id(); });
      used.erase(std::unique(used.begin(), used.end()), used.end());
      for (const Memory* m : used) slot->locks.push_back(&m->mutex());
      pool->slots.push_back(std::move(slot));
    }
    if (threaded_order_ == ThreadedOrder::Dataflow) order_dataflow(*pool);
    cycle_pool_ = std::move(pool);
    for (auto& slot : cycle_pool_->slots) slot->codelet->rng_ = &slot->rng;
    try {
      for (std::size_t i = 0; i < cycle_pool_->slots.size(); ++i)
        cycle_pool_->slots[i]->thread = std::thread([this, i] { cycle_worker(i); });
    } catch (...) {
      end_cycle_pool();
      throw;
    }
  }
  CyclePool& pool = *cycle_pool_;
  if (cycle_period_.count() > 0 && pool.generation > 0)
    std::this_thread::sleep_until(pool.last_start + cycle_period_);
  pool.last_start = std::chrono::steady_clock::now();
  start_clock();
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_begin_(*this, context_.cycle);
  std::exception_ptr error;
  {
    std::unique_lock lock(pool.mutex);
    pool.pending = pool.slots.size();
    for (auto& slot : pool.slots) slot->waiting = slot->after.size();
    ++pool.generation;
    pool.go.notify_all();
    pool.done.wait(lock, [&] { return pool.pending == 0; });
    error = std::move(pool.error);
    pool.error = nullptr;
  }
  if (error) std::rethrow_exception(error);  // the cycle does not complete
  if (observers_.cycles_) [[unlikely]]
    observers_.cycle_end_(*this, context_.cycle);
  ++context_.cycle;
  ++context_.episode_step;
}

}  // namespace mindgraph
