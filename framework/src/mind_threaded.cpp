// The threaded, asynchronous mode (CST's way of running): one thread per codelet.
#include <algorithm>
#include <chrono>

#include "mind_worker.hpp"

namespace mindgraph {


namespace {
void add_memory_locks(const Memory* m, std::vector<const Memory*>& out) {
  out.push_back(m);
  if (m->is_container()) {
    const auto* c = static_cast<const MemoryContainer*>(m);
    for (std::size_t i = 0; i < c->size(); ++i) out.push_back(&c->member(i));
  }
  // A member's write also updates its container.
  if (m->parent() != nullptr) add_memory_locks(m->parent(), out);
}
}  // namespace

Mind::~Mind() {
  if (running_) {
    stop_requested_ = true;
    try {
      stop();
    } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; the
                     // error was the caller's to collect with stop().
    }
  }
}

void Mind::start() {
  if (running_) throw std::logic_error("start(): the threaded mode already runs");
  if (!prepared_) prepare();
  stop_requested_ = false;
  first_error_ = nullptr;
  failed_codelet_ = nullptr;
  workers_.clear();
  for (const auto& node : nodes_) {
    if (!node.codelet->enabled()) continue;
    auto worker = std::make_unique<Worker>();
    worker->codelet = node.codelet.get();
    std::vector<const Memory*> used;
    for (const auto* list : {&node.reads, &node.previous_reads, &node.writes, &node.broadcast})
      for (const Memory* m : *list) add_memory_locks(m, used);
    std::sort(used.begin(), used.end(),
              [](const Memory* a, const Memory* b) { return a->id() < b->id(); });
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (const Memory* m : used) worker->locks.push_back(&m->mutex());
    if (node.codelet->run_mode() == RunMode::OnChange) {
      Worker* w = worker.get();
      for (const auto* list : {&node.reads, &node.previous_reads})
        for (Memory* m : *list)
          worker->connections.emplace_back(m->on_change([w](const Memory&) {
            {
              std::lock_guard lock(w->mutex);
              w->dirty = true;
            }
            w->wake.notify_one();
          }));
    }
    workers_.push_back(std::move(worker));
  }
  running_ = true;
  for (std::size_t i = 0; i < workers_.size(); ++i)
    workers_[i]->thread = std::thread([this, i] { thread_loop(i); });
}

void Mind::thread_loop(std::size_t index) {
  Worker& w = *workers_[index];
  Codelet& c = *w.codelet;
  const bool on_change = c.run_mode() == RunMode::OnChange;
  while (!stop_requested_) {
    if (on_change) {
      std::unique_lock lock(w.mutex);
      w.wake.wait(lock, [&] { return w.dirty || stop_requested_; });
      if (stop_requested_) break;
      w.dirty = false;
    }
    try {
      for (std::mutex* m : w.locks) m->lock();
      try {
        if (c.overrides_access_) c.access_memory_objects();
        if (c.overrides_activation_) c.calculate_activation();
        ++c.runs_;
        if (c.activation_ >= c.threshold_) {
          c.proc();
          ++c.procs_;
        }
      } catch (...) {
        for (auto it = w.locks.rbegin(); it != w.locks.rend(); ++it) (*it)->unlock();
        throw;
      }
      for (auto it = w.locks.rbegin(); it != w.locks.rend(); ++it) (*it)->unlock();
    } catch (...) {
      {
        std::lock_guard lock(error_mutex_);
        if (!first_error_) {
          first_error_ = std::current_exception();
          failed_codelet_ = &c;
        }
      }
      stop_requested_ = true;
      for (auto& other : workers_) other->wake.notify_all();
      break;
    }
    if (!on_change) {
      std::unique_lock lock(w.mutex);
      w.wake.wait_for(lock, c.time_step(), [&] { return stop_requested_.load(); });
    }
  }
}

void Mind::stop() {
  if (!running_) return;
  stop_requested_ = true;
  for (auto& w : workers_) {
    { std::lock_guard lock(w->mutex); }
    w->wake.notify_all();
  }
  for (auto& w : workers_)
    if (w->thread.joinable()) w->thread.join();
  workers_.clear();
  running_ = false;
  if (first_error_) {
    std::exception_ptr error = first_error_;
    first_error_ = nullptr;
    try {
      std::rethrow_exception(error);
    } catch (...) {
      rethrow_wrapped(*failed_codelet_);
    }
  }
}

}  // namespace mindgraph
