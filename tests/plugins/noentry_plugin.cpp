// A library without MINDGRAPH_PLUGIN (a codelet class and nothing that registers it): the
// loader must refuse it, and its type must not reach the registry.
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
}  // namespace
