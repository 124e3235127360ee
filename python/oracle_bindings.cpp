// ubot.Oracle: the fitness oracle from names, its gene ranges, and evaluate()
// as NumPy arrays, with the GIL released while the episodes run.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>

#include "bindings.hpp"
#include "gene_arrays.hpp"
#include "thread_limit.hpp"
#include "ubot/named_oracle.hpp"
#include "ubot/precision.hpp"

namespace ubot_python {
namespace {

// One batch's records as arrays, robot i in row i.
struct Evaluation {
  py::array_t<double> cog;            // (n, samples, 2)
  py::list behaviours;                // behaviour k as (n, len_k), k = 1..4
  py::array_t<double> distance;       // (n,)
  py::array_t<bool> failed;           // (n,)
  py::array_t<double> failed_time;    // (n,), -1 when not failed
  py::array_t<double> mean_contacts;  // (n,)
};

Evaluation toArrays(const std::vector<ubot::BehaviourRecord>& records, int samples) {
  const py::ssize_t n = static_cast<py::ssize_t>(records.size());
  Evaluation e;
  e.cog = newArray({n, samples, 2});
  e.distance = newArray({n});
  e.failed = py::array_t<bool>(n);
  e.failed_time = newArray({n});
  e.mean_contacts = newArray({n});
  auto cog = e.cog.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const ubot::BehaviourRecord& r = records[i];
    if (static_cast<int>(r.cog.size()) != samples) throw std::logic_error("evaluate: a record of the wrong length");
    for (int k = 0; k < samples; ++k) {
      cog(i, k, 0) = r.cog[k].x;
      cog(i, k, 1) = r.cog[k].y;
    }
    e.distance.mutable_at(i) = r.distance;
    e.failed.mutable_at(i) = r.failed;
    e.failed_time.mutable_at(i) = r.failed_time;
    e.mean_contacts.mutable_at(i) = r.mean_contacts;
  }
  for (int b = 0; b < 4; ++b) {
    const py::ssize_t len = ubot::behaviourSize(b + 1, samples);
    py::array_t<double> a = newArray({n, len});
    auto out = a.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t k = 0; k < len; ++k) out(i, k) = records[i].behaviours[b][k];
    e.behaviours.append(a);
  }
  return e;
}

py::list geneRangeList(const ubot::FitnessOracle& o) {
  py::list out;
  for (const ubot::GeneRange& r : o.geneRanges()) out.append(py::make_tuple(r.name, r.lo, r.hi));
  return out;
}

constexpr const char* kOracleDoc = R"(The fitness oracle of one robot and controller (docs/api.md).

Oracle(robot, controller=None, module=None, seconds=None, precision="double", engine="ubot")
  robot       a catalogue name (worm-1 .. worm-32, snake-like, four-legged, ...) or a
              configuration file's path
  controller  "independent", "wave" or "two-joint-wave"; None: the robot's own
  module      the module description file; None: the one the command line uses
  seconds     episode length in s; None: the module file's (10)
  precision   the engine's lanes: "double", or "float" (twice the robots per SIMD
              register; its fidelity: ubot bench --fidelity)
  engine      the simulator: "ubot", or a reference engine ("mujoco", "bullet"; see
              ubot.engines()) to re-check a result with the same genes, servo law and
              COG samples: much slower, one simulation per robot
ValueError (ubot.InputError) names a bad choice and what is allowed.)";

constexpr const char* kEvaluateDoc = R"(Runs one episode per row of genes, all as one batch.

genes    (n, gene_count) float64, or gene_count values for n = 1; every gene within
         gene_ranges (ValueError naming the gene and its range otherwise)
threads  at most this many threads for the call; None: every core. The result's
         bits do not depend on it, on n, or on a row's position.
Returns an Evaluation of arrays, row i for genes[i]: cog (n, samples, 2), the COG's
(x, y) in m at t = 1, 2, ... s relative to t = 0; behaviours, a list of behaviour
1..4 as (n, 2 samples), (n, 2 samples), (n, 2), (n, 1); distance (n,) in m; failed
(n,) bool, the robot diverged (its record holds its last good state); failed_time
(n,) in s, -1 if not failed; mean_contacts (n,), contact points per step.
The GIL is released while the episodes run.)";

}  // namespace

