#pragma once
// How one codelet instance is connected: which memory each port uses, its parameters and
// its scheduling. The YAML loader produces these; programs can write them directly.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "mindgraph/codelet.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/manifest.hpp"

namespace mindgraph {

struct PortBinding {
  std::string port;
  std::string memory;
  /// Read the value of the previous cycle: the reader runs before the memory's writer,
  /// which is how a feedback loop keeps a defined order.
  bool previous = false;
  SourceLocation where;
};

struct Wiring {
  std::vector<PortBinding> inputs;
  std::vector<PortBinding> outputs;
  std::vector<PortBinding> broadcast;  // readable, not ordered (port = memory name)
  std::map<std::string, ParamValue> params;
  /// Modulable parameters fed by a memory (port = the parameter's name): read like an
  /// input, so the codelet runs after the memory's writer unless `previous` is set.
  std::vector<PortBinding> param_memories;
  std::map<std::string, SourceLocation> param_where;  // each given value's place (the loader)
  std::vector<std::string> groups;
  double threshold = 0.0;
  bool enabled = true;
  RunMode run_mode = RunMode::Cycle;
  std::chrono::microseconds time_step{1000};
  SourceLocation where;

  Wiring& in(std::string port, std::string memory, bool previous = false) {
    inputs.push_back({std::move(port), std::move(memory), previous, {}});
    return *this;
  }
  Wiring& out(std::string port, std::string memory) {
    outputs.push_back({std::move(port), std::move(memory), false, {}});
    return *this;
  }
  Wiring& param(std::string name, ParamValue value) {
    params[std::move(name)] = std::move(value);
    return *this;
  }
  /// Feeds a modulable parameter from a double memory (`alpha: {memory: learning_rate}`).
  Wiring& param_from(std::string param, std::string memory, bool previous = false) {
    param_memories.push_back({std::move(param), std::move(memory), previous, {}});
    return *this;
  }
  Wiring& group(std::string name) {
    groups.push_back(std::move(name));
    return *this;
  }
};

}  // namespace mindgraph
