// A two-codelet mind built against an installed mindgraph (find_package(mindgraph)):
// a thermometer writes a temperature, a thermostat reads it and switches a heater.
// The room warms while the heater is on and cools while it is off: a feedback loop,
// so the thermometer reads the heater as a previous-cycle read.
#include <cstdio>

#include "mindgraph/mind.hpp"
#include "mindgraph/program_registry.hpp"

using namespace mindgraph;

class Thermometer final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("example.thermometer", "the room's temperature")
        .input<bool>("heater", "heater state (previous cycle)")
        .output<double>("temperature", "degrees")
        .param_double("start", 15.0, "temperature at the start");
  }
  explicit Thermometer(const CodeletConfig& c)
      : heater_(c.input<bool>("heater")),
        temperature_(c.output<double>("temperature")),
        t_(c.param<double>("start")) {}
  void proc() override {
    t_ += *heater_ ? 1.5 : -0.5;
    temperature_.set(t_);
  }

 private:
  Input<bool> heater_;
  Output<double> temperature_;
  double t_;
};

class Thermostat final : public Codelet {
 public:
  static Manifest manifest() {
    return Manifest("example.thermostat", "switches the heater below the set point")
        .input<double>("temperature", "degrees")
        .output<bool>("heater", "on below the set point")
        .param_double("set_point", 20.0, "target temperature");
  }
  explicit Thermostat(const CodeletConfig& c)
      : temperature_(c.input<double>("temperature")),
        heater_(c.output<bool>("heater")),
        set_point_(c.param<double>("set_point")) {}
  void proc() override { heater_.set(*temperature_ < set_point_); }

 private:
  Input<double> temperature_;
  Output<bool> heater_;
  double set_point_;
};

int main() {
  // The program's registry: the framework's memory types (double, bool, ...).
  Registry registry;
  register_builtins(registry);
  RegistryScope in_use(registry);
  Mind mind(42);
  mind.create_memory<double>("temperature");
  mind.create_memory<bool>("heater", false);
  mind.add<Thermometer>(
      "thermometer",
      Wiring{}.in("heater", "heater", /*previous=*/true).out("temperature", "temperature"));
  mind.add<Thermostat>("thermostat",
                       Wiring{}.in("temperature", "temperature").out("heater", "heater"));
  int heating = 0;
  mind.observers().on_cycle_end(
      [&](const Mind& m, std::uint64_t) { heating += m.memory("heater").get<bool>() ? 1 : 0; });
  mind.run(20);
  std::printf(
      "mindgraph %s consumer: after %llu cycles the room is at %.1f degrees; "
      "the heater was on in %d cycles\n",
      MINDGRAPH_VERSION, static_cast<unsigned long long>(mind.context().cycle),
      mind.memory("temperature").get<double>(), heating);
  return mind.memory("temperature").get<double>() > 18.0 ? 0 : 1;
}
