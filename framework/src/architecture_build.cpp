// Building a Mind from a checked plan, and the loader's public entry points.
#include <set>

#include "architecture_internal.hpp"
#include "mindgraph/architecture_sections.hpp"
#include "mindgraph/provided_world.hpp"
#include "mindgraph/world.hpp"
#include "mindgraph/world_manifest.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph {
namespace detail {
namespace {

/// A world type reports at its section's marks, with the file it was given. When the
/// section was merged from several files (or set with --set), the location table knows
/// better: use it when the diagnostic names a YAML path the table has.
void relocate(Diagnostic& d, const Architecture& arch) {
  if (d.where.yaml_path.empty() || !arch.state) return;
  const auto l = arch.state->locations.find(d.where.yaml_path);
  if (!l) return;
  const bool same_file = d.where.file == l->primary.file;
  const bool same_line =
      d.where.line > 0 && (d.where.line == l->key.line || d.where.line == l->value.line);
  if (same_file && same_line) return;
  const std::string path = d.where.yaml_path;
  d.where = l->primary;
  d.where.yaml_path = path;
}

void add_all(Diagnostics& problems, const InputError& e, const Architecture* arch = nullptr) {
  for (Diagnostic d : e.diagnostics()) {
    if (arch) relocate(d, *arch);
    problems.add(std::move(d));
  }
}

}  // namespace

std::unique_ptr<Mind> build_from_plan(const Plan& plan, const Architecture& arch,
                                      std::uint64_t seed, Diagnostics& problems,
                                      std::shared_ptr<World> world) {
  auto mind = std::make_unique<Mind>(seed);

  bool world_failed = false;
  // A world the program provides comes first: the `external` world type's install and the
  // codelets find it as the service, as they find a world a world type installs.
  if (world) {
    mind->provide<World>(std::move(world));
    if (plan.has_world && plan.world_type != nullptr && plan.world_type->name != "external") {
      problems.error(arch.locate("world.type"),
                     "a world was provided by the program (mg.GymWorld), and the file's world "
                     "is of type '" +
                         plan.world_type->name + "'",
                     "no world: section, or world: {type: external}");
      return mind;
    }
  }
  if (plan.has_world && plan.world_type != nullptr) {
    const std::size_t before = problems.size();
    const SourceLocation where = arch.locate("world");
    const std::string file =
        where.file.empty() || where.file == overrides_label(arch) ? arch.file : where.file;
    const std::string who = "world (type " + plan.world_type->name + "): ";
    // The manifest's check first (every problem of the section), then the type's own
    // install() on the checked values, which adds what only it can see: one pass, one
    // list, in file order.
    Diagnostics found;
    try {
      const WorldType& type = *plan.world_type;
      const WorldRecord values = type.manifest
                                     ? check_world_section(*type.manifest, plan.world, file, found)
                                     : WorldRecord{};
      if (type.install) type.install(*mind, WorldSection{plan.world, file, values, found});
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics()) found.add(d);
    } catch (const YAML::Exception& e) {
      problems.error(where, who + e.what());
    } catch (const std::exception& e) {
      problems.error(where, who + e.what());
    }
    try {
      throw_in_file_order(found);
    } catch (const InputError& e) {
      add_all(problems, e, &arch);
    }
    for (Diagnostic d : found.warnings()) {
      relocate(d, arch);
      problems.add_warning(std::move(d));
    }
    world_failed = problems.size() != before;
  }

  std::set<std::string> broken;
  for (const MemoryPlan& m : plan.memories) {
    if (!m.ok || m.type == nullptr) {
      broken.insert(m.name);
      continue;
    }
    try {
      Memory& memory = m.container
                           ? static_cast<Memory&>(mind->create_container(m.name, *m.type, m.policy))
                           : mind->create_memory(m.name, *m.type);
      if (m.declares_initial && m.initial.IsDefined() && !m.initial.IsNull() && m.type->from_yaml)
        m.type->from_yaml(memory, m.initial);
      for (const auto& g : m.groups) mind->add_to_group(g, memory);
    } catch (const InputError& e) {
      add_all(problems, e);
    } catch (const YAML::Exception& e) {
      problems.error(arch.locate(m.path), "memory '" + m.name + "': " + e.what());
    } catch (const std::exception& e) {
      problems.error(arch.locate(m.path), "memory '" + m.name + "': " + e.what());
    }
  }

