// Oracle.trajectory() and Oracle.classify(): a gait re-simulated at 50 Hz as
// arrays, and the locomotion pattern of each row (docs/patterns.md).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gene_arrays.hpp"
#include "thread_limit.hpp"
#include "ubot/patterns.hpp"
#include "ubot/trajectory.hpp"

namespace ubot_python {
namespace {

struct TrajectoryArrays {
  py::array_t<double> t;             // (samples,) s
  py::array_t<double> cog;           // (samples, 3) m, in W
  py::array_t<double> poses;         // (samples, boxes, 7): x, y, z, qw, qx, qy, qz
  py::array_t<double> half_extents;  // (boxes, 3) m, in the box frame
  py::list box_names;                // (boxes,)
  double ground_height = 0;          // m
};

TrajectoryArrays toArrays(const ubot::Trajectory& tr, const engine::Model& m) {
  const py::ssize_t S = static_cast<py::ssize_t>(tr.samples.size()), B = static_cast<py::ssize_t>(tr.half.size());
  TrajectoryArrays a;
  a.t = newArray({S});
  a.cog = newArray({S, 3});
  a.poses = newArray({S, B, 7});
  a.half_extents = newArray({B, 3});
  auto t = a.t.mutable_unchecked<1>();
  auto cog = a.cog.mutable_unchecked<2>();
  auto poses = a.poses.mutable_unchecked<3>();
  auto half = a.half_extents.mutable_unchecked<2>();
  for (py::ssize_t s = 0; s < S; ++s) {
    const ubot::TrajectorySample& k = tr.samples[s];
    t(s) = k.t;
    for (int c = 0; c < 3; ++c) cog(s, c) = k.cog[c];
    for (py::ssize_t b = 0; b < B; ++b) {
      const ubot::BoxPose& p = k.boxes[b];
      const double row[7] = {p.p.x(), p.p.y(), p.p.z(), p.q.w(), p.q.x(), p.q.y(), p.q.z()};
      for (int c = 0; c < 7; ++c) poses(s, b, c) = row[c];
    }
  }
  for (py::ssize_t b = 0; b < B; ++b) {
    for (int c = 0; c < 3; ++c) half(b, c) = tr.half[b][c];
    a.box_names.append(m.boxes[b].name);
  }
  a.ground_height = tr.ground_height;
  return a;
}

constexpr const char* kTrajectoryDoc = R"(Re-simulates one gait and returns every collision box's pose at 50 Hz.

genes  gene_count values (or a (1, gene_count) array)
Returns a Trajectory: t (S,) in s, at 0, 0.02, ... up to the episode's end;
cog (S, 3), the robot's centre of mass in the world frame, m; poses (S, B, 7),
box b's centre at sample s, columns x, y, z (m, world frame), qw, qx, qy, qz (its
orientation in the world frame, a unit quaternion); half_extents (B, 3), m;
box_names (B,); ground_height, m (the ground plane is z = ground_height).
B is the model's collision boxes, in its order. The GIL is released meanwhile.)";

constexpr const char* kClassifyDoc = R"(The locomotion pattern of each row of genes (docs/patterns.md).

genes    (n, gene_count) or gene_count values; threads as for evaluate()
Returns n names, each one of ubot.patterns(). Each row is re-simulated at 50 Hz
on its own, so its answer depends only on its genes. The GIL is released meanwhile.)";

}  // namespace

void bindGaits(py::module_& m, py::class_<ubot::FitnessOracle>& oracle) {
  py::class_<TrajectoryArrays>(m, "Trajectory", "A gait's box poses at 50 Hz as NumPy arrays (Oracle.trajectory).")
      .def_readonly("t", &TrajectoryArrays::t, "(S,) s")
      .def_readonly("cog", &TrajectoryArrays::cog, "(S, 3) robot COG in the world frame, m")
      .def_readonly("poses", &TrajectoryArrays::poses, "(S, B, 7): x, y, z (m), qw, qx, qy, qz of each box in W")
      .def_readonly("half_extents", &TrajectoryArrays::half_extents, "(B, 3) m, in the box frame")
      .def_readonly("box_names", &TrajectoryArrays::box_names, "(B,) box names")
      .def_readonly("ground_height", &TrajectoryArrays::ground_height, "m: the ground is z = ground_height");

  m.def("patterns", [] {
    std::vector<std::string> names;
    for (ubot::Pattern p : ubot::allPatterns()) names.push_back(ubot::patternName(p));
    return names;
  }, "The names Oracle.classify() answers with.");

  oracle
      .def(
          "trajectory",
          [](const ubot::FitnessOracle& o, const GeneArray& genes) {
            const GeneRows rows = geneRows(genes, o);
            if (rows.count != 1)
              throw py::value_error("trajectory: one row of genes, got " + std::to_string(rows.count));
            const ubot::Trajectory tr = withoutGil(std::nullopt, [&] {
              return ubot::sampleTrajectory(o.robot(), o.controller(), rows.values.data(), o.settings());
            });
            return toArrays(tr, o.robot().model);
          },
          py::arg("genes"), kTrajectoryDoc)
      .def(
          "classify",
          [](const ubot::FitnessOracle& o, const GeneArray& genes, std::optional<int> threads) {
            const GeneRows rows = geneRows(genes, o);
            const std::vector<ubot::GaitPattern> gaits =
                withoutGil(threads, [&] { return ubot::classifyGaits(o, rows.values, rows.count); });
            std::vector<std::string> names;
            for (const ubot::GaitPattern& g : gaits) names.push_back(ubot::patternName(g.pattern));
            return names;
          },
          py::arg("genes"), py::arg("threads") = py::none(), kClassifyDoc);
}

}  // namespace ubot_python
