// Codelet types and a world type for the loader tests, all named "test.*" / "test_world",
// and register_test_types(), which registers them. Compiled twice: into mindgraph_tests
// (tests/catch_main.cpp registers them in the test program's registry) and into the plugin
// mindgraph_test_types (types_plugin.cpp: its MINDGRAPH_PLUGIN function), which the tests
// pass to the built `mindgraph validate --plugin ...` so that the CLI sees the same types
// as the tests. Everything has internal linkage: when the test program loads that plugin
// (to check the duplicate-type error), no symbol of one copy can interpose the other's.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"
#include "mindgraph/world_manifest.hpp"
#include "mindgraph/world_registry.hpp"

namespace mindgraph::test_types {
namespace {

/// The service "test_world" provides.
struct TestWorld {
  std::int64_t size = 10;
  std::string label;
};

/// Its keys, checked by the framework before install_test_world reads them.
std::shared_ptr<const WorldManifest> test_world_manifest() {
  auto m = std::make_shared<WorldManifest>();
  m->name = "test_world";
  m->doc = "A world for the loader tests.";
  m->keys = {WorldKey::integer("size", "the world's size").at_least(1).def(std::int64_t{10}),
             WorldKey::string("label", "free text").def(std::string())};
  m->services = {WorldService{typeid(TestWorld), "test world", "TestWorld", "the world"}};
  return m;
}

void install_test_world(Mind& mind, const WorldSection& section) {
  if (!section.problems.empty()) return;
  auto world = std::make_shared<TestWorld>();
  world->size = *section.values.integer("size");
  world->label = *section.values.text("label");
  mind.provide(world);
}

class Source : public Codelet {
 public:
  static constexpr auto ports() { return port_list(output(&Source::out_, "out", "the constant")); }
  static Manifest manifest() {
    Manifest m("test.source", "Writes a constant every cycle", "test");
    m.ports(ports());
    m.param_double("value", 1.0, "the constant");
    return m;
  }
  explicit Source(const CodeletConfig& c) : value_(c.param<double>("value")) {
    bind_ports(*this, c);
  }
  void proc() override { out_.set(value_); }

 private:
  Output<double> out_;
  double value_;
};

class Sink : public Codelet {
 public:
  static constexpr auto ports() { return port_list(input(&Sink::in_, "in", "the value")); }
  static Manifest manifest() {
    Manifest m("test.sink", "Reads a double and remembers the last value", "test");
    m.ports(ports());
    return m;
  }
  explicit Sink(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override { last = in_.get(); }
  double last = 0.0;

 private:
  Input<double> in_;
};

class Add : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&Add::a_, "a", "first term"), input(&Add::b_, "b", "second term"),
                     output(&Add::sum_, "sum", "the result"));
  }
  static Manifest manifest() {
    Manifest m("test.add", "sum = alpha * a + b (+ count * weights[0] when given)", "test");
    m.ports(ports());
    m.param_double("alpha", 0.5, "weight of a", 0.0, 1.0).modulable();
    m.param_int("count", 1, "a count", 0, 100);
    m.param_choice("mode", "signed", {"signed", "absolute"}, "sign handling");
    m.param_doubles("weights", std::vector<double>{}, "extra weights", -10.0, 10.0);
    m.param_bool("flag", false, "a flag");
    m.param_strings("names", std::vector<std::string>{}, "some names");
    m.param_ints("sizes", std::vector<std::int64_t>{}, "some sizes");
    m.param_string("label", std::string("x"), "free text");
    return m;
  }
  explicit Add(const CodeletConfig& c) : alpha_(c.param_source("alpha")) { bind_ports(*this, c); }
  void proc() override { sum_.set(alpha_.get() * a_.get() + b_.get()); }

 private:
  Input<double> a_, b_;
  Output<double> sum_;
  ParamSource alpha_;
};

class NeedsRate : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(output(&NeedsRate::out_, "out", "rate, every cycle"));
  }
  static Manifest manifest() {
    Manifest m("test.needs_rate", "Has a required parameter", "test");
    m.ports(ports());
    m.param_double("rate", std::nullopt, "required rate", 0.0, 10.0);
    return m;
  }
  explicit NeedsRate(const CodeletConfig& c) : rate_(c.param<double>("rate")) {
    bind_ports(*this, c);
  }
  void proc() override { out_.set(rate_); }

 private:
  Output<double> out_;
  double rate_;
};

class VectorSink : public Codelet {
 public:
  static constexpr auto ports() { return port_list(input(&VectorSink::in_, "in", "the vector")); }
  static Manifest manifest() {
    Manifest m("test.vector_sink", "Reads a vector", "test");
    m.ports(ports());
    return m;
  }
  explicit VectorSink(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override { size = in_.get().size(); }
  Eigen::Index size = 0;

 private:
  Input<Vector> in_;
};

class Logger : public Codelet {
 public:
  // Ports of type any: the members are the raw memories (nullptr when unbound).
  static constexpr auto ports() {
    return port_list(input(&Logger::any_, "any", "any memory", optional),
                     input(&Logger::extra_, "extra", "another memory", optional));
  }
  static Manifest manifest() {
    Manifest m("test.logger", "Reads anything (optional ports)", "test");
    m.ports(ports());
    return m;
  }
  explicit Logger(const CodeletConfig& c) { bind_ports(*this, c); }
  void proc() override {}

 private:
  const Memory* any_ = nullptr;
  const Memory* extra_ = nullptr;
};

class WorldProbe : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(output(&WorldProbe::size_, "size", "the world's size"));
  }
  static Manifest manifest() {
    Manifest m("test.world_probe", "Writes the test world's size (needs test_world)", "test");
    m.needs<TestWorld>("test world");
    m.ports(ports());
    return m;
  }
  explicit WorldProbe(const CodeletConfig& c) : world_(&c.service<TestWorld>()) {
    bind_ports(*this, c);
  }
  void proc() override { size_.set(world_->size); }

 private:
  Output<std::int64_t> size_;
  const TestWorld* world_;
};

void register_test_types(Registry& r) {
  r.add_world_type(WorldType{"test_world", "A world for the loader tests", install_test_world,
                             [](const Mind& mind) {
                               YAML::Node n;
                               if (const TestWorld* w = mind.find_service<TestWorld>()) {
                                 n["size"] = w->size;
                                 n["label"] = w->label;
                               }
                               return n;
                             },
                             test_world_manifest()});
  r.add_codelet<Source>();
  r.add_codelet<Sink>();
  r.add_codelet<Add>();
  r.add_codelet<NeedsRate>();
  r.add_codelet<VectorSink>();
  r.add_codelet<Logger>();
  r.add_codelet<WorldProbe>();
  experiment::ProtocolRegistry::in(r).add(test_protocol_type());
  // A top-level section a plugin owns: `test_notes:` must be a mapping.
  r.add_section({"test_notes", "The loader tests' own section (a mapping)",
                 [](const Architecture& arch, const Mind*, Diagnostics& problems) {
                   const YAML::Node notes = arch.document["test_notes"];
                   if (notes && !notes.IsMap())
                     problems.error(arch.locate("test_notes"), "test_notes is not a mapping",
                                    "test_notes: {key: value, ...}");
                 }});
}

}  // namespace
}  // namespace mindgraph::test_types
