// ubot.coevolve(): `ubot coevolve` as a call (the same options, files and
// bits), returning the population it ended with.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "interruptible.hpp"
#include "ubot/coevolution.hpp"

namespace ubot_python {
namespace {

template <class T, class F>
void give(ubot::CoevolveOptions& o, const std::optional<T>& value, F& field, const char* name) {
  if (!value) return;
  field = static_cast<F>(*value);
  o.given.push_back(name);
}

py::dict summary(const ubot::Coevolution& co) {
  py::dict d;
  d["dir"] = co.dir();
  d["generations_done"] = co.generationsDone();
  d["done"] = co.done();
  d["gene_names"] = co.geneNames();
  py::list population;
  for (std::size_t r = 0; r < co.population().size(); ++r) {
    const ubot::Candidate& c = co.population()[r];
    py::dict p;
    p["rank"] = r + 1;
    p["id"] = c.id;
    p["generation"] = c.generation;
    p["modules"] = c.genome.modules.size();
    p["locomotive_joints"] = ubot::locomotiveJoints(c.genome);
    p["code"] = ubot::genomeCode(c.genome);
    p["genes"] = c.genes;
    p["distance"] = c.distance;
    population.append(p);
  }
  d["population"] = population;
  return d;
}

constexpr const char* kDoc = R"(Co-evolves configurations and their controllers as `ubot coevolve` does: the
same options (docs/coevolution.md), the same files in `out` and the same bits; or continues the run in
`resume` (options given again must agree with it). Options left None take the command line's defaults.
time_limit: wall-clock seconds after which it stops at the end of a generation, everything saved.
engine: "ubot" (default) or a reference engine ("mujoco", "bullet") for every episode.
The GIL is released; Ctrl-C stops after the generation in progress, everything saved, and raises
KeyboardInterrupt. Returns a dict: dir, generations_done, done, gene_names and population (best first:
rank, id, generation, modules, locomotive_joints, code, genes, distance).)";

}  // namespace

void bindCoevolution(py::module_& m) {
  m.def(
      "coevolve",
      [](std::optional<std::filesystem::path> out, std::optional<std::filesystem::path> resume,
         std::optional<long> generations, std::optional<long> population, std::optional<long> offspring,
         std::optional<long> particles, std::optional<long> inner_generations, std::optional<long> min_modules,
         std::optional<long> max_modules, std::optional<std::string> controller, std::optional<double> seconds,
         std::optional<std::uint64_t> seed, std::optional<std::filesystem::path> module_file,
         std::optional<int> threads, std::optional<double> time_limit, std::optional<std::string> engine) {
        ubot::CoevolveOptions o;
        const auto str = [](const std::optional<std::filesystem::path>& p) {
          return p ? std::optional<std::string>(p->string()) : std::nullopt;
        };
        give(o, str(out), o.out, "out");
        give(o, str(resume), o.resume, "resume");
        give(o, generations, o.generations, "generations");
        give(o, population, o.population, "population");
        give(o, offspring, o.offspring, "offspring");
        give(o, particles, o.particles, "particles");
        give(o, inner_generations, o.inner_generations, "inner-generations");
        give(o, min_modules, o.min_modules, "min-modules");
        give(o, max_modules, o.max_modules, "max-modules");
        give(o, controller, o.controller, "controller");
        give(o, seconds, o.seconds, "seconds");
        give(o, seed, o.seed, "seed");
        give(o, str(module_file), o.module_file, "module");
        give(o, threads, o.threads, "threads");
        give(o, engine, o.engine, "engine");
        if (time_limit && !(*time_limit > 0))
          throw ubot::InputError("time_limit " + std::to_string(*time_limit) + ": allowed > 0 (wall-clock seconds)");
        std::unique_ptr<ubot::Coevolution> co;
        runInterruptibly([&](const std::atomic<bool>& stop) {
          co = std::make_unique<ubot::Coevolution>(o);
          const auto start = std::chrono::steady_clock::now();
          co->evolve([&] {
            return stop.load() ||
                   (time_limit && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                                      *time_limit);
          });
        });
        return summary(*co);
      },
      py::kw_only(), py::arg("out") = py::none(), py::arg("resume") = py::none(),
      py::arg("generations") = py::none(), py::arg("population") = py::none(), py::arg("offspring") = py::none(),
      py::arg("particles") = py::none(), py::arg("inner_generations") = py::none(),
      py::arg("min_modules") = py::none(), py::arg("max_modules") = py::none(), py::arg("controller") = py::none(),
      py::arg("seconds") = py::none(), py::arg("seed") = py::none(), py::arg("module_file") = py::none(),
      py::arg("threads") = py::none(), py::arg("time_limit") = py::none(), py::arg("engine") = py::none(), kDoc);
}

}  // namespace ubot_python
