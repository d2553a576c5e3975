#include "mindgraph/codelet.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mindgraph {
namespace {
void check_unit(double v, const std::string& codelet, const char* what) {
  if (!(v >= 0.0 && v <= 1.0))  // also false for NaN
    throw std::out_of_range(
        fmt::format("codelet '{}': {} must be in [0, 1], got {}", codelet, what, v));
}
}  // namespace

void Codelet::set_activation(double a) {
  check_unit(a, name_, "activation");
  const bool was = dispatch_eligible();
  activation_.store(a, std::memory_order_relaxed);
  note_dispatch_change(was);
}

void Codelet::set_threshold(double t) {
  check_unit(t, name_, "threshold");
  const bool was = dispatch_eligible();
  threshold_.store(t, std::memory_order_relaxed);
  note_dispatch_change(was);
}

void Codelet::set_enabled(bool e) {
  const bool was = dispatch_eligible();
  enabled_.store(e, std::memory_order_relaxed);
  note_dispatch_change(was);
}

CodeletError::CodeletError(std::string codelet, std::string type, std::uint64_t cycle,
                           std::string what, bool threaded)
    : std::runtime_error(
          threaded ? fmt::format("codelet '{}' (type {}) failed in its run {} (threaded mode): {}",
                                 codelet, type, cycle, what)
                   : fmt::format("codelet '{}' (type {}) failed in cycle {}: {}", codelet, type,
                                 cycle, what)),
      codelet_(std::move(codelet)),
      type_(std::move(type)),
      cycle_(cycle),
      threaded_(threaded) {}

}  // namespace mindgraph
