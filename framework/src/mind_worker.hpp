#pragma once
// Private to the framework: one thread of the threaded mode (defined here so that Mind's
// members are complete wherever Mind is constructed or destroyed), and the per-thread
// random stream that container picks draw from on a worker's thread.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "mindgraph/mind.hpp"

namespace mindgraph {
namespace detail {
/// The running worker's stream (null outside worker threads: the Mind's stream is used).
extern thread_local Rng* worker_rng;
}  // namespace detail

struct Mind::Worker final : MemoryListener {
  Codelet* codelet = nullptr;
  std::vector<std::mutex*> locks;  // every memory it touches, in id order (no deadlock)
  std::vector<Memory*> watched;    // OnChange: the inputs whose writes wake it
  std::mutex mutex;                // guards `dirty` and the sleep
  std::condition_variable wake;
  bool dirty = true;  // OnChange: an input changed (true: run once first)
  Rng rng;            // this thread's stream, seeded from the Mind's
  std::thread thread;

  // Called on the writer's thread, inside the write (the writer holds memory locks; this
  // takes only `mutex`, which is never held while taking memory locks: no deadlock).
  void memory_changed(const Memory&) override;
};

/// The threads of threaded cycles (Mind::set_threaded_cycles): one per codelet, parked
/// between two step()s on `go`, each running its codelet once per generation.
struct Mind::CyclePool {
  struct Slot {
    Codelet* codelet = nullptr;
    std::vector<std::mutex*> locks;  // every memory it touches, in id order (no deadlock)
    Rng rng;
    std::thread thread;
    // ThreadedOrder::Dataflow: the slots that come before this one in order() and share a
    // memory with it that one of the two writes (this one runs after they are done), and
    // the slots that so wait for this one.
    std::vector<std::size_t> after;
    std::vector<std::size_t> successors;
    std::size_t waiting = 0;        // of `after`, not yet done this cycle (guarded by mutex)
    std::condition_variable ready;  // waiting reached 0, or the cycle failed
  };
  std::vector<std::unique_ptr<Slot>> slots;
  std::mutex mutex;  // guards the fields below and the slots' `waiting`; never held while
                     // taking memory locks
  std::condition_variable go;
  std::condition_variable done;
  std::uint64_t generation = 0;
  std::size_t pending = 0;
  bool quit = false;
  std::exception_ptr error;  // the first of this cycle, already a CodeletError
  std::chrono::steady_clock::time_point last_start{};
};

}  // namespace mindgraph
