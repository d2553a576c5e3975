// A well-formed plugin: one codelet type and one memory type, registered by its
// MINDGRAPH_PLUGIN function.
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/plugin.hpp"

namespace {

struct PluginPoint {
  double x = 0.0, y = 0.0;
};

class Scale : public mindgraph::Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&Scale::in_, "in", "the value"),
                     output(&Scale::out_, "out", "the scaled value"));
  }
  static mindgraph::Manifest manifest() {
    mindgraph::Manifest m("test.plugin.scale", "out = factor * in (from a plugin)", "test");
    m.ports(ports());
    m.param_double("factor", 2.0, "the factor");
    return m;
  }
  explicit Scale(const mindgraph::CodeletConfig& c) : factor_(c.param<double>("factor")) {
    bind_ports(*this, c);
  }
  void proc() override { out_.set(factor_ * in_.get()); }

 private:
  mindgraph::Input<double> in_;
  mindgraph::Output<double> out_;
  double factor_;
};

class PointWriter : public mindgraph::Codelet {
 public:
  static constexpr auto ports() {
    return port_list(output(&PointWriter::point_, "point", "the point"));
  }
  static mindgraph::Manifest manifest() {
    mindgraph::Manifest m("test.plugin.point_writer", "Writes a point", "test");
    m.ports(ports());
    return m;
  }
  explicit PointWriter(const mindgraph::CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override { point_.set(PluginPoint{1.0, 2.0}); }

 private:
  mindgraph::Output<PluginPoint> point_;
};

}  // namespace

MINDGRAPH_PLUGIN(registry) {
  registry.add_memory_type<PluginPoint>("test_plugin_point");
  registry.add_codelet<Scale>();
  registry.add_codelet<PointWriter>();
}
