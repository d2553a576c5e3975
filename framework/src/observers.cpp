// Observers of a Mind. The cycle and codelet signals are emitted by the schedulers behind
// plain flags; memory changes are forwarded from each declared memory (containers
// included: a member's write reaches the observers as a change of its container).
#include "mindgraph/observers.hpp"

#include "mindgraph/mind.hpp"

namespace mindgraph {

boost::signals2::connection Observers::on_memory_changed(const MemorySignal::slot_type& s) {
  auto connection = memory_changed_.connect(s);
  if (!forwarding_memories_) {
    // Every memory forwards to the one signal, whatever the number of observers; memories created
    // later get theirs when they are created (Mind::forward_changes).
    forwarding_memories_ = true;
    for (const auto& m : mind_->memories()) mind_->forward_changes(*m);
  }
  return connection;
}

boost::signals2::connection Observers::on_codelet_ran(const CodeletSignal::slot_type& s) {
  codelets_ = true;
  // The dispatch list does not notify: the Mind goes back to the general path.
  mind_->dispatch_epoch_.fetch_add(1, std::memory_order_relaxed);
  return codelet_ran_.connect(s);
}

void Mind::forward_changes(Memory& m) {
  if (!observers_.forwarding_memories_) return;
  // A pointer to the Mind's signal, not a slot on the memory's own: one signal call per
  // write instead of two.
  m.forward_ = &observers_.memory_changed_;
  m.update_slow();
}

}  // namespace mindgraph
