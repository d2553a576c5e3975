#include "mindgraph/architecture_sections.hpp"

#include <stdexcept>
#include <utility>

#include "mindgraph/program_registry.hpp"

namespace mindgraph {

void SectionRegistry::add(ArchitectureSection section) {
  std::lock_guard lock(mutex_);
  for (const auto& s : sections_)
    if (s.key == section.key)
      throw std::logic_error("architecture section '" + section.key + "' registered twice");
  sections_.push_back(std::move(section));
}

std::vector<ArchitectureSection> SectionRegistry::all() const {
  std::lock_guard lock(mutex_);
  return sections_;
}

bool SectionRegistry::contains(const std::string& key) const {
  std::lock_guard lock(mutex_);
  for (const auto& s : sections_)
    if (s.key == key) return true;
  return false;
}

std::vector<ArchitectureSection> SectionRegistry::take_all() {
  std::lock_guard lock(mutex_);
  return std::exchange(sections_, {});
}

std::vector<ArchitectureSection> architecture_sections() {
  return Registry::current().sections().all();
}

bool is_architecture_section(const std::string& key) {
  return Registry::current().sections().contains(key);
}

void check_architecture_sections(const Architecture& arch, const Mind* mind,
                                 Diagnostics& problems) {
  for (const auto& s : architecture_sections())
    if (s.check) s.check(arch, mind, problems);
}

}  // namespace mindgraph
