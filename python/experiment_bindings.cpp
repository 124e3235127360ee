// ubot.evolve() and ubot.read_experiment(): `ubot evolve` as a call (the same
// options, files and bits), and an experiment directory read back as arrays.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "gene_arrays.hpp"
#include "interruptible.hpp"
#include "search/experiment_reader.hpp"
#include "ubot/evolution.hpp"

namespace ubot_python {
namespace {

py::dict runDict(const ubot::search::RunSummary& r) {
  py::dict d;
  d["run"] = r.run;
  d["complete"] = r.complete;
  d["best_so_far"] = vectorArray(r.best_so_far);
  d["coverage"] = vectorArray(r.coverage);  // map-elites; empty for the others
  d["qd_score"] = vectorArray(r.qd_score);
  d["top_genes"] = matrixArray(r.top_genes);
  d["top_behaviours"] = matrixArray(r.top_behaviours);
  d["top_descriptors"] = matrixArray(r.top_descriptors);
  d["top_objectives"] = vectorArray(r.top_objectives);
  return d;
}

py::dict readExperiment(const std::filesystem::path& dir, std::size_t top) {
  ubot::search::ExperimentSummary s;
  {
    py::gil_scoped_release release;
    s = ubot::search::readExperiment(dir.string(), top);
  }
  py::dict d;
  d["dir"] = s.dir;
  d["record"] = py::module_::import("json").attr("loads")(s.record.dump());
  d["algorithm"] = s.algorithm;
  d["behaviour_dim"] = s.behaviour_dim;
  d["descriptor_names"] = s.descriptor_names;
  d["generations"] = s.generations;
  py::list runs;
  for (const ubot::search::RunSummary& r : s.runs) runs.append(runDict(r));
  d["runs"] = runs;
  return d;
}

// Sets a field the caller gave and names it as experiment.json's "options"
// keys do, so that a resume checks it against the stored experiment.
template <class T, class F>
void give(ubot::EvolveOptions& o, const std::optional<T>& value, F& field, const char* name) {
  if (!value) return;
  field = static_cast<F>(*value);
  o.given.push_back(name);
}

std::string defaultsText() {
  const ubot::EvolveOptions o;
  return "robot='" + o.robot + "', behaviour=" + std::to_string(o.behaviour) + ", particles=" +
         std::to_string(o.particles) + ", generations=" + std::to_string(o.generations) +
         ", runs=" + std::to_string(o.runs) + ", seed=" + std::to_string(o.seed);
}

constexpr const char* kReadDoc = R"(Reads an experiment directory written by ubot evolve or ubot.evolve().

Returns a dict: dir; record (experiment.json as a dict); algorithm; behaviour_dim;
descriptor_names; generations (per run); runs, a list of dicts, one per run:
run, complete (bool), best_so_far (generations,) the best distance so far per
generation, coverage and qd_score (generations,) for map-elites (empty for the
others), and of its `top` best results (complete runs only, best first):
top_genes (k, genes), top_behaviours (k, behaviour_dim), top_descriptors
(k, descriptors), top_objectives (k,). ValueError names a missing or bad file.)";

}  // namespace