  const auto uses_broken = [&](const CodeletPlan& c) {
    for (const auto* list :
         {&c.wiring.inputs, &c.wiring.outputs, &c.wiring.broadcast, &c.wiring.param_memories})
      for (const auto& b : *list)
        if (broken.count(b.memory)) return true;
    return false;
  };
  // Without its world, every codelet that uses it would fail too: report the world's
  // problems alone (the codelets' wiring is checked once the world is fixed).
  if (world_failed) return mind;
  for (const CodeletPlan& c : plan.codelets) {
    if (!c.buildable || c.type == nullptr || uses_broken(c)) continue;
    try {
      mind->add_codelet(c.name, *c.type, c.wiring);
    } catch (const InputError& e) {
      add_all(problems, e);
    } catch (const std::exception& e) {
      problems.error(c.wiring.where,
                     "codelet '" + c.name + "' (type " + c.type_name + "): " + e.what());
    }
  }

  try {
    mind->prepare();
  } catch (const InputError& e) {
    add_all(problems, e);
  }
  return mind;
}

}  // namespace detail

Architecture load_architecture(const std::string& file, const std::vector<std::string>& overrides,
                               const LoadOptions& options) {
  HintBudget hints;  // bounded did-you-mean work per pass, however many names are wrong
  Diagnostics problems;
  auto arch = detail::read_architecture(file, overrides, options.overrides_label, problems);
  if (!arch) throw InputError(detail::ordered(problems.items(), {file}, options.overrides_label));
  // Consent first: nothing is loaded when one plugin is not allowed.
  if (!detail::resolve_listed_plugins(*arch, options.plugins, problems))
    throw InputError(detail::ordered(problems.items(), arch->files, options.overrides_label));
  const bool plugins_ok = detail::load_listed_plugins(*arch, problems);
  detail::make_plan(*arch, problems, !plugins_ok);
  check_architecture_sections(*arch, nullptr, problems);
  if (!problems.empty())
    throw InputError(detail::ordered(problems.items(), arch->files, options.overrides_label));
  return std::move(*arch);
}

std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed) {
  return build_mind(arch, seed, nullptr);
}

std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed,
                                 std::shared_ptr<World> world) {
  std::vector<Diagnostic> dropped;
  return build_mind(arch, seed, std::move(world), dropped);
}

std::unique_ptr<Mind> build_mind(const Architecture& arch, std::uint64_t seed,
                                 std::shared_ptr<World> world, std::vector<Diagnostic>& warnings) {
  HintBudget hints;
  Diagnostics problems;
  const bool plugins_ok = detail::load_listed_plugins(arch, problems);
  const detail::Plan plan = detail::make_plan(arch, problems, !plugins_ok);
  if (!problems.empty())
    throw InputError(detail::ordered(problems.items(), arch.files, detail::overrides_label(arch)));
  auto mind = detail::build_from_plan(plan, arch, seed, problems, std::move(world));
  if (problems.empty()) check_architecture_sections(arch, mind.get(), problems);
  if (!problems.empty())
    throw InputError(detail::ordered(problems.items(), arch.files, detail::overrides_label(arch)));
  for (Diagnostic& d :
       detail::ordered(problems.warnings(), arch.files, detail::overrides_label(arch)))
    warnings.push_back(std::move(d));
  return mind;
}

std::vector<Diagnostic> validate_architecture(const std::string& file,
                                              const std::vector<std::string>& overrides,
                                              const LoadOptions& options,
                                              std::vector<Diagnostic>* warnings) {
  HintBudget hints;  // bounded did-you-mean work per pass, however many names are wrong
  Diagnostics problems;
  auto arch = detail::read_architecture(file, overrides, options.overrides_label, problems);
  if (!arch) return detail::ordered(problems.items(), {file}, options.overrides_label);
  if (!detail::resolve_listed_plugins(*arch, options.plugins, problems))
    return detail::ordered(problems.items(), arch->files, options.overrides_label);
  const bool plugins_ok = detail::load_listed_plugins(*arch, problems);
  const detail::Plan plan = detail::make_plan(*arch, problems, !plugins_ok);
  const auto mind = detail::build_from_plan(plan, *arch, 42, problems);
  // The sections of the layers above (run:, record:) see the mind as far as it was built:
  // a memory that failed is missing from it (and reported already), not a second error.
  check_architecture_sections(*arch, mind.get(), problems);
  if (warnings != nullptr)
    for (Diagnostic& d : detail::ordered(problems.warnings(), arch->files, options.overrides_label))
      warnings->push_back(std::move(d));
  return detail::ordered(problems.items(), arch->files, options.overrides_label);
}

}  // namespace mindgraph
