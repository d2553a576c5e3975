#pragma once
// The fuzzed entry points, shared by the libFuzzer targets (fuzz_*.cpp) and the Catch2
// test that replays the regression corpus (tests/robustness/test_fuzz_regressions.cpp).
// Each takes one input as bytes and throws FuzzViolation when mindgraph misbehaves on it;
// crashes, hangs and sanitizer reports are caught by the sanitizers and libFuzzer.
//
// The contract checked:
//  - architecture text: validate_architecture() never throws; load_architecture() +
//    build_mind() throw nothing but InputError, and throw exactly when validate reported a
//    problem; a file that loads is then run for a few short episodes through the run
//    protocol (bindings, training, test), where only InputError and CodeletError (a clear
//    message naming the codelet) may come out.
//  - weight file bytes: read_weights() returns weights of the asked shape or throws
//    InputError, for several expected shapes.
//  - checkpoint file bytes (as written, and resealed so that the checksum holds):
//    read_checkpoint() returns a checkpoint or throws InputError naming the file; one that
//    reads is restored into a fresh mind of the architecture and its training record is
//    decoded, each throwing nothing but InputError naming the file.
//  - multi-agent experiment text (written beside the project's agent files, so that an
//    agent's `extends:` reaches a real architecture): validate_architecture() never throws
//    and names a file in every diagnostic; the Experiment `mindgraph run` builds (the
//    experiment file, its agents and their files, every agent's mind) throws nothing but
//    InputError, and exactly when validate reported a problem; what builds runs a bounded
//    number of steps, where only InputError, CodeletError and RunDiverged (exit 4) may
//    come out.
//  - raw HTTP request bytes: live::answer_raw_request() (the server's own parser, limits
//    and handling) throws nothing, for a running session, a session whose run has ended
//    and a run folder (`mindgraph view`); an answer is a well-formed HTTP response; a
//    request that does not carry the token is answered 401 (or not at all); nothing outside
//    the run folder's files is ever served.
// clang-format off
#include <utility>  // first: Boost 1.74's asio/awaitable.hpp uses std::exchange without it
// clang-format on
#include <boost/asio/buffer.hpp>
#include <boost/beast/http.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mindgraph/architecture.hpp"
#include "mindgraph/diagnostics.hpp"
#include "mindgraph/experiment/estimate.hpp"
#include "mindgraph/experiment/experiment.hpp"
#include "mindgraph/experiment/grid_checkpoint.hpp"
#include "mindgraph/experiment/grid_protocol.hpp"
#include "mindgraph/experiment/multi_agent.hpp"
#include "mindgraph/experiment/run_errors.hpp"
#include "mindgraph/experiment/run_job.hpp"
#include "mindgraph/grid/world.hpp"
#include "mindgraph/live/run_folder.hpp"
#include "mindgraph/live/server.hpp"
#include "mindgraph/live/session.hpp"
#include "mindgraph/weights_io.hpp"

