// A plugin that forgot MINDGRAPH_PLUGIN: the loader must refuse it.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/registry.hpp"

namespace {
class NoEntry : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.noentry.codelet", "From a plugin without entry symbol");
  }
  explicit NoEntry(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
MINDGRAPH_REGISTER_CODELET(NoEntry);
}  // namespace
