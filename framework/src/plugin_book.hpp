#pragma once
// What a Registry knows of the plugins loaded into it (plugin.cpp): loading the same file
// into the same registry again gives the first outcome; another registry (a test's own)
// registers the plugin's types again.
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mindgraph/plugin.hpp"

namespace mindgraph::detail {

struct PluginOutcome {
  bool ok = false;
  PluginInfo info;
  std::string message;   // when !ok
  std::string expected;  // when !ok
};

struct PluginBook {
  std::mutex mutex;
  std::map<std::string, PluginOutcome> outcomes;  // by canonical path
  std::vector<PluginInfo> loaded;                 // in load order
};

}  // namespace mindgraph::detail
