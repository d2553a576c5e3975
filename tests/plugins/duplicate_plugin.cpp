// A plugin registering a type name that already exists ("test.source", a fixture type of
// the test program): the registry throws from a static initialiser while it loads.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/registry.hpp"

namespace {
class Impostor : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.source", "Same name as the test program's test.source");
  }
  explicit Impostor(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
MINDGRAPH_REGISTER_CODELET(Impostor);
}  // namespace

MINDGRAPH_PLUGIN("test_duplicate")
