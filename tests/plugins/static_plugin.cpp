// A plugin with the entry point that still registers a type from a static initialiser
// (into the registry in use while its library opens): refused, naming the type, and
// nothing of it registered.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"

namespace {
class Static : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.static.codelet", "Registered at load time");
  }
  explicit Static(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
const bool static_registration = [] {
  mindgraph::Registry::current().add_codelet<Static>();
  return true;
}();

class Proper : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    return mindgraph::Manifest("test.static.proper", "Registered by the entry point");
  }
  explicit Proper(const mindgraph::CodeletConfig&) {}
  void proc() override {}
};
}  // namespace

MINDGRAPH_PLUGIN(registry) { registry.add_codelet<Proper>(); }
