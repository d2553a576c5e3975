#pragma once
// Running an external program (sbatch, squeue, sacct) and collecting what it prints. Private
// to the experiment library.
#include <string>
#include <vector>

namespace mindgraph::experiment::detail {

struct ProgramOutput {
  bool found = true;   // false: not on PATH (nothing ran)
  int exit_code = -1;  // 128 + N when ended by signal N
  std::string out, err;
};

/// Runs argv[0] (looked up on PATH) with argv, stdin closed; waits for it.
ProgramOutput run_program(const std::vector<std::string>& argv);

}  // namespace mindgraph::experiment::detail