namespace mindgraph::fuzz {

struct FuzzViolation : std::logic_error {
  using std::logic_error::logic_error;
};

/// A scratch folder holding a copy of the project's architectures/ (so that fuzzed files
/// can `extends: ../m2.yaml` and the like) and, in its experiments/ where the fuzzed file
/// goes, of the regression inputs; created once per process.
inline std::filesystem::path scratch_architectures(const std::filesystem::path& source_dir,
                                                   const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  const fs::path dir = scratch / "architectures";
  std::error_code ec;
  fs::remove_all(scratch, ec);
  fs::create_directories(dir / "experiments");
  fs::copy(source_dir / "architectures", dir,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  // The regression inputs too, next to the fuzzed file: some of them are parents of
  // others (`extends: recursive_alias_parent.yaml`).
  const fs::path regression = source_dir / "tests" / "fuzz" / "regression" / "architecture";
  if (fs::exists(regression))
    fs::copy(regression, dir / "experiments", fs::copy_options::overwrite_existing);
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Leading lines "#set path=value" of a fuzzed architecture are --set overrides.
inline std::vector<std::string> leading_overrides(std::string_view text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (text.substr(at, 5) == "#set " && out.size() < 8) {
    const std::size_t end = text.find('\n', at);
    out.emplace_back(text.substr(at + 5, end == std::string_view::npos ? end : end - at - 5));
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  return out;
}

inline void run_briefly(const Architecture& arch, Mind& mind) {
  const auto* world = mind.find_service<grid::GridWorldConfig>();
  if (world == nullptr) return;
  experiment::Bindings b;
  try {
    b = experiment::resolve_bindings(mind, arch);
  } catch (const InputError&) {
    return;
  }
  experiment::ProtocolSettings s;
  s.episodes = 2;
  s.max_steps = 30;
  s.test_episodes = 2;
  s.test_max_steps = 30;
  try {
    experiment::GridProtocol run(mind, *world, b);
    (void)run.train(s);
    (void)run.test(s);
  } catch (const CodeletError&) {
    // A codelet that cannot work with what the file gave it says so, naming itself.
  }
}

/// `mindgraph validate FILE` on the fuzz input: writes `text` to `file`, validates it with
/// its leading --set overrides, and checks the contract every validation keeps (it never
/// throws; every problem names its file). Returns the overrides and the problems.
struct CheckedValidation {
  std::vector<std::string> overrides;
  std::vector<Diagnostic> problems;
};
inline CheckedValidation validate_checked(std::string_view text, const std::string& file) {
  write_bytes(file, text);
  CheckedValidation v;
  v.overrides = leading_overrides(text);
  try {
    v.problems = validate_architecture(file, v.overrides);
  } catch (const std::exception& e) {
    throw FuzzViolation(std::string("validate_architecture threw: ") + e.what());
  }
  for (const auto& d : v.problems)
    if (d.where.file.empty() && d.where.yaml_path.empty())
      throw FuzzViolation("a diagnostic names no file: " + d.str());
  return v;
}

/// `dir`: from scratch_architectures(). Throws FuzzViolation on a broken contract.
inline void architecture_one(std::string_view text, const std::filesystem::path& dir) {
  // Plugins are shared libraries: loading one runs its code, which is not the loader's.
  if (text.find("plugin") != std::string_view::npos) return;
  const auto file = (dir / "experiments" / "fuzz_input.yaml").string();
  const auto [overrides, problems] = validate_checked(text, file);
  bool threw = false;
  try {
    const Architecture arch = load_architecture(file, overrides);
    const auto mind = build_mind(arch, 1);
    run_briefly(arch, *mind);
  } catch (const InputError&) {
    threw = true;
  } catch (const FuzzViolation&) {
    throw;
  } catch (const std::exception& e) {
    throw FuzzViolation(std::string("load/build/run threw a non-InputError: ") + e.what());
  }
  if (threw && problems.empty())
    throw FuzzViolation("load_architecture/build_mind threw but validate found nothing");
  if (!threw && !problems.empty())
    throw FuzzViolation("validate found problems but the file loaded: " + problems.front().str());
}

/// `file`: a scratch path the input is written to.
inline void weights_one(std::string_view bytes, const std::filesystem::path& file) {
  write_bytes(file, bytes);
  const int shapes[][2] = {{5, 50}, {5, 46}, {1, 1}, {3, 2}};
  for (const auto& shape : shapes) {
    try {
      const Matrix w = read_weights(file.string(), shape[0], shape[1], "fuzz layout");
      if (w.rows() != shape[0] || w.cols() != shape[1])
        throw FuzzViolation("read_weights returned the wrong shape");
      for (Eigen::Index i = 0; i < w.size(); ++i)
        if (!std::isfinite(w.data()[i])) throw FuzzViolation("read_weights returned NaN or inf");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics())
        if (d.where.file != file.string())
          throw FuzzViolation("a weight-file diagnostic does not name the file: " + d.str());
    } catch (const FuzzViolation&) {
      throw;
    } catch (const std::exception& e) {
      throw FuzzViolation(std::string("read_weights threw a non-InputError: ") + e.what());
    }
  }
}

/// A checkpoint file's bytes for `arch_file` after `episodes` short training episodes (the
/// checkpoint fuzzer's seed, made from the project's own architecture rather than kept as
/// a binary file).
inline std::string checkpoint_seed(const std::string& arch_file, int episodes,
                                   const std::filesystem::path& scratch_file) {
  experiment::ExperimentOptions options;
  options.run_values = {{"episodes", std::to_string(episodes + 1)}, {"max_steps", "40"}};
  experiment::Experiment exp(arch_file, options);
  for (int i = 0; i < episodes; ++i) exp.run_episode();
  experiment::CheckpointHeader header;
  header.architecture_file = arch_file;
  header.settings = exp.protocol().settings();
  header.episodes_done = episodes;
  std::ostringstream state(std::ios::binary);
  exp.protocol().save_state(state);
  experiment::write_checkpoint(scratch_file.string(),
                               experiment::capture_checkpoint(header, exp.mind(), state.str()));
  std::ifstream in(scratch_file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

namespace detail {
inline void read_restore_decode(const std::string& file, const Architecture& arch) {
  const auto named = [&](const InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != file)
        throw FuzzViolation("a checkpoint diagnostic does not name the file: " + d.str());
  };
  std::optional<experiment::Checkpoint> c;
  try {
    c = experiment::read_checkpoint(file);
  } catch (const InputError& e) {
    named(e);
    return;
  }
  if (!c) throw FuzzViolation("read_checkpoint found no file it was given");
  try {
    const auto mind = build_mind(arch, 42);
    experiment::restore_mind(*c, file, *mind);
  } catch (const InputError& e) {
    named(e);
  }
  try {
    (void)experiment::decode_train_record(*c, file);
  } catch (const InputError& e) {
    named(e);
  }
}
}  // namespace detail

/// `file`: a scratch path the input is written to; `arch`: the architecture the seed was
/// made from.
inline void checkpoint_one(std::string_view bytes, const std::filesystem::path& file,
                           const Architecture& arch) {
  for (const std::string& variant : {std::string(bytes), experiment::reseal_checkpoint(bytes)}) {
    write_bytes(file, variant);
    try {
      detail::read_restore_decode(file.string(), arch);
    } catch (const FuzzViolation&) {
      throw;
    } catch (const std::exception& e) {
      throw FuzzViolation(std::string("the checkpoint reader threw a non-InputError: ") + e.what());
    }
  }
}

/// scratch_architectures() for multi-agent files: the fuzzed file goes into its
/// multi_agent/ folder, beside the agent files the project's experiments extend
/// (m1_social.yaml, exp05_b_closes.yaml; ../experiments/exp05.yaml and the others), and so
/// do the multi-agent regression inputs (some may be the agent files of others).
inline std::filesystem::path scratch_multi_agent(const std::filesystem::path& source_dir,
                                                 const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  const fs::path dir = scratch_architectures(source_dir, scratch);
  const fs::path regression = source_dir / "tests" / "fuzz" / "regression" / "multi_agent";
  if (fs::exists(regression))
    fs::copy(regression, dir / "multi_agent", fs::copy_options::overwrite_existing);
  return dir;
}

/// Whether validate checks `file` as an experiment: it has `agents:` or a `run:` that is not
/// empty. Without either it is a part (a parent to extend), whose roles and world are
/// checked when it is run, not by validate (experiment/src/run_section.cpp, run_section()).
inline bool is_experiment(const std::string& file, const std::vector<std::string>& overrides) {
  const Architecture arch = load_architecture(file, overrides);
  const YAML::Node run = experiment::section_of(arch, "run");
  return (run && !run.IsNull()) || experiment::section_of(arch, "agents");
}

/// `dir`: from scratch_multi_agent(). Throws FuzzViolation on a broken contract.
inline void multi_agent_one(std::string_view text, const std::filesystem::path& dir) {
  if (text.find("plugin") != std::string_view::npos) return;  // as architecture_one
  const auto file = (dir / "multi_agent" / "fuzz_input.yaml").string();
  const auto [overrides, problems] = validate_checked(text, file);
  // `mindgraph run FILE`: the experiment, its agents' architectures and minds.
  std::unique_ptr<experiment::Experiment> exp;
  try {
    experiment::ExperimentOptions options;
    options.overrides = overrides;
    exp = std::make_unique<experiment::Experiment>(file, options);
  } catch (const InputError& e) {
    if (problems.empty() && is_experiment(file, overrides))
      throw FuzzViolation(std::string("the experiment did not build but validate found nothing: ") +
                          e.what());
    return;
  } catch (const std::exception& e) {
    throw FuzzViolation(std::string("building the experiment threw a non-InputError: ") + e.what());
  }
  if (!problems.empty())
    throw FuzzViolation("validate found problems but the experiment built: " +
                        problems.front().str());
  // `mindgraph run` refuses a run whose estimate is beyond the limits before it starts
  // (docs/robustness.md, "Limits"), and so does this.
  experiment::RunEstimate e;
  try {
    const auto* multi = dynamic_cast<const experiment::MultiAgentProtocol*>(&exp->protocol());
    e = multi != nullptr ? experiment::estimate_multi_agent_run(*multi)
                         : exp->protocol().estimate(true, 0);
  } catch (const InputError&) {
    return;  // a protocol without an estimate: `run` refuses it
  }
  if (e.seconds > experiment::kMaxEstimatedSeconds ||
      e.memory_bytes > experiment::kMaxEstimatedMemoryBytes ||
      e.disk_bytes > experiment::kMaxEstimatedDiskBytes)
    return;
  // A few hundred steps of its run, whatever the file's episodes and steps.
  try {
    for (int i = 0; i < 300 && exp->step(); ++i) {
    }
  } catch (const InputError&) {
    // A value known only at run time (an index out of range), named.
  } catch (const CodeletError&) {
  } catch (const experiment::RunDiverged&) {
    // exit 4, naming the agent and the quantity.
  } catch (const std::exception& e) {
    throw FuzzViolation(std::string("the run threw: ") + e.what());
  }
}

/// What the request fuzzer serves: a session attached to a run of architectures/m1.yaml
/// (one short episode done, then left still), a session whose run has ended (`--live-wait`
/// after the run: the experiment is gone), and the run folder of a short m1 run (`mindgraph
/// view`), beside which lies a file that must never be served. Made once per process.
struct LiveFixture {
  static constexpr const char* kToken = "0123456789abcdef0123456789abcdef";
  /// In a file next to the run folder and in one inside it that is not a run file: no answer
  /// may contain it (unless the request itself does).
  static constexpr const char* kSecret = "NEVER-SERVED-4f1d";

  std::unique_ptr<experiment::Experiment> exp;
  // Left still, its mind never reaches a cycle's end: the inspectors' and edits' wait for
  // it is kept short (their 400 after the wait is what the fuzzer sees).
  live::LiveSession running{quick_answers()};
  live::LiveSession ended;
  static live::SessionOptions quick_answers() {
    live::SessionOptions o;
    o.answer_timeout_seconds = 0.005;
    return o;
  }
  std::unique_ptr<live::RunFolder> folder;
  live::ServerOptions options;

  LiveFixture(const std::filesystem::path& source_dir, const std::filesystem::path& scratch) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::remove_all(scratch, ec);
    fs::create_directories(scratch);
    const std::string m1 = (source_dir / "architectures" / "m1.yaml").string();
    experiment::ExperimentOptions o;
    o.run_values = {{"episodes", "3"}, {"max_steps", "40"}};
    exp = std::make_unique<experiment::Experiment>(m1, o);
    running.attach(exp.get());
    (void)exp->run_episode();
    {
      experiment::Experiment gone(m1, o);
      ended.attach(&gone);
      (void)gone.run_episode();
      ended.attach(nullptr);
    }
    experiment::RunRequest r;
    r.architecture = m1;
    r.episodes = 2;
    r.max_steps = 40;
    r.test_episodes = 1;
    r.test_max_steps = 20;
    r.checkpoint_every = 0;
    r.out_dir = (scratch / "run").string();
    experiment::execute_run(r);
    write_bytes(scratch / "secret.json", std::string("{\"secret\": \"") + kSecret + "\"}\n");
    write_bytes(scratch / "run" / "notes.txt", std::string(kSecret) + "\n");
    folder = std::make_unique<live::RunFolder>((scratch / "run").string());
    options.token = kToken;
  }
};

namespace detail {
/// The status of a serialized response; FuzzViolation when it is not one.
inline unsigned response_status(const std::string& response) {
  namespace http = boost::beast::http;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u * 1024 * 1024);
  parser.eager(true);
  boost::beast::error_code ec;
  const std::size_t used = parser.put(boost::asio::buffer(response), ec);
  if (ec || !parser.is_done() || used != response.size())
    throw FuzzViolation("the answer is not one well-formed HTTP response (" +
                        (ec ? ec.message() : std::string("incomplete or trailing bytes")) +
                        "): " + response.substr(0, 200));
  return parser.get().result_int();
}
}  // namespace detail

/// `fixture`: made once. Throws FuzzViolation on a broken contract.
inline void live_request_one(std::string_view bytes, LiveFixture& fixture) {
  const bool has_token = bytes.find(LiveFixture::kToken) != std::string_view::npos;
  const bool has_secret = bytes.find(LiveFixture::kSecret) != std::string_view::npos;
  live::Source* sources[] = {&fixture.running, &fixture.ended, fixture.folder.get()};
  for (live::Source* source : sources) {
    live::RawRequestOutcome out;
    try {
      out = live::answer_raw_request(*source, fixture.options, bytes);
    } catch (const std::exception& e) {
      // On the server's thread this would end the process.
      throw FuzzViolation(std::string("answer_raw_request threw (") + source->mode() +
                          "): " + e.what());
    }
    using Kind = live::RawRequestOutcome::Kind;
    if (out.kind == Kind::upgraded && !has_token)
      throw FuzzViolation("a WebSocket upgrade without the token was accepted");
    if (out.kind != Kind::answered) continue;
    const unsigned status = detail::response_status(out.response);
    if (!has_token && status != 401)
      throw FuzzViolation("a request without the token was answered " + std::to_string(status) +
                          ": " + out.response.substr(0, 200));
    if (!has_secret && out.response.find(LiveFixture::kSecret) != std::string::npos)
      throw FuzzViolation("a file outside the run's files was served: " +
                          out.response.substr(0, 300));
  }
}

}  // namespace mindgraph::fuzz
