#pragma once
// YAML -> JSON, for run.json (the resolved architecture and world). Scalars become numbers
// or booleans when YAML would read them so, else strings.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace mindgraph::experiment {

nlohmann::ordered_json yaml_to_json(const YAML::Node& node);

}  // namespace mindgraph::experiment