py::class_<ubot::FitnessOracle> bindOracle(py::module_& m) {
  py::class_<Evaluation>(m, "Evaluation", "The records of one evaluate() call as NumPy arrays, robot i in row i.")
      .def_readonly("cog", &Evaluation::cog, "(n, samples, 2): COG (x, y) in m at t = 1, 2, ... s relative to t = 0")
      .def_readonly("behaviours", &Evaluation::behaviours, "[behaviour 1, 2, 3, 4], each (n, len_k)")
      .def_readonly("distance", &Evaluation::distance, "(n,): behaviour 4, m from the start after the episode")
      .def_readonly("failed", &Evaluation::failed, "(n,) bool: the robot diverged")
      .def_readonly("failed_time", &Evaluation::failed_time, "(n,): s when it diverged, -1 if not")
      .def_readonly("mean_contacts", &Evaluation::mean_contacts, "(n,): contact points per step")
      .def("__len__", [](const Evaluation& e) { return e.distance.size(); });

  py::class_<ubot::FitnessOracle> oracle(m, "Oracle", kOracleDoc);
  oracle
      .def(py::init([](const std::filesystem::path& robot, const std::optional<std::string>& controller,
                       const std::optional<std::filesystem::path>& module, std::optional<double> seconds,
                       const std::string& precision, const std::string& engine) {
             ubot::OracleChoice c;
             c.robot = robot.string();
             c.controller = controller.value_or("");
             c.module_file = module ? module->string() : "";
             c.seconds = seconds;
             c.precision = precision;
             c.engine = engine;
             return ubot::makeOracle(c);
           }),
           py::arg("robot"), py::arg("controller") = py::none(), py::arg("module") = py::none(),
           py::arg("seconds") = py::none(), py::arg("precision") = "double", py::arg("engine") = "ubot")
      .def_property_readonly("gene_ranges", &geneRangeList, "[(name, lower, upper)] per gene, in gene order")
      .def_property_readonly("gene_count", &ubot::FitnessOracle::geneCount)
      .def_property_readonly("engine", &ubot::FitnessOracle::engineName, "the simulator: 'ubot', 'mujoco' or 'bullet'")
      .def_property_readonly("robot", [](const ubot::FitnessOracle& o) { return o.robot().name; })
      .def_property_readonly("modules", [](const ubot::FitnessOracle& o) { return o.robot().modules; })
      .def_property_readonly("controller",
                             [](const ubot::FitnessOracle& o) { return ubot::controllerName(o.controller()); })
      .def_property_readonly("seconds", [](const ubot::FitnessOracle& o) { return o.settings().seconds; })
      .def_property_readonly("sample_period",
                             [](const ubot::FitnessOracle& o) { return o.settings().sample_period; })
      .def_property_readonly("samples", &ubot::FitnessOracle::samples, "COG samples per episode")
      .def_property_readonly("dt", [](const ubot::FitnessOracle& o) { return o.robot().model.options.dt; },
                             "time step in s")
      .def_property_readonly(
          "precision", [](const ubot::FitnessOracle& o) { return ubot::precisionName(o.robot().model.options.precision); },
          "the engine's lanes: double or float")
      .def(
          "evaluate",
          [](const ubot::FitnessOracle& o, const GeneArray& genes, std::optional<int> threads) {
            const GeneRows rows = geneRows(genes, o);
            const std::vector<ubot::BehaviourRecord> records =
                withoutGil(threads, [&] {
                  // The call has its arena's threads to itself: plan the batch for them.
                  return o.evaluate(rows.values, rows.count, tbb::this_task_arena::max_concurrency());
                });
            return toArrays(records, o.samples());
          },
          py::arg("genes"), py::arg("threads") = py::none(), kEvaluateDoc)
      .def("__repr__", [](const ubot::FitnessOracle& o) {
        return "ubot.Oracle('" + o.robot().name + "', controller='" + ubot::controllerName(o.controller()) +
               "', seconds=" + py::repr(py::float_(o.settings().seconds)).cast<std::string>() +
               (o.robot().model.options.precision == engine::Precision::Float ? ", precision='float'" : "") + ")";
      });
  return oracle;
}

}  // namespace ubot_python
