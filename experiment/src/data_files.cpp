#include "mindgraph/experiment/data_files.hpp"

#include <filesystem>
#include <vector>

#include "mindgraph/diagnostics.hpp"

#ifndef MINDGRAPH_SOURCE_DIR
#define MINDGRAPH_SOURCE_DIR "."
#endif
#ifndef MINDGRAPH_INSTALL_DATADIR
#define MINDGRAPH_INSTALL_DATADIR "/usr/local/share/mindgraph"
#endif

namespace mindgraph::experiment {

std::string find_data_file(const std::string& relative) {
  const std::vector<std::filesystem::path> roots = {std::filesystem::current_path(),
                                                    MINDGRAPH_SOURCE_DIR,
                                                    MINDGRAPH_INSTALL_DATADIR};
  std::string tried;
  for (const auto& root : roots) {
    const auto candidate = root / relative;
    if (std::filesystem::exists(candidate)) return candidate.string();
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  // Filled member by member: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on a
  // braced Diagnostic with an empty location thrown from here.
  Diagnostic d;
  d.message = "cannot find '" + relative + "'";
  d.expected = "one of: " + tried;
  throw InputError(std::move(d));
}

}  // namespace mindgraph::experiment
