#pragma once
// The commands whose work is a Python script (report, results) run it with Debian's
// /usr/bin/python3, which has python3-matplotlib, numpy and yaml, never a `python3` found
// first on PATH (a pyenv or venv interpreter without them).
#include <string>
#include <vector>

namespace mindgraph::cli {

inline constexpr const char* kPython = "/usr/bin/python3";

/// The path of a script shipped in cli/report/ (source tree) or the installed data folder.
std::string report_script(const std::string& name);

/// Runs kPython with `args` (args[0] is the interpreter's own name) and returns its exit
/// status; no interpreter is an InputError saying what to install.
int run_python(const std::vector<std::string>& args);

/// This very program, for scripts that call it back (graphs, runs), so that they never
/// pick another build's; empty when /proc/self/exe cannot be read.
std::string self_executable();

}  // namespace mindgraph::cli
