#pragma once
// Shared by the robustness tests: the built `mindgraph` program run as a child process
// (fork/exec, so that it can be killed with SIGKILL or sent SIGINT), and comparisons of
// run folders.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace mindgraph::robustness {
namespace fs = std::filesystem;

inline fs::path source_path(const std::string& relative) {
  return fs::path(MINDGRAPH_SOURCE_DIR) / relative;
}

inline fs::path scratch_dir(const std::string& name) {
  const auto dir = fs::path(MINDGRAPH_BINARY_DIR) / "test-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline fs::path mindgraph_binary() { return fs::path(MINDGRAPH_BINARY_DIR) / "bin" / "mindgraph"; }

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// Starts `mindgraph ARGS...` with stdout and stderr appended to `log`.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const std::string program = mindgraph_binary().string();
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// The exit code, or 128 + the signal that ended the child.
inline int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

inline Result run_mindgraph(const std::vector<std::string>& args, const fs::path& log) {
  fs::remove(log);
  Result r;
  r.code = wait_for(spawn(args, log));
  r.output = read_text(log);
  return r;
}

/// The run.json keys that measure time, not results: not compared (docs/robustness.md).
inline const std::vector<std::string>& timing_keys() {
  static const std::vector<std::string> keys = {"wall_time_s", "train_wall_time_s",
                                                "test_wall_time_s", "steps_per_second"};
  return keys;
}

/// Every file of a run folder: name -> bytes (run.json without its timing keys).
inline std::map<std::string, std::string> folder_contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    std::string bytes = read_text(entry.path());
    if (name == "run.json") {
      auto j = nlohmann::ordered_json::parse(bytes);
      for (const auto& k : timing_keys()) j.erase(k);
      bytes = j.dump(2);
    }
    out[name] = std::move(bytes);
  }
  return out;
}

inline void sleep_ms(double ms) {
  std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(ms * 1000)));
}

}  // namespace mindgraph::robustness
