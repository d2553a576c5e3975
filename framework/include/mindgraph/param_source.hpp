#pragma once
// A modulable parameter as a codelet holds it: either its constant or the value of a double
// memory the architecture bound it to (`alpha: {memory: learning_rate}`). Bound once, when
// the codelet is created (CodeletConfig::param_source()); a per-cycle read is one load
// through a pointer and a range test — no lookup by name, no virtual call, no allocation.
//
// The value read from a memory is kept in the parameter's manifest range by clamping: a
// modulator that overshoots (a learning rate pushed above 1) saturates at the bound, as a
// physiological signal would, instead of failing a training run on a transient. A NaN has no
// place in any range and no nearest bound: reading one throws std::domain_error naming the
// parameter and the memory (the cycle then fails as a CodeletError). A constant was checked
// against the range when the architecture was loaded, so it always passes the test.
#include <limits>
#include <string>

#include "mindgraph/memory.hpp"

namespace mindgraph {

class ParamSource {
 public:
  ParamSource() = default;
  /// A constant (already checked against the parameter's range).
  explicit ParamSource(double constant) : constant_(constant) {}
  /// The value of `memory`, clamped into [min, max]; `name` is the parameter's (messages).
  ParamSource(const MemoryOf<double>& memory, double min, double max, const std::string* name)
      : value_(&memory.value), min_(min), max_(max), memory_(&memory), name_(name) {}

  // The pointer of a constant points into the object itself: a copy points into the copy.
  ParamSource(const ParamSource& o) { *this = o; }
  ParamSource& operator=(const ParamSource& o) {
    constant_ = o.constant_;
    value_ = o.memory_ != nullptr ? o.value_ : &constant_;
    min_ = o.min_;
    max_ = o.max_;
    memory_ = o.memory_;
    name_ = o.name_;
    return *this;
  }

  /// The value for this cycle.
  double get() const {
    const double v = *value_;
    if (v >= min_ && v <= max_) [[likely]]
      return v;
    return outside(v);
  }
  double operator*() const { return get(); }

  /// True when the parameter is fed by a memory.
  bool from_memory() const { return memory_ != nullptr; }
  /// The memory (nullptr for a constant).
  const Memory* memory() const { return memory_; }

 private:
  [[gnu::noinline]] double outside(double v) const;  // clamp, or throw on NaN

  double constant_ = 0.0;
  const double* value_ = &constant_;
  double min_ = -std::numeric_limits<double>::infinity();
  double max_ = std::numeric_limits<double>::infinity();
  const Memory* memory_ = nullptr;
  const std::string* name_ = nullptr;  // the manifest's, which outlives the codelet
};

}  // namespace mindgraph
