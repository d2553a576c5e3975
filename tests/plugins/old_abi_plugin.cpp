// A plugin built for another plugin interface: its ABI entry returns another number. The
// loader must refuse it before calling its registration function.
#include <cstdlib>

#include "mindgraph/plugin.hpp"

extern "C" __attribute__((visibility("default"), used)) int mindgraph_plugin_abi() {
  return MINDGRAPH_PLUGIN_ABI + 1;
}
extern "C" __attribute__((visibility("default"), used)) void mindgraph_register(
    mindgraph::Registry&) {
  std::abort();  // must never run
}
