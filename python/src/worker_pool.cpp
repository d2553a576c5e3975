#include "worker_pool.hpp"

namespace mindgraph::python {
namespace {
// How long a waiting thread spins before it sleeps: a vector step of 1,024 envs takes about
// 50-100 us and Python's part of a call a few us, so the next call usually comes within the
// spin and wakes no one through the kernel; a longer wait (other Python code between two
// calls) sleeps. The spin yields the core now and then, for a busy machine.
constexpr int kSpins = 4000;

inline void relax(int i) {
  if ((i & 63) == 63) {
    std::this_thread::yield();
    return;
  }
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

WorkerPool::WorkerPool(int threads) {
  const int extra = threads > 1 ? threads - 1 : 0;
  chunks_run_.assign(static_cast<std::size_t>(extra + 1), 0);
  workers_.reserve(static_cast<std::size_t>(extra));
  for (int k = 1; k <= extra; ++k) workers_.emplace_back([this, k] { loop(k); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::work(std::uint32_t generation, Job job, void* context, int chunks, int thread) {
  const std::uint64_t high = static_cast<std::uint64_t>(generation) << 32;
  for (;;) {
    std::uint64_t c = claim_.load(std::memory_order_acquire);
    int chunk;
    do {
      if ((c & ~0xffffffffULL) != high) return;  // the next call: not ours
      chunk = static_cast<int>(c & 0xffffffffULL);
      if (chunk >= chunks) return;
    } while (!claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel,
                                           std::memory_order_acquire));
    bool failed = false;
    ++chunks_run_[static_cast<std::size_t>(thread)];
    try {
      job(context, chunk, thread);
    } catch (...) {
      failed = true;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    int done = 1;
    if (failed) {  // skip what is left: claim it all at once
      std::uint64_t rest = claim_.load(std::memory_order_acquire);
      while ((rest & ~0xffffffffULL) == high && static_cast<int>(rest & 0xffffffffULL) < chunks &&
             !claim_.compare_exchange_weak(rest, high | static_cast<std::uint64_t>(chunks),
                                           std::memory_order_acq_rel, std::memory_order_acquire)) {
      }
      if ((rest & ~0xffffffffULL) == high && static_cast<int>(rest & 0xffffffffULL) < chunks)
        done += chunks - static_cast<int>(rest & 0xffffffffULL);
    }
    if (finished_.fetch_add(done, std::memory_order_acq_rel) + done == chunks) {
      std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to sleep
      done_.notify_one();
    }
  }
}

void WorkerPool::dispatch(int chunks, Job job, void* context) {
  std::uint32_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    chunks_ = chunks;
    error_ = nullptr;
    finished_.store(0, std::memory_order_relaxed);
    generation = generation_.load(std::memory_order_relaxed) + 1;
    claim_.store(static_cast<std::uint64_t>(generation) << 32, std::memory_order_release);
    generation_.store(generation, std::memory_order_release);
  }
  start_.notify_all();
  work(generation, job, context, chunks, 0);
  for (int i = 0; i < kSpins && finished_.load(std::memory_order_acquire) != chunks; ++i) relax(i);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_.load(std::memory_order_acquire) == chunks; });
  if (error_) std::rethrow_exception(error_);
}

void WorkerPool::loop(int thread) {
  std::uint32_t seen = 0;
  for (;;) {
    for (int i = 0; i < kSpins && generation_.load(std::memory_order_acquire) == seen; ++i)
      relax(i);
    Job job;
    void* context;
    int chunks;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      seen = generation_.load(std::memory_order_acquire);
      if (stop_) return;
      job = job_;
      context = context_;
      chunks = chunks_;
    }
    work(seen, job, context, chunks, thread);
  }
}

}  // namespace mindgraph::python
