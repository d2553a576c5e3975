#pragma once
// A persistent pool of worker threads for the vector environment (GridVectorEnv).
// run(chunks, job) calls job(chunk, thread) once for each chunk 0 .. chunks - 1, the calling
// thread taking part (thread 0; the workers are 1 .. threads() - 1), and returns when every
// chunk is done. The chunks are claimed one at a time from a shared counter, so a worker
// the system has not scheduled yet costs nothing: the others take its share (on a busy
// machine the caller may do every chunk itself). The threads are made once, by the
// constructor, and wait between two calls (a short spin, then a condition variable), so a
// call creates no thread and allocates nothing. The first exception a chunk throws is
// rethrown by run() once every claimed chunk has finished (the chunks not yet claimed are
// skipped).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mindgraph::python {

class WorkerPool {
 public:
  /// `threads` >= 1 threads per run() (threads - 1 worker threads).
  explicit WorkerPool(int threads);
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Chunks each thread ran since the pool was made (thread 0: the callers'), for tests
  /// that check the workers take part. Read between two run() calls.
  const std::vector<std::int64_t>& chunks_run() const { return chunks_run_; }

  /// job(chunk, thread) for every chunk; F is called from several threads at once, never
  /// twice at a time with the same `thread`.
  template <class F>
  void run(int chunks, F& job) {
    if (workers_.empty() || chunks <= 1) {
      for (int c = 0; c < chunks; ++c) job(c, 0);
      chunks_run_[0] += chunks;
      return;
    }
    dispatch(
        chunks, [](void* f, int chunk, int thread) { (*static_cast<F*>(f))(chunk, thread); }, &job);
  }

 private:
  using Job = void (*)(void*, int, int);
  void dispatch(int chunks, Job job, void* context);
  void loop(int thread);
  // Claims and runs chunks of generation `generation` until none is left.
  void work(std::uint32_t generation, Job job, void* context, int chunks, int thread);

  std::vector<std::thread> workers_;
  std::vector<std::int64_t> chunks_run_;  // entry k written by thread k only
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  int chunks_ = 0;
  // generation << 32 | the next chunk to claim: a claim is a compare-and-swap that fails
  // once the generation moved on, so a late worker never takes a chunk of the next call
  // with the previous call's job.
  std::atomic<std::uint64_t> claim_{0};
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<int> finished_{0};  // chunks of this generation done (or skipped)
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace mindgraph::python
