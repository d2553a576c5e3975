// A plugin whose registration function throws: an error naming the plugin and the
// exception's text, and nothing of it registered.
#include <stdexcept>

#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"

namespace {
class Early : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.throwing.early", "Registered before the throw");
  }
  explicit Early(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
}  // namespace

MINDGRAPH_PLUGIN(registry) {
  registry.add_codelet<Early>();
  throw std::runtime_error("the plugin's configuration file is missing");
}
