// mindgraph view RUN_DIR [--port PORT]: the live page over a finished run folder: its test
// traces replayed, its recorded series and training curves (docs/live.md). Serves until
// Ctrl-C.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "command.hpp"
#include "live_options.hpp"
#include "mindgraph/experiment/interrupt.hpp"
#include "mindgraph/live/run_folder.hpp"

namespace {
using namespace mindgraph;

const mindgraph::cli::CommandSetup view_command = [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "view", "Serve the live page over a finished run folder (replay, curves; docs/live.md)");
  auto dir = std::make_shared<std::string>();
  auto port = std::make_shared<int>(0);
  auto live = std::make_shared<cli::LiveRequest>();
  sub->add_option("RUN_DIR", *dir, "a run folder (docs/outputs.md)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--port", *port, "port (default 0: a free one)")->check(CLI::Range(0, 65535));
  cli::add_server_options(*sub, *live, "");
  return cli::Action{sub, [dir, port, live] {
                       live::RunFolder folder(*dir);
                       const std::atomic<bool>& stop = experiment::install_interrupt_handlers();
                       auto server =
                           cli::serve(folder, *live, static_cast<std::uint16_t>(*port), "--port");
                       std::cerr << "view: serving " << *dir << " until Ctrl-C" << std::endl;
                       while (!stop.load())
                         std::this_thread::sleep_for(std::chrono::milliseconds(100));
                       server->stop();
                       return 0;
                     }};
};

}  // namespace

mindgraph::cli::Action mindgraph::cli::add_view_command(CLI::App& app) { return view_command(app); }
