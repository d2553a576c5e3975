// Cost of loading architecture files: validate_architecture() (read, extends, schema, build
// the mind) on generated files, each case in a child process so that its peak memory is its
// own. Prints per case: wall and CPU time, peak RSS, the number of problems and the first.
//
//   mindgraph_bench_loader                 every case
//   mindgraph_bench_loader CASE...         some: memories:N, chain:N, flat_list, long_keys,
//                                          big_scalar, deep, many_small_maps, too_large
//
// Targets (issue 15): 20,000 memories validate in under 2 s; a 16 MiB input is accepted or
// rejected in under 5 s and 500 MB. docs/performance.md keeps the figures.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/codelet_config.hpp"
#include "mindgraph/program_registry.hpp"

namespace {
namespace fs = std::filesystem;

// A trivial codelet type for the chains (the framework alone has none).
class Copy final : public mindgraph::Codelet {
 public:
  static mindgraph::Manifest manifest() {
    mindgraph::Manifest m("bench.copy", "out = in");
    m.input<double>("in", "the value");
    m.output<double>("out", "the copy");
    m.param_double("gain", 1.0, "a parameter to check", 0.0, 10.0);
    return m;
  }
  explicit Copy(const mindgraph::CodeletConfig& c)
      : in_(c.input<double>("in")), out_(c.output<double>("out")) {}
  void proc() override { out_.set(in_.get()); }

 private:
  mindgraph::Input<double> in_;
  mindgraph::Output<double> out_;
};

constexpr std::size_t kSixteenMiB = std::size_t{16} << 20;

/// N memories `mI: {type: double, initial: I}`, no codelets.
std::string memories(std::size_t n) {
  std::ostringstream out;
  out << "name: bench\nmemories:\n";
  for (std::size_t i = 0; i < n; ++i)
    out << "  m" << i << ": {type: double, initial: " << i << "}\n";
  return out.str();
}

/// N memories and a chain of N - 1 codelets copying each into the next.
std::string chain(std::size_t n) {
  std::ostringstream out;
  out << "name: bench\nmemories:\n  m0: {type: double, initial: 1}\n";
  for (std::size_t i = 1; i < n; ++i) out << "  m" << i << ": double\n";
  out << "codelets:\n";
  for (std::size_t i = 1; i < n; ++i)
    out << "  c" << i << ": {type: bench.copy, params: {gain: 2}, inputs: {in: m" << i - 1
        << "}, outputs: {out: m" << i << "}}\n";
  return out.str();
}

/// A list of `size` bytes of one-digit numbers under an unknown key.
std::string flat_list(std::size_t size) {
  std::string out = "name: bench\nnumbers: [";
  while (out.size() + 4 < size) out += "1, ";
  out += "1]\n";
  return out;
}

/// A mapping of many memories with long names (fills `size`).
std::string long_keys(std::size_t size) {
  std::string out = "name: bench\nmemories:\n";
  const std::string pad(200, 'k');
  for (std::size_t i = 0; out.size() + 260 < size; ++i)
    out += "  " + pad + std::to_string(i) + ": double\n";
  return out;
}

/// One scalar of almost `size` bytes.
std::string big_scalar(std::size_t size) {
  return "name: bench\ndescription: \"" + std::string(size - 40, 'x') + "\"\n";
}

/// Flow nesting [[[[...]]]] as deep as the size allows.
std::string deep(std::size_t size) {
  const std::size_t depth = (size - 40) / 2;
  return "name: bench\nx: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}

/// Many small mappings in one list: {a: 1, b: 2}, ...
std::string many_small_maps(std::size_t size) {
  std::string out = "name: bench\nitems:\n";
  while (out.size() + 20 < size) out += "  - {a: 1, b: 2}\n";
  return out;
}

std::string make_case(const std::string& name) {
  if (name.rfind("memories:", 0) == 0) return memories(std::stoul(name.substr(9)));
  if (name.rfind("chain:", 0) == 0) return chain(std::stoul(name.substr(6)));
  if (name == "flat_list") return flat_list(kSixteenMiB);
  if (name == "long_keys") return long_keys(kSixteenMiB);
  if (name == "big_scalar") return big_scalar(kSixteenMiB);
  if (name == "deep") return deep(kSixteenMiB);
  if (name == "many_small_maps") return many_small_maps(kSixteenMiB);
  if (name == "too_large") return flat_list(kSixteenMiB + 1024);
  return {};
}

/// The child: writes the case's file, validates it, prints the figures.
int run_case(const std::string& name, const std::string& dir) {
  const std::string text = make_case(name);
  if (text.empty()) {
    std::fprintf(stderr, "unknown case '%s'\n", name.c_str());
    return 2;
  }
  std::string file_name = name;
  for (char& c : file_name)
    if (c == ':') c = '_';
  const std::string file = (fs::path(dir) / (file_name + ".yaml")).string();
  std::ofstream(file, std::ios::binary) << text;
  // Wall time, and CPU time (on a shared machine the wall time also counts the waits).
  const auto cpu_now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_now();
  const auto problems = mindgraph::validate_architecture(file);
  const double cpu = cpu_now() - c0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string first = problems.empty() ? std::string("ok") : problems.front().str();
  if (first.size() > 150) first = first.substr(0, 147) + "...";
  std::printf("%-18s %9.2f MB %8.3f s %8.3f s  %zu problem(s): %s\n", name.c_str(),
              static_cast<double>(text.size()) / 1e6, seconds, cpu, problems.size(), first.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The framework's types and the benchmark's one codelet.
  mindgraph::Registry registry;
  mindgraph::register_builtins(registry);
  registry.add_codelet<Copy>();
  mindgraph::RegistryScope in_use(registry);
  std::vector<std::string> cases;
  for (int i = 1; i < argc; ++i) cases.emplace_back(argv[i]);
  if (argc == 3 && std::string(argv[1]) == "--child") return run_case(argv[2], ".");
  if (cases.empty())
    cases = {"memories:1000", "memories:4000", "memories:20000", "chain:20000",     "flat_list",
             "long_keys",     "big_scalar",    "deep",           "many_small_maps", "too_large"};
  const fs::path dir =
      fs::temp_directory_path() / ("mindgraph_bench_loader." + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf("%-18s %12s %10s %10s  %s\n", "case", "input", "wall", "CPU",
              "result (peak RSS below)");
  int status_all = 0;
  for (const auto& c : cases) {
    std::fflush(stdout);  // the child must not print the parent's buffer again
    const pid_t pid = fork();
    if (pid == 0) {
      if (chdir(dir.c_str()) != 0) _exit(3);
      _exit(run_case(c, "."));
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    std::printf("%-18s peak RSS %.0f MB%s\n", "", static_cast<double>(usage.ru_maxrss) / 1024.0,
                WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : "  (the case failed)");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) status_all = 1;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return status_all;
}
