#pragma once
// Environments that an architecture's `world:` section can declare. A world type carries a
// manifest (world_manifest.hpp: its keys, the services it offers); the framework checks the
// section against it, then the type's install() builds the world from the checked values
// (reporting what only it can see, with file, line and YAML path) and provides it to the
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
class Diagnostics;
struct WorldManifest;
struct WorldRecord;

/// What install() is given.
struct WorldSection {
  const YAML::Node& node;     // the whole `world:` mapping as written, its `type` included
  const std::string& file;    // the file it was read from, for messages
  const WorldRecord& values;  // checked against the manifest (empty without one)
  /// The check's problems: install() adds its own here (or throws InputError) and provides
  /// no world when there are any. It is called even when the check found some, so that
  /// one pass reports every problem; `values` then holds what passed.
  Diagnostics& problems;
};

struct WorldType {
  std::string name;  // the value of `world: {type: ...}`
  std::string doc;
  /// Builds the world from `section` and provides it to `mind`.
  std::function<void(Mind& mind, const WorldSection& section)> install;
  /// The resolved world as YAML (defaults filled in), for run.json.
  std::function<YAML::Node(const Mind& mind)> describe;
  /// The section's keys and the world's services; null: the framework checks nothing
  /// but `type`, and install() reads `section.node` itself.
  std::shared_ptr<const WorldManifest> manifest;
};

class WorldRegistry {
 public:
  WorldRegistry() = default;
  /// The table of the registry in use (Registry::current()).
  static WorldRegistry& current();
  void add(WorldType type);  // duplicate names throw std::logic_error
  const WorldType* find(std::string_view name) const;
  std::vector<std::string> names() const;
  /// Removes and returns every type (Registry::merge moves a plugin's types with it).
  std::vector<WorldType> take_all();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, WorldType, std::less<>> types_;
};

}  // namespace mindgraph
