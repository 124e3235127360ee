#include "bench_worms.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "bench_case.hpp"
#include "engine/step.hpp"
#include "ubot/controller.hpp"

namespace bench {

namespace {
constexpr ubot::ControllerType kController = ubot::ControllerType::TwoJointWave;
}

const ubot::Robot& worm(int modules) {
  static std::mutex lock;
  static std::map<int, ubot::Robot> built;
  const std::lock_guard<std::mutex> guard(lock);
  auto it = built.find(modules);
  if (it == built.end()) {
    static const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
    it = built.emplace(modules, ubot::buildWorm(d, modules)).first;
  }
  return it->second;
}

std::vector<double> wormGenes(const ubot::Robot& r, int batch) { return uniformGenes(kController, r, batch, 1); }

void setTargets(const ubot::Robot& r, const std::vector<double>& genes, engine::BatchState& s) {
  const std::size_t G = genes.size() / s.lanes;
  std::vector<double> t(r.model.numJoints());
  for (int l = 0; l < s.lanes; ++l) {
    ubot::controllerTargets(kController, r, genes.data() + l * G, s.time, t.data());
    for (int j = 0; j < r.model.numJoints(); ++j) s.target(j, l) = t[j];
  }
}

engine::BatchState warmBatch(const ubot::Robot& r, const std::vector<double>& genes, int batch, double seconds,
                             int threads) {
  engine::BatchState s(r.model, batch, threads);
  for (int l = 0; l < batch; ++l) s.set(r.model, l, r.rest);
  for (long k = std::lround(seconds / r.model.options.dt); k > 0; --k) {
    setTargets(r, genes, s);
    engine::step(r.model, s);
  }
  return s;
}

}  // namespace bench
