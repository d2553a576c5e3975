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

// Added by register_test_types() (test_types.inc), into the test program's registry and
// into the types plugin's.
inline experiment::ProtocolType test_protocol_type() {
  experiment::ProtocolManifest m;
  m.name = "test_episodic";
  m.doc = "The loader tests' protocol (checked, never run)";
  for (const auto& [key, def] :
       std::vector<std::pair<const char*, std::int64_t>>{{"episodes", 10},
                                                         {"max_steps", 10},
                                                         {"test_episodes", 1},
                                                         {"test_max_steps", 10},
                                                         {"seed", 42},
                                                         {"checkpoint_every", 0}})
    m.add_key(test_count_key(key, def));
  m.add_role<double>("reward", "a reward", false);
  return experiment::ProtocolType{
      m, false, [](Mind&, const experiment::RunConfig&) -> std::unique_ptr<experiment::Protocol> {
        throw std::logic_error("test_episodic is not runnable");
      }};
}

}  // namespace mindgraph::test_types
