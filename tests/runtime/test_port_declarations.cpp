// Ports declared once (port_decl.hpp): one declaration per port feeds the manifest (the same
// PortSpecs, in the same order, as the Manifest::input / output calls it replaces) and binds
// the member from the CodeletConfig, with the errors CodeletConfig::input / output give.
#include <array>
#include <catch2/catch.hpp>
#include <string>

#include "mindgraph/mind.hpp"
#include "mindgraph/port_decl.hpp"

using namespace mindgraph;
using Catch::Matchers::Contains;

namespace {

/// One port of every kind: typed input and output, optional ones, "any" ports (raw
/// memories) both ways, and an array of inputs of which any but the first may be unbound.
class PdDeclared final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&PdDeclared::level_, "level", "the level"),
                     input(&PdDeclared::count_, "count", "a count", optional),
                     input(&PdDeclared::drives_, 0, "drive", "the first drive"),
                     input(&PdDeclared::drives_, 1, "drive2", "a second drive", optional),
                     input(&PdDeclared::drives_, 2, "drive3", "a third drive", optional),
                     input(&PdDeclared::seen_, "seen", "any memory", optional),
                     output(&PdDeclared::out_, "out", "level + the drives"),
                     output(&PdDeclared::features_, "features", "a vector", optional),
                     output(&PdDeclared::raw_, "raw", "any memory, written", optional));
  }
  static Manifest manifest() {
    return Manifest("test.declared_ports", "ports declared once")
        .ports(ports())
        .param_double("gain", 1.0, "a parameter after the ports");
  }
  /// The manifest the declarations replace, written the old way.
  static Manifest manifest_by_hand() {
    return Manifest("test.declared_ports", "ports declared once")
        .input<double>("level", "the level")
        .input<std::int64_t>("count", "a count", false)
        .input<double>("drive", "the first drive")
        .input<double>("drive2", "a second drive", false)
        .input<double>("drive3", "a third drive", false)
        .input<AnyType>("seen", "any memory", false)
        .output<double>("out", "level + the drives")
        .output<Vector>("features", "a vector", false)
        .output<AnyType>("raw", "any memory, written", false)
        .param_double("gain", 1.0, "a parameter after the ports");
  }

  explicit PdDeclared(const CodeletConfig& c) : gain_(c.param<double>("gain")) {
    bind_ports(*this, c);
    // The rest of the constructor sees the bound ports.
    level_at_construction = level_.bound() ? *level_ : -1.0;
    drive_count = compact_bound(drives_);
  }
  void proc() override {
    double v = *level_;
    for (int i = 0; i < drive_count; ++i) v += *drives_[static_cast<std::size_t>(i)];
    out_.set(gain_ * v);
  }

  Input<double> level_;
  Input<std::int64_t> count_;
  std::array<Input<double>, 3> drives_{};
  const Memory* seen_ = nullptr;
  Output<double> out_;
  Output<Vector> features_;
  Memory* raw_ = nullptr;
  double gain_;
  double level_at_construction = 0.0;
  int drive_count = 0;
};

/// A codelet whose constructor takes one port the old way, for the errors to compare with.
class PdByName final : public Codelet {
 public:
  static Manifest manifest() { return PdDeclared::manifest(); }
  explicit PdByName(const CodeletConfig& c) { (void)c.input<double>("level"); }
  void proc() override {}
};

/// What a constructor throws, as text (empty: nothing).
template <class C>
std::string pd_construction_error(const CodeletConfig& config) {
  try {
    C codelet(config);
  } catch (const TypeMismatch& e) {
    return std::string("TypeMismatch: ") + e.what();
  } catch (const std::logic_error& e) {
    return std::string("logic_error: ") + e.what();
  }
  return {};
}

/// Executes 3 values of its declared input (declare_value_count with the port).
class PdMotor final : public Codelet {
 public:
  static constexpr auto ports() {
    return port_list(input(&PdMotor::action_, "action", "the action"));
  }
  static Manifest manifest() { return Manifest("test.motor3", "executes 3").ports(ports()); }
  explicit PdMotor(const CodeletConfig& c) {
    bind_ports(*this, c);
    c.declare_value_count(action_, 3, CodeletConfig::ValueRole::Executes, "executes 3");
  }
  void proc() override {}

 private:
  Input<std::int64_t> action_;
};
/// Chooses among 5 values of the same memory, the port named.
class PdChooser final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("test.chooser5", "chooses 5").input<std::int64_t>("action", "the action");
  }
  explicit PdChooser(const CodeletConfig& c) {
    c.declare_value_count("action", 5, CodeletConfig::ValueRole::Chooses, "chooses 5");
  }
  void proc() override {}
};
}  // namespace

TEST_CASE("the manifest's ports are the declarations, in order", "[ports]") {
  const Manifest declared = PdDeclared::manifest();
  const Manifest by_hand = PdDeclared::manifest_by_hand();
  REQUIRE(declared.ports().size() == 9);
  REQUIRE(declared.ports().size() == by_hand.ports().size());
  for (std::size_t i = 0; i < by_hand.ports().size(); ++i) {
    const PortSpec& a = declared.ports()[i];
    const PortSpec& b = by_hand.ports()[i];
    INFO("port " << i << ": " << b.name);
    CHECK(a.name == b.name);
    CHECK(a.direction == b.direction);
    CHECK(a.type == b.type);
    CHECK(a.required == b.required);
    CHECK(a.doc == b.doc);
  }
  CHECK(declared.port_names(PortDirection::Input) ==
        std::vector<std::string>{"level", "count", "drive", "drive2", "drive3", "seen"});
  CHECK(declared.port_names(PortDirection::Output) ==
        std::vector<std::string>{"out", "features", "raw"});
  CHECK(declared.port("count")->type_name() == "int");
  CHECK(declared.port("features")->type_name() == "vector");
  CHECK(declared.port("seen")->type == std::type_index(typeid(AnyType)));
  CHECK(declared.port("raw")->type == std::type_index(typeid(AnyType)));
  CHECK(declared.port("level")->required);
  CHECK_FALSE(declared.port("drive2")->required);
  CHECK(declared.param("gain") != nullptr);
}

