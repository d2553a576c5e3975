#pragma once
// `mindgraph view RUN_DIR`: the live page over a finished run folder (docs/outputs.md).
// The server serves the folder's files (GET /api/files/NAME) and the architecture rebuilt
// from run.json; the page replays the test traces and recorded series and draws the
// training curves itself, so its controls act on the replay.
#include <map>
#include <string>

#include "mindgraph/live/source.hpp"

namespace mindgraph::live {

class RunFolder final : public Source {
 public:
  /// Reads DIR/run.json (InputError naming it when missing or not JSON) and rebuilds the
  /// architecture it holds (when that fails, the page shows the run without its graph and
  /// architecture_json() says why).
  explicit RunFolder(const std::string& dir);

  std::string mode() const override { return "view"; }
  std::string architecture_json() const override { return architecture_; }
  std::string state_json() override { return state_; }
  bool frame_since(std::uint64_t&, std::string&) override { return false; }
  nlohmann::json control(const nlohmann::json& request) override;
  /// Only the files of the output contract, read when asked (a run may still be written).
  std::optional<std::string> file(std::string_view name) const override;

 private:
  std::string dir_;
  std::string architecture_;
  std::string state_;
};

}  // namespace mindgraph::live
