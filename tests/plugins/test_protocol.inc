// A protocol for the loader tests' architectures (test_world, test.* codelets): the
// episodic keys of grid_episodic and one optional role, so that fixtures can have a `run:`
// section that the experiment library checks. Not runnable: its factory throws.
#include <stdexcept>

#include "mindgraph/experiment/protocol.hpp"

namespace mindgraph::test_types {

inline ParamSpec test_count_key(const char* name, std::int64_t def) {
  ParamSpec k{};
  k.name = name;
  k.type = ParamType::Int;
  k.default_value = ParamValue{def};
  k.min = 0;
  k.doc = "a count";
  return k;
}

// Registered once per process: the test program has it, and so has the types plugin that
// the test program loads too (protocols are not staged during a plugin's dlopen, so a second
// registration would throw from the plugin's static initialiser).
inline const bool test_protocol_registered = [] {
  if (experiment::ProtocolRegistry::global().find("test_episodic") != nullptr) return true;
  experiment::ProtocolManifest m;
  m.name = "test_episodic";
  m.doc = "The loader tests' protocol (checked, never run)";
  for (const auto& [key, def] : std::vector<std::pair<const char*, std::int64_t>>{
           {"episodes", 10}, {"max_steps", 10}, {"test_episodes", 1}, {"test_max_steps", 10},
           {"seed", 42}, {"checkpoint_every", 0}})
    m.add_key(test_count_key(key, def));
  m.add_role<double>("reward", "a reward", false);
  experiment::ProtocolRegistry::global().add(experiment::ProtocolType{
      m, false, [](Mind&, const experiment::RunConfig&) -> std::unique_ptr<experiment::Protocol> {
        throw std::logic_error("test_episodic is not runnable");
      }});
  return true;
}();

}  // namespace mindgraph::test_types
