#include "python_script.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/data_files.hpp"

namespace mindgraph::cli {

std::string report_script(const std::string& name) {
  try {
    return experiment::find_data_file("cli/report/" + name);
  } catch (const InputError&) {
    return experiment::find_data_file(name);  // installed data directory
  }
}

int run_python(const std::vector<std::string>& args) {
  if (access(kPython, X_OK) != 0) {
    // Member by member: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on a braced
    // Diagnostic with an empty location thrown here.
    Diagnostic d;
    d.message = std::string("the report needs ") + kPython + " with python3-matplotlib";
    d.expected = "apt-get install python3-matplotlib (./test.sh installs it)";
    throw InputError(std::move(d));
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    execv(kPython, argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 1;
}

std::string self_executable() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : self.string();
}

}  // namespace mindgraph::cli
