#include "mindgraph/experiment/yaml_json.hpp"

namespace mindgraph::experiment {
namespace {
nlohmann::ordered_json scalar_to_json(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str") return text;  // quoted
  std::int64_t i = 0;
  double d = 0;
  bool b = false;
  if (YAML::convert<std::int64_t>::decode(node, i)) return i;
  if (YAML::convert<double>::decode(node, d)) {
    if (std::isfinite(d)) return d;
    return text;  // JSON has no inf/nan
  }
  if (YAML::convert<bool>::decode(node, b)) return b;
  if (text == "~" || text == "null") return nullptr;
  return text;
}
}  // namespace

nlohmann::ordered_json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      return scalar_to_json(node);
    case YAML::NodeType::Sequence: {
      auto out = nlohmann::ordered_json::array();
      for (const auto& item : node) out.push_back(yaml_to_json(item));
      return out;
    }
    case YAML::NodeType::Map: {
      auto out = nlohmann::ordered_json::object();
      for (const auto& kv : node) out[kv.first.as<std::string>()] = yaml_to_json(kv.second);
      return out;
    }
  }
  return nullptr;
}

}  // namespace mindgraph::experiment
