#include "mindgraph/memory.hpp"

namespace mindgraph {

Memory::Memory(std::string name, std::uint32_t id, const TypeInfo& type, const Clock* clock,
               Kind kind)
    : name_(std::move(name)), id_(id), kind_(kind), type_(&type), clock_(clock) {}

Memory::~Memory() = default;

double Memory::evaluation() const {
  if (kind_ == Kind::Container) return static_cast<const MemoryContainer*>(this)->pick().evaluation();
  return evaluation_;
}

boost::signals2::connection Memory::on_change(const ChangeSignal::slot_type& slot) {
  slow_touch_ = true;
  return changed_.connect(slot);
}

void Memory::notify() {
  if (parent_ != nullptr) parent_->member_changed();
  if (!changed_.empty()) changed_(*this);
}

void Memory::set_parent(MemoryContainer* parent) {
  parent_ = parent;
  slow_touch_ = true;
}

void Memory::throw_type_mismatch(std::type_index requested, const char* access) const {
  const auto& registry = TypeRegistry::global();
  if (kind_ == Kind::Container && std::string_view(access) == "write")
    throw TypeMismatch("memory '" + name_ + "' is a container: write to one of its members");
  throw TypeMismatch(std::string(access) + " of memory '" + name_ + "' as type '" +
                     registry.name_of(requested) + "', but it holds type '" + type_->name + "'");
}

}  // namespace mindgraph
