// Mind::save_runtime_state / load_runtime_state: the scheduler's bookkeeping for
// checkpoints. Values, codelet states, the random stream and the context are saved by the
// caller (experiment/src/checkpoint.cpp); this is what only the Mind can reach.
#include <stdexcept>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/state_io.hpp"

namespace mindgraph {
namespace {
using state_io::get;
using state_io::put;

[[noreturn]] void mismatch(const std::string& what) {
  throw std::runtime_error("the saved runtime state does not fit this mind: " + what);
}

template <class F>
void for_each_object(const std::vector<std::unique_ptr<Memory>>& memories, F&& f) {
  for (const auto& m : memories) {
    f(*m);
    if (m->is_container()) {
      auto& c = static_cast<MemoryContainer&>(*m);
      for (std::size_t i = 0; i < c.size(); ++i) f(c.member(i));
    }
  }
}
}  // namespace

void Mind::save_runtime_state(std::ostream& out) const {
  check_not_running("save_runtime_state()");
  put<std::uint64_t>(out, clock_.cycle);
  put<std::int64_t>(out, clock_.wall_ns);
  std::uint64_t count = 0;
  for_each_object(memories_, [&](const Memory&) { ++count; });
  put(out, count);
  for_each_object(memories_, [&](const Memory& m) {
    put<std::uint32_t>(out, m.id_);
    put(out, m.evaluation_);
    put(out, m.cycle_);
    put(out, m.wall_ns_);
    put(out, m.version_);
    if (m.is_container()) {
      const auto& c = static_cast<const MemoryContainer&>(m);
      put<std::uint64_t>(out, c.last_pick_);
      put<std::uint8_t>(out, c.has_pick_ ? 1 : 0);
      put(out, c.changes_);
      put(out, c.changes_at_pick_);
    }
  });
  put<std::uint64_t>(out, nodes_.size());
  for (const auto& node : nodes_) {
    const Codelet& c = *node.codelet;
    put(out, c.activation());
    put(out, c.threshold());
    put<std::uint8_t>(out, c.enabled() ? 1 : 0);
    put(out, c.run_count());
    put(out, c.proc_count());
  }
  put<std::uint64_t>(out, watched_.size());
  for (const auto& list : watched_) {
    put<std::uint64_t>(out, list.size());
    for (const auto& [memory, seen] : list) {
      put<std::uint32_t>(out, memory->id());
      put(out, seen);
    }
  }
}

void Mind::load_runtime_state(std::istream& in) {
  check_not_running("load_runtime_state()");
  if (!prepared_) prepare();
  get(in, clock_.cycle);
  get(in, clock_.wall_ns);
  std::uint64_t count = 0;
  for_each_object(memories_, [&](const Memory&) { ++count; });
  if (get<std::uint64_t>(in) != count) mismatch("another number of memories");
  for_each_object(memories_, [&](Memory& m) {
    if (get<std::uint32_t>(in) != m.id_) mismatch("memory '" + m.name() + "' has another id");
    get(in, m.evaluation_);
    get(in, m.cycle_);
    get(in, m.wall_ns_);
    get(in, m.version_);
    if (m.is_container()) {
      auto& c = static_cast<MemoryContainer&>(m);
      const auto pick = get<std::uint64_t>(in);
      const bool has = get<std::uint8_t>(in) != 0;
      if (has && pick >= c.size()) mismatch("container '" + m.name() + "' has fewer members");
      c.last_pick_ = static_cast<std::size_t>(pick);
      c.has_pick_ = has;
      get(in, c.changes_);
      get(in, c.changes_at_pick_);
    }
  });
  if (get<std::uint64_t>(in) != nodes_.size()) mismatch("another number of codelets");
  detach_dispatch();  // the counters below are stored whole
  for (auto& node : nodes_) {
    Codelet& c = *node.codelet;
    const auto activation = get<double>(in);
    const auto threshold = get<double>(in);
    c.set_activation(activation);  // range-checked: garbage is an error
    c.set_threshold(threshold);
    c.set_enabled(get<std::uint8_t>(in) != 0);
    c.runs_.store(get<std::uint64_t>(in), std::memory_order_relaxed);
    c.procs_.store(get<std::uint64_t>(in), std::memory_order_relaxed);
  }
  if (get<std::uint64_t>(in) != watched_.size()) mismatch("another number of watch lists");
  for (auto& list : watched_) {
    if (get<std::uint64_t>(in) != list.size()) mismatch("another publish-subscribe wiring");
    for (auto& [memory, seen] : list) {
      if (get<std::uint32_t>(in) != memory->id()) mismatch("another publish-subscribe wiring");
      get(in, seen);
    }
  }
}

}  // namespace mindgraph
