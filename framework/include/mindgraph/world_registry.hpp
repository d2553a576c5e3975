#pragma once
// Environments that an architecture's `world:` section can declare. A world type parses
// its section (reporting errors with file, line and YAML path) and provides itself to the
// Mind as a service, where its sensing and motor codelets find it.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace mindgraph {

class Mind;

struct WorldType {
  std::string name;  // the value of `world: {type: ...}`
  std::string doc;
  /// Parses `section` (the whole `world:` mapping, its `type` key included) from `file`,
  /// throwing InputError with every problem, and provides the world to `mind`.
  std::function<void(Mind& mind, const YAML::Node& section, const std::string& file)> install;
  /// The resolved world as YAML (defaults filled in), for run.json.
  std::function<YAML::Node(const Mind& mind)> describe;
};

class WorldRegistry {
 public:
  static WorldRegistry& global();
  void add(WorldType type);  // duplicate names throw std::logic_error
  const WorldType* find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  WorldRegistry() = default;
  mutable std::mutex mutex_;
  std::map<std::string, WorldType, std::less<>> types_;
};

}  // namespace mindgraph
