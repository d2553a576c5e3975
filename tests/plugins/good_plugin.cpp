// A well-formed plugin: one codelet type and one memory type, and the entry symbol.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"
#include "mindgraph/registry.hpp"

namespace {

struct PluginPoint {
  double x = 0.0, y = 0.0;
};
MINDGRAPH_REGISTER_TYPE(PluginPoint, "test_plugin_point");

class Scale : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    mindgraph::Manifest m("test.plugin.scale", "out = factor * in (from a plugin)", "test");
    m.input<double>("in", "the value");
    m.output<double>("out", "the scaled value");
    m.param_double("factor", 2.0, "the factor");
    return m;
  }
  explicit Scale(const mindgraph::CodeletConfig& c)
      : in_(c.input<double>("in")), out_(c.output<double>("out")),
        factor_(c.param<double>("factor")) {}
  void proc() override { out_.set(factor_ * in_.get()); }

 private:
  mindgraph::Input<double> in_;
  mindgraph::Output<double> out_;
  double factor_;
};
MINDGRAPH_REGISTER_CODELET(Scale);

class PointWriter : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    mindgraph::Manifest m("test.plugin.point_writer", "Writes a point", "test");
    m.output<PluginPoint>("point", "the point");
    return m;
  }
  explicit PointWriter(const mindgraph::CodeletConfig& c)
      : point_(c.output<PluginPoint>("point")) {}
  void proc() override { point_.set(PluginPoint{1.0, 2.0}); }

 private:
  mindgraph::Output<PluginPoint> point_;
};
MINDGRAPH_REGISTER_CODELET(PointWriter);

}  // namespace

MINDGRAPH_PLUGIN("test_plugin")