TEST_CASE("bind_ports binds every declared member from the config", "[ports]") {
  Mind mind;
  auto& level = mind.create_memory<double>("level", 2.0);
  auto& count = mind.create_memory<std::int64_t>("count", 7);
  mind.create_memory<double>("d1", 10.0);
  mind.create_memory<double>("d3", 100.0);
  auto& seen = mind.create_memory<std::string>("label", std::string("x"));
  auto& out = mind.create_memory<double>("out");
  auto& features = mind.create_memory<Vector>("features");
  auto& raw = mind.create_memory<bool>("flag");
  // drive2 is left out, drive3 is bound: compact_bound puts drive3 second.
  auto& c = mind.add<PdDeclared>("declared", Wiring{}
                                                 .in("level", "level")
                                                 .in("count", "count")
                                                 .in("drive", "d1")
                                                 .in("drive3", "d3")
                                                 .in("seen", "label")
                                                 .out("out", "out")
                                                 .out("features", "features")
                                                 .out("raw", "flag"));
  CHECK(c.level_at_construction == 2.0);
  CHECK(&c.level_.memory() == &level);
  CHECK(&c.count_.memory() == &count);
  CHECK(*c.count_ == 7);
  CHECK(c.seen_ == &seen);
  CHECK(&c.out_.memory() == &out);
  CHECK(&c.features_.memory() == &features);
  CHECK(c.raw_ == &raw);
  REQUIRE(c.drive_count == 2);
  CHECK(c.drives_[0].memory().name() == "d1");
  CHECK(c.drives_[1].memory().name() == "d3");
  CHECK_FALSE(c.drives_[2].bound());
  mind.step();
  CHECK(out.get<double>() == 112.0);
}

TEST_CASE("an optional port left unbound stays unbound", "[ports]") {
  Mind mind;
  mind.create_memory<double>("level", 1.0);
  mind.create_memory<double>("d1", 0.5);
  mind.create_memory<double>("out");
  auto& c = mind.add<PdDeclared>("declared",
                                 Wiring{}.in("level", "level").in("drive", "d1").out("out", "out"));
  CHECK(c.level_.bound());
  CHECK_FALSE(c.count_.bound());
  CHECK_FALSE(c.features_.bound());
  CHECK(c.seen_ == nullptr);
  CHECK(c.raw_ == nullptr);
  CHECK(c.drive_count == 1);
  CHECK_FALSE(c.drives_[1].bound());
  CHECK_FALSE(c.drives_[2].bound());
  mind.step();
  CHECK(mind.memory("out").get<double>() == 1.5);
}

TEST_CASE("binding a memory of another type gives CodeletConfig's TypeMismatch", "[ports]") {
  // The Mind refuses such a wiring before the constructor runs; a config filled by hand
  // reaches the binding, which checks as CodeletConfig::input does.
  Mind mind;
  auto& count = mind.create_memory<std::int64_t>("count", 1);
  const Manifest manifest = PdDeclared::manifest();
  CodeletConfig config(mind, "declared", manifest);
  config.params_["gain"] = 1.0;
  config.ports_["level"] = CodeletConfig::Bound{&count, false};
  const std::string error = pd_construction_error<PdDeclared>(config);
  CHECK(error ==
        "TypeMismatch: codelet 'declared': port 'level' reads as double but memory 'count' "
        "holds int");
  CHECK(error == pd_construction_error<PdByName>(config));
}

TEST_CASE("a required port left unbound gives CodeletConfig's error", "[ports]") {
  Mind mind;
  const Manifest manifest = PdDeclared::manifest();
  CodeletConfig config(mind, "declared", manifest);
  config.params_["gain"] = 1.0;
  const std::string error = pd_construction_error<PdDeclared>(config);
  CHECK(error == "logic_error: codelet 'declared': required port 'level' is not bound");
  CHECK(error == pd_construction_error<PdByName>(config));
  // Through the Mind it is a load error naming the port, as before.
  mind.create_memory<double>("out");
  CHECK_THROWS_WITH(mind.add<PdDeclared>("declared", Wiring{}.out("out", "out")),
                    Contains("required input port 'level' is not connected"));
}

TEST_CASE("declare_value_count takes a declared port", "[ports]") {
  // A motor executing 3 values and a chooser of 5 on the same memory: refused, as with the
  // port's name.
  Mind mind;
  mind.create_memory<std::int64_t>("action");
  mind.add<PdMotor>("motor", Wiring{}.in("action", "action"));
  CHECK_THROWS_WITH(mind.add<PdChooser>("chooser", Wiring{}.in("action", "action")),
                    Contains("chooses 5, but codelet 'motor' (type test.motor3), which uses "
                             "memory 'action' too, executes 3"));
}
