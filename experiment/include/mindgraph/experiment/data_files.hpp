#pragma once
// Finds mindgraph's own data files (the reference architectures, the report script) from a
// build tree, a source checkout or an installation.
#include <string>

namespace mindgraph::experiment {

/// `relative` (e.g. "architectures/experiments/exp04.yaml") under the current directory,
/// the source tree this binary was built from, or the installed data directory; throws
/// InputError listing the places tried.
std::string find_data_file(const std::string& relative);

}  // namespace mindgraph::experiment