void bindExperiments(py::module_& m) {
  m.def("read_experiment", &readExperiment, py::arg("dir"), py::arg("top") = 20, kReadDoc);

  const std::string evolve_doc =
      "Evolves an experiment as `ubot evolve` does: the same options (ubot::EvolveOptions, docs/experiments.md),\n"
      "the same files in `out` and the same bits; or continues the one in `resume` (options given again must\n"
      "agree with it). Options left None take the command line's defaults:\n  " + defaultsText() + ";\n"
      "  controller: the robot's; k, radius, novelty_generations: the algorithm's; seconds: the module file's;\n"
      "  module_file: the default one; threads: every core; pool_runs and concurrent_runs: as ubot evolve's;\n"
      "  precision: \"double\" (or \"float\": the engine's float lanes); engine: \"ubot\" (or a reference\n"
      "  engine, \"mujoco\" or \"bullet\": the same experiment with another oracle);\n"
      "  algorithm=\"map-elites\": grid (\"20x20\", default 20 per behaviour dimension), grid_bounds\n"
      "  (\"-1:1,-1:1\", required), iso_sigma (0.01), line_sigma (0.2), as ubot evolve's --grid ... options.\n"
      "The GIL is released; Ctrl-C stops after the generations in progress, everything saved, and raises\n"
      "KeyboardInterrupt. Returns read_experiment(dir, top).";
  m.def(
      "evolve",
      [](std::optional<std::filesystem::path> out, std::optional<std::filesystem::path> resume,
         std::optional<std::filesystem::path> robot, std::optional<std::string> controller,
         std::optional<std::string> algorithm,
         std::optional<int> behaviour, std::optional<long> particles, std::optional<long> generations,
         std::optional<long> runs, std::optional<std::uint64_t> seed, std::optional<long> k,
         std::optional<double> radius, std::optional<long> novelty_generations, std::optional<double> seconds,
         std::optional<std::filesystem::path> module_file, std::optional<int> threads,
         std::optional<int> concurrent_runs, std::optional<int> pool_runs, std::optional<std::string> precision,
         std::optional<std::string> engine, std::optional<std::string> grid, std::optional<std::string> grid_bounds,
         std::optional<double> iso_sigma, std::optional<double> line_sigma, std::size_t top) {
        ubot::EvolveOptions o;
        const auto str = [](const std::optional<std::filesystem::path>& p) {
          return p ? std::optional<std::string>(p->string()) : std::nullopt;
        };
        give(o, str(out), o.out, "out");
        give(o, str(resume), o.resume, "resume");
        give(o, str(robot), o.robot, "robot");
        give(o, controller, o.controller, "controller");
        give(o, algorithm, o.algorithm, "algorithm");
        give(o, behaviour, o.behaviour, "behaviour");
        give(o, particles, o.particles, "particles");
        give(o, generations, o.generations, "generations");
        give(o, runs, o.runs, "runs");
        give(o, seed, o.seed, "seed");
        give(o, k, o.k, "k");
        give(o, radius, o.radius, "radius");
        give(o, novelty_generations, o.novelty_generations, "novelty-generations");
        give(o, seconds, o.seconds, "seconds");
        give(o, str(module_file), o.module_file, "module");
        give(o, threads, o.threads, "threads");
        give(o, concurrent_runs, o.concurrent_runs, "concurrent-runs");
        give(o, pool_runs, o.pool_runs, "pool-runs");
        give(o, precision, o.precision, "precision");
        give(o, engine, o.engine, "engine");
        give(o, grid, o.grid, "grid");
        give(o, grid_bounds, o.grid_bounds, "grid-bounds");
        give(o, iso_sigma, o.iso_sigma, "iso-sigma");
        give(o, line_sigma, o.line_sigma, "line-sigma");
        std::string dir;
        runInterruptibly([&](const std::atomic<bool>& stop) {
          ubot::Evolution evolution(o);
          ubot::search::ExperimentHooks hooks;
          hooks.stop_requested = [&stop] { return stop.load(); };
          evolution.evolve(hooks);
          dir = evolution.dir();
        });
        return readExperiment(dir, top);
      },
      py::kw_only(), py::arg("out") = py::none(), py::arg("resume") = py::none(), py::arg("robot") = py::none(),
      py::arg("controller") = py::none(), py::arg("algorithm") = py::none(), py::arg("behaviour") = py::none(),
      py::arg("particles") = py::none(), py::arg("generations") = py::none(), py::arg("runs") = py::none(),
      py::arg("seed") = py::none(), py::arg("k") = py::none(), py::arg("radius") = py::none(),
      py::arg("novelty_generations") = py::none(), py::arg("seconds") = py::none(),
      py::arg("module_file") = py::none(), py::arg("threads") = py::none(), py::arg("concurrent_runs") = py::none(),
      py::arg("pool_runs") = py::none(), py::arg("precision") = py::none(), py::arg("engine") = py::none(),
      py::arg("grid") = py::none(), py::arg("grid_bounds") = py::none(), py::arg("iso_sigma") = py::none(),
      py::arg("line_sigma") = py::none(), py::arg("top") = 20,
      evolve_doc.c_str());
}

}  // namespace ubot_python
