#pragma once
// Typed ports: what a codelet holds to read and write its memories. They are bound once,
// when the codelet is created, so a per-cycle access is a pointer dereference (plus a
// predictable branch for containers) — no lookup by name, no type check, no lock. The
// type is checked once, when the port is bound (TypeMismatch naming memory and types).
#include "mindgraph/memory.hpp"

namespace mindgraph {
namespace detail {
/// Binding-time check of a port against its memory (throws TypeMismatch).
void check_port_type(const Memory& memory, std::type_index port_type, bool output);
}  // namespace detail

template <class T>
class Input {
 public:
  Input() = default;
  explicit Input(const Memory* memory) : memory_(memory) {
    if (memory_ != nullptr) detail::check_port_type(*memory_, typeid(T), false);
    if (memory_ != nullptr && !memory_->is_container())
      value_ = &static_cast<const MemoryOf<T>*>(memory_)->value;
  }

  bool bound() const { return memory_ != nullptr; }
  const Memory& memory() const { return *memory_; }
  /// The value; for a container, the member its policy picks now.
  const T& get() const {
    if (value_ != nullptr) [[likely]]
      return *value_;
    return memory_->template get<T>();
  }
  const T& operator*() const { return get(); }
  const T* operator->() const { return &get(); }

 private:
  const Memory* memory_ = nullptr;
  const T* value_ = nullptr;
};

template <class T>
class Output {
 public:
  Output() = default;
  /// `memory` is a plain object (for a container, the member owned by this writer).
  explicit Output(Memory* memory) : memory_(memory) {
    if (memory_ == nullptr) return;
    detail::check_port_type(*memory_, typeid(T), true);
    value_ = &static_cast<MemoryOf<T>*>(memory_)->value;
  }

  bool bound() const { return memory_ != nullptr; }
  Memory& memory() const { return *memory_; }
  void set(const T& v) {
    *value_ = v;
    memory_->touch();
  }
  void set(const T& v, double evaluation) {
    *value_ = v;
    memory_->set_evaluation(evaluation);
  }
  /// In-place access (large values: vectors, matrices, structs). Call commit() after.
  T& ref() { return *value_; }
  const T& get() const { return *value_; }
  void commit() { memory_->touch(); }

 private:
  Memory* memory_ = nullptr;
  T* value_ = nullptr;
};

}  // namespace mindgraph
