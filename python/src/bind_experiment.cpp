// mg.Experiment: the protocol of an architecture's run: section, run by the same library
// code as `mindgraph run` (execute_run), so the run folder is byte-identical to the CLI's.
// The C++ loop runs without the GIL; at every episode's end the GIL is taken back to run
// the Python callback and to check for Ctrl-C (PyErr_CheckSignals). A KeyboardInterrupt (or
// an exception raised by the callback) stops the run at that episode boundary through the
// run's stop flag: execute_run then writes its checkpoint and the outputs so far, exactly
// as the CLI does on SIGINT, and the exception is raised again once the folder is written.
#include <pybind11/stl.h>

#include <atomic>
#include <optional>

#include "handles.hpp"
#include "mindgraph/experiment/protocol.hpp"
#include "mindgraph/experiment/run_job.hpp"

namespace mindgraph::python {
namespace {

struct PyExperiment {
  PyArchitecture arch;
  std::optional<std::uint64_t> seed;
  std::string record;
  py::object world;  // an mg.GymWorld, or None (the file's world)
};

py::dict stats_dict(const experiment::EpisodeStats& s) {
  py::dict d;
  d["phase"] = experiment::phase_name(s.phase);
  d["episode"] = s.episode;
  d["steps"] = s.steps;
  d["reward"] = s.reward;
  d["died"] = s.died;
  // The protocol's own measures, by the names it declares (Protocol::episode_measures).
  if (s.measures != nullptr)
    for (std::size_t i = 0; i < s.measures->size() && i < s.values.size(); ++i)
      d[py::str((*s.measures)[i].name)] = s.values[i];
  return d;
}

py::dict summary_dict(const experiment::RunSummary& s) {
  py::dict d;
  d["out"] = s.out_dir;
  d["name"] = s.name;
  d["seed"] = s.seed;
  d["train_steps"] = s.train_steps;
  d["train_seconds"] = s.train_seconds;
  d["wall_seconds"] = s.wall_seconds;
  d["steps_per_second"] = s.steps_per_second;
  d["tests"] = s.tests;
  d["tests_survived"] = s.tests_survived;
  d["mean_test_drive"] = s.mean_test_drive;
  d["completed"] = s.completed;
  d["interrupted"] = s.interrupted;
  d["resumed"] = s.resumed;
  d["episodes_done"] = s.episodes_done;
  d["summary"] = experiment::summary_line(s);
  return d;
}

py::dict run(const PyExperiment& e, std::optional<std::int64_t> episodes,
             std::optional<std::int64_t> max_steps, std::optional<std::int64_t> test_episodes,
             std::optional<std::int64_t> test_max_steps, std::optional<std::string> out,
             py::object on_episode, std::optional<std::int64_t> checkpoint_every,
             std::optional<std::string> resume, bool progress, bool force) {
  experiment::RunRequest req;
  req.architecture = e.arch.file;
  req.overrides = e.arch.overrides;
  req.seed = e.seed;
  req.record = e.record;
  req.episodes = episodes;
  req.max_steps = max_steps;
  req.test_episodes = test_episodes;
  req.test_max_steps = test_max_steps;
  req.out_dir = out.value_or("");
  req.checkpoint_every = checkpoint_every;
  req.resume_dir = resume.value_or("");
  req.progress = progress;
  req.force = force;
  req.world = world_of(e.world);

  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> pending;  // destroyed below, with the GIL held
  req.on_episode = [&](const experiment::EpisodeStats& s) {
    py::gil_scoped_acquire gil;
    if (pending) return;
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C: Python's handler raised KeyboardInterrupt
      pending.emplace();
      stop.store(true);
      return;
    }
    if (on_episode.is_none()) return;
    try {
      on_episode(s.episode, stats_dict(s));
    } catch (py::error_already_set& err) {
      pending.emplace(std::move(err));
      stop.store(true);
    }
  };
  experiment::RunSummary summary;
  {
    py::gil_scoped_release release;
    summary = experiment::execute_run(req, &stop);
  }
  req.on_episode = nullptr;
  if (pending) {
    pending->restore();
    pending.reset();
    throw py::error_already_set();
  }
  return summary_dict(summary);
}

}  // namespace

void bind_experiment(py::module_& m) {
  py::class_<PyExperiment>(
      m, "Experiment",
      "An architecture's protocol (its run: section): training, then test, written to a run "
      "folder exactly as `mindgraph run` writes it.")
      .def(py::init([](const PyArchitecture& a, std::optional<std::uint64_t> seed,
                       std::string record, py::object world) {
             (void)world_of(world);  // a wrong type is an error here, not at run()
             return PyExperiment{a, seed, std::move(record), std::move(world)};
           }),
           py::arg("architecture"), py::arg("seed") = py::none(), py::arg("record") = "",
           py::arg("world") = py::none(),
           "world: an mg.GymWorld the architecture lives in (its file has no world: section "
           "or world: {type: external}); None: the file's world.")
      .def_property_readonly("world", [](const PyExperiment& e) { return e.world; })
      .def_property_readonly("architecture", [](const PyExperiment& e) { return e.arch; })
      .def("run", &run, py::kw_only(), py::arg("episodes") = py::none(),
           py::arg("max_steps") = py::none(), py::arg("test_episodes") = py::none(),
           py::arg("test_max_steps") = py::none(), py::arg("out") = py::none(),
           py::arg("on_episode") = py::none(), py::arg("checkpoint_every") = py::none(),
           py::arg("resume") = py::none(), py::arg("progress") = false, py::arg("force") = false,
           "Runs the protocol into the folder `out` (default results/NAME/seedSEED); returns "
           "the run's summary. on_episode(episode, stats) is called at every episode's end.");
}

}  // namespace mindgraph::python
