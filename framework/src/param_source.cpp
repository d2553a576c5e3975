#include "mindgraph/param_source.hpp"

#include <cmath>
#include <stdexcept>

namespace mindgraph {

double ParamSource::outside(double v) const {
  if (std::isnan(v))
    throw std::domain_error("parameter '" + (name_ ? *name_ : std::string("?")) +
                            "' read NaN from memory '" +
                            (memory_ ? memory_->name() : std::string("?")) + "'");
  return v < min_ ? min_ : max_;  // out of the manifest's range: the nearest bound
}

}  // namespace mindgraph
