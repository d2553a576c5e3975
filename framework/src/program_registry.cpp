#include "mindgraph/program_registry.hpp"

#include <atomic>
#include <set>
#include <stdexcept>

#include "builtin_types.hpp"
#include "mindgraph/diagnostics.hpp"
#include "plugin_book.hpp"

namespace mindgraph {
namespace {

std::atomic<Registry*> g_current{nullptr};

void add_conflict(std::vector<std::string>& out, std::set<std::string>& seen,
                  const std::string& what, const std::string& name, bool exists,
                  const std::string& existing_note = "registered already") {
  if (exists)
    out.push_back(what + " '" + name + "' (" + existing_note + ")");
  else if (!seen.insert(name).second)
    out.push_back(what + " '" + name + "' (twice)");
}

}  // namespace

Registry::Registry() : plugins_(std::make_unique<detail::PluginBook>()) {}

Registry::~Registry() {
  // A registry that is still in use would leave the loader a dangling pointer.
  Registry* self = this;
  g_current.compare_exchange_strong(self, nullptr);
}

Registry& Registry::add_codelet_type(CodeletType type) {
  codelets_.add(std::move(type));
  return *this;
}

Registry& Registry::add_memory_type_info(TypeInfo info) {
  memory_types_.add_info(std::move(info));
  return *this;
}

Registry& Registry::add_world_type(WorldType type) {
  worlds_.add(std::move(type));
  return *this;
}

Registry& Registry::add_section(ArchitectureSection section) {
  sections_.add(std::move(section));
  return *this;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& name : codelets_.names()) out.push_back("codelet type '" + name + "'");
  for (const auto& name : memory_types_.names()) out.push_back("memory type '" + name + "'");
  for (const auto& name : worlds_.names()) out.push_back("world type '" + name + "'");
  for (const auto& s : sections_.all()) out.push_back("section '" + s.key + "'");
  std::lock_guard lock(mutex_);
  for (const auto& [index, extension] : extensions_)
    for (auto& name : extension->entry_names()) out.push_back(std::move(name));
  return out;
}

void Registry::merge(Registry& incoming, const std::string& origin, const std::string& who) {
  // Every conflict first, so that nothing of `incoming` is added when one name is taken.
  std::vector<std::string> taken;
  std::set<std::string> seen;
  for (const CodeletType* type : incoming.codelets_.all()) {
    const std::string& name = type->manifest.type_name();
    const CodeletType* existing = codelets_.find(name);
    add_conflict(taken, seen, "codelet type", name, existing != nullptr,
                 existing ? "registered by " + existing->origin : std::string{});
  }
  seen.clear();
  for (const auto& name : incoming.memory_types_.names()) {
    const TypeInfo& info = *incoming.memory_types_.find(name);
    if (memory_types_.find(name) == nullptr && memory_types_.find(info.index) != nullptr)
      taken.push_back("memory type '" + name + "' (its C++ type " +
                      memory_types_.name_of(info.index) + " is registered already)");
    else
      add_conflict(taken, seen, "memory type", name, memory_types_.find(name) != nullptr);
  }
  seen.clear();
  for (const auto& name : incoming.worlds_.names())
    add_conflict(taken, seen, "world type", name, worlds_.find(name) != nullptr);
  seen.clear();
  for (const auto& s : incoming.sections_.all())
    add_conflict(taken, seen, "section", s.key, sections_.contains(s.key));
  {
    std::scoped_lock lock(mutex_, incoming.mutex_);
    for (const auto& [index, extension] : incoming.extensions_)
      if (auto it = extensions_.find(index); it != extensions_.end())
        for (auto& text : it->second->conflicts(*extension)) taken.push_back(std::move(text));
  }
  if (!taken.empty()) {
    Diagnostic d;  // no location: a registration is code, not a file
    const std::string& registrant = who.empty() ? origin : who;
    d.message = registrant + " registers names that exist already: ";
    for (std::size_t i = 0; i < taken.size(); ++i) d.message += (i ? ", " : "") + taken[i];
    d.expected = "type names that are not registered yet (nothing of " + registrant + " was added)";
    throw InputError(std::move(d));
  }
  // Memory types first: a codelet type's manifest names them.
  for (auto& info : incoming.memory_types_.take_all()) memory_types_.insert(std::move(info));
  for (auto& type : incoming.codelets_.take_all()) {
    type->origin = origin;
    codelets_.add(std::move(*type));
  }
  for (auto& world : incoming.worlds_.take_all()) worlds_.add(std::move(world));
  for (auto& section : incoming.sections_.take_all()) sections_.add(std::move(section));
  std::scoped_lock lock(mutex_, incoming.mutex_);
  for (auto& [index, extension] : incoming.extensions_) {
    auto it = extensions_.find(index);
    if (it == extensions_.end())
      extensions_.emplace(index, std::move(extension));
    else
      it->second->merge(*extension);
  }
  incoming.extensions_.clear();
}

Registry& Registry::current() {
  Registry* r = g_current.load(std::memory_order_acquire);
  if (r == nullptr)
    throw std::logic_error(
        "no mindgraph::Registry is in use: the program makes one, calls the "
        "register_builtins(Registry&) of the libraries it links and installs it with a "
        "mindgraph::RegistryScope (mindgraph/program_registry.hpp)");
  return *r;
}

Registry* Registry::current_or_null() { return g_current.load(std::memory_order_acquire); }

RegistryScope::RegistryScope(Registry& registry)
    : previous_(g_current.exchange(&registry, std::memory_order_acq_rel)) {}

RegistryScope::~RegistryScope() { g_current.store(previous_, std::memory_order_release); }

void register_builtins(Registry& registry) {
  detail::register_builtin_memory_types(registry.memory_types());
  registry.add_world_type(detail::external_world_type());
}

}  // namespace mindgraph
