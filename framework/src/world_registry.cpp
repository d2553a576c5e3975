#include "mindgraph/world_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "builtin_types.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world.hpp"
#include "mindgraph/world_manifest.hpp"

namespace mindgraph {

/// `world: {type: external}`: the world a program provides through build_mind(arch, seed,
/// world) (Python's mg.GymWorld). It parses nothing; without a provided world the file
/// cannot be built, and says so at its world.type.
WorldType detail::external_world_type() {
  auto manifest = std::make_shared<WorldManifest>();
  manifest->name = "external";
  manifest->doc =
      "A world provided by the program rather than declared by the file (Python's "
      "mg.GymWorld, docs/python.md \"Worlds from Python\"). It has no keys: the program sets "
      "it up.";
  manifest->services.push_back(
      {typeid(World), "world (the World interface)", "mindgraph::World", "the provided world"});
  return WorldType{
      "external",
      "A world provided by the program (Python's mg.GymWorld, docs/python.md \"Worlds from "
      "Python\")",
      [](Mind& mind, const WorldSection& section) {
        // Unknown keys are the manifest check's; a missing world is this type's to report.
        if (mind.find_service<World>() == nullptr) {
          const YAML::Node type = section.node["type"];
          const YAML::Mark m = type ? type.Mark() : section.node.Mark();
          section.problems.error({section.file, m.line + 1, m.column + 1, "world.type"},
                                 "world type 'external': no world was provided by the program",
                                 "a program that provides one (Python: mg.Experiment(arch, "
                                 "world=mg.GymWorld(env, ...))), or a world type of the tree or "
                                 "a plugin");
        }
      },
      [](const Mind&) { return YAML::Node(); }, std::move(manifest)};
}

WorldRegistry& WorldRegistry::current() { return Registry::current().worlds(); }

void WorldRegistry::add(WorldType type) {
  std::lock_guard lock(mutex_);
  const std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("world type '" + name + "' is registered twice");
}

std::vector<WorldType> WorldRegistry::take_all() {
  std::lock_guard lock(mutex_);
  std::vector<WorldType> out;
  for (auto& [name, type] : types_) out.push_back(std::move(type));
  types_.clear();
  return out;
}

const WorldType* WorldRegistry::find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> WorldRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, type] : types_) out.push_back(name);
  return out;
}

}  // namespace mindgraph
