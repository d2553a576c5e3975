#include "mindgraph/codelet.hpp"

#include <cmath>
#include <stdexcept>

namespace mindgraph {
namespace {
void check_unit(double v, const std::string& codelet, const char* what) {
  if (!(v >= 0.0 && v <= 1.0))  // also false for NaN
    throw std::out_of_range("codelet '" + codelet + "': " + what + " must be in [0, 1], got " +
                            std::to_string(v));
}
}  // namespace

void Codelet::set_activation(double a) {
  check_unit(a, name_, "activation");
  activation_ = a;
}

void Codelet::set_threshold(double t) {
  check_unit(t, name_, "threshold");
  threshold_ = t;
}

CodeletError::CodeletError(std::string codelet, std::string type, std::uint64_t cycle,
                           std::string what)
    : std::runtime_error("codelet '" + codelet + "' (type " + type + ") failed in cycle " +
                         std::to_string(cycle) + ": " + what),
      codelet_(std::move(codelet)),
      cycle_(cycle) {}

}  // namespace mindgraph
