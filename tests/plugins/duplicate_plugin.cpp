// A plugin registering a type name that already exists ("test.source", a fixture type of
// the test program) next to a new one: a registration conflict, which the loader reports
// naming the plugin and the type, adding neither.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"

namespace {
class Impostor : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.source", "Same name as the test program's test.source");
  }
  explicit Impostor(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
class Newcomer : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.duplicate.newcomer", "A new name, in the same plugin");
  }
  explicit Newcomer(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
}  // namespace

MINDGRAPH_PLUGIN(registry) {
  registry.add_codelet<Newcomer>();
  registry.add_codelet<Impostor>();
}
