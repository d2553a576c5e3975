#pragma once
// What the live server serves: a running experiment (LiveSession) or a finished run folder
// (RunFolder). The server calls these from its own thread; implementations are thread-safe.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mindgraph::live {

/// A control request the source refuses (unknown command, bad value): HTTP 400 with the
/// message.
class ControlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A request the source took but could not complete on the output side (an edit applied
/// whose log could not be written): HTTP 500 with the message.
class SourceIOError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Source {
 public:
  virtual ~Source() = default;
  /// "live" (a running experiment) or "view" (a run folder).
  virtual std::string mode() const = 0;
  /// GET /api/architecture.
  virtual std::string architecture_json() const = 0;
  /// GET /api/state: the newest frame.
  virtual std::string state_json() = 0;
  /// The newest frame as JSON into `out` when it is newer than `seen` (then `seen` is
  /// updated); false when there is none newer.
  virtual bool frame_since(std::uint64_t& seen, std::string& out) = 0;
  /// POST /api/control: the reply; ControlError for a bad request.
  virtual nlohmann::json control(const nlohmann::json& request) = 0;
  /// GET /api/files/NAME: one file of the run folder (view), nullopt when there is none.
  virtual std::optional<std::string> file(std::string_view name) const = 0;
  /// GET /api/memory?name=, GET /api/codelet?name=, POST /api/memory, GET/POST
  /// /api/breakpoints (body null for GET): a running mind's (LiveSession); elsewhere 400.
  virtual nlohmann::json memory(std::string_view /*name*/) {
    throw ControlError("memory inspectors need a running mind (mindgraph run --live)");
  }
  virtual nlohmann::json codelet(std::string_view /*name*/) {
    throw ControlError("codelet inspectors need a running mind (mindgraph run --live)");
  }
  virtual nlohmann::json edit(const nlohmann::json& /*body*/) {
    throw ControlError("edits need a running mind (mindgraph run --live)");
  }
  virtual nlohmann::json breakpoints(const nlohmann::json* /*body*/) {
    throw ControlError("breakpoints need a running mind (mindgraph run --live)");
  }
};

}  // namespace mindgraph::live
