#pragma once
// Private: one thread of the threaded mode (defined here so that Mind's members are complete
// wherever Mind is constructed or destroyed).
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "mindgraph/mind.hpp"

namespace mindgraph {

struct Mind::Worker {
  Codelet* codelet = nullptr;
  std::vector<std::mutex*> locks;  // every memory it touches, in id order (no deadlock)
  std::mutex mutex;                // guards `dirty` and the sleep
  std::condition_variable wake;
  bool dirty = true;
  std::vector<boost::signals2::scoped_connection> connections;
  std::thread thread;
};

}  // namespace mindgraph
