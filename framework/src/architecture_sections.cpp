#include "mindgraph/architecture_sections.hpp"

#include <mutex>
#include <stdexcept>

namespace mindgraph {
namespace {
// Sections register from the static initialisers of the libraries above (once each); a
// mutex because a plugin could register one while another thread validates.
std::mutex& sections_mutex() {
  static std::mutex m;
  return m;
}
std::vector<ArchitectureSection>& sections() {
  static std::vector<ArchitectureSection> s;
  return s;
}
}  // namespace

void register_architecture_section(ArchitectureSection section) {
  std::lock_guard lock(sections_mutex());
  for (const auto& s : sections())
    if (s.key == section.key)
      throw std::logic_error("architecture section '" + section.key + "' registered twice");
  sections().push_back(std::move(section));
}

std::vector<ArchitectureSection> architecture_sections() {
  std::lock_guard lock(sections_mutex());
  return sections();
}

bool is_architecture_section(const std::string& key) {
  std::lock_guard lock(sections_mutex());
  for (const auto& s : sections())
    if (s.key == key) return true;
  return false;
}

void check_architecture_sections(const Architecture& arch, const Mind* mind,
                                 Diagnostics& problems) {
  for (const auto& s : architecture_sections())
    if (s.check) s.check(arch, mind, problems);
}

}  // namespace mindgraph
