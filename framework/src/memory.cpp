#include "mindgraph/memory.hpp"

#include <chrono>

namespace mindgraph {

Memory::Memory(std::string name, std::uint32_t id, const TypeInfo& type, const Clock* clock,
               Kind kind)
    : name_(std::move(name)), id_(id), kind_(kind), type_(&type), clock_(clock) {}

Memory::~Memory() = default;

double Memory::evaluation() const {
  if (kind_ == Kind::Container)
    return static_cast<const MemoryContainer*>(this)->current().evaluation();
  return evaluation_;
}

boost::signals2::connection Memory::on_change(const ChangeSignal::slot_type& slot) {
  auto connection = changed_.connect(slot);
  observed_ = true;
  update_slow();
  return connection;
}

// The slow part of touch(): only memories that are observed, container members, or in
// the threaded mode get here.
void Memory::notify() {
  if (live_clock_)
    wall_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::steady_clock::now().time_since_epoch())
                   .count();
  if (parent_ != nullptr) parent_->member_changed();
  if (observed_) {
    // Signals2's empty() takes a lock, so it is asked only here, for observed memories:
    // once nobody listens any more, writes return to the fast path.
    if (changed_.empty()) {
      observed_ = false;
      update_slow();
    } else {
      changed_(*this);
    }
  }
  if (forward_ != nullptr) (*forward_)(*this);
  for (MemoryListener* l : listeners_) l->memory_changed(*this);
}

void Memory::set_parent(MemoryContainer* parent) {
  parent_ = parent;
  update_slow();
}

void Memory::throw_type_mismatch(std::type_index requested, const char* access) const {
  const auto& registry = TypeRegistry::current();
  if (kind_ == Kind::Container && std::string_view(access) == "write")
    throw TypeMismatch("write of memory '" + name_ + "' as type '" + registry.name_of(requested) +
                       "': it is a container of type '" + type_->name +
                       "'; write to one of its members");
  throw TypeMismatch(std::string(access) + " of memory '" + name_ + "' as type '" +
                     registry.name_of(requested) + "', but it holds type '" + type_->name + "'");
}

void Memory::throw_container_write() const {
  throw TypeMismatch("memory '" + name_ + "' is a container of type '" + type_->name +
                     "': set the evaluation of one of its members");
}

}  // namespace mindgraph

namespace mindgraph::detail {
void check_port_type(const Memory& memory, std::type_index port_type, bool output) {
  const auto& registry = TypeRegistry::current();
  if (output && memory.is_container())
    throw TypeMismatch("output port bound to container '" + memory.name() +
                       "': bind it to the writer's own member (MemoryContainer::add_member)");
  if (memory.type().index != port_type)
    throw TypeMismatch(std::string(output ? "output" : "input") + " port of type '" +
                       registry.name_of(port_type) + "' bound to memory '" + memory.name() +
                       "', which holds type '" + memory.type().name + "'");
}
}  // namespace mindgraph::detail
