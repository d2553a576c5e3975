#pragma once
// The `run:` keys that count something (episodes, steps, the seed): a whole number >= 0 with
// a default. Shared by the protocols' manifests (settings.cpp, multi_agent_protocol.cpp).
#include <cstdint>
#include <string>
#include <utility>

#include "mindgraph/manifest.hpp"

namespace mindgraph::experiment {

inline ParamSpec count_key(std::string name, std::int64_t def, std::string doc) {
  ParamSpec k{};
  k.name = std::move(name);
  k.type = ParamType::Int;
  k.default_value = ParamValue{def};
  k.min = 0;
  k.doc = std::move(doc);
  return k;
}

}  // namespace mindgraph::experiment
