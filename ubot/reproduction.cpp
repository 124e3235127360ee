#include "ubot/reproduction.hpp"

#include <tbb/global_control.h>

#include <filesystem>
#include <thread>

#include "search/file_io.hpp"

namespace ubot {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string moduleVariantPath(const std::string& dir, const std::string& variant) {
  return (fs::path(dir) / "modules" / (variant + ".json")).string();
}

Reproduction::Reproduction(const ReproduceOptions& options) {
  if (options.out.empty()) throw InputError("--out DIR is required");
  if (options.threads < 0 || options.threads > 1024)
    throw InputError("--threads " + std::to_string(options.threads) + ": allowed 1 .. 1024");
  grid_ = selectExperiments(readGrid(options.grid, options.scale), options.only);
  dir_ = fs::absolute(options.out).lexically_normal().string();
  threads_ = options.threads > 0 ? options.threads
                                 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / "modules", ec);
  if (ec) throw search::WriteError(dir_ + "/modules: cannot create: " + ec.message());
  if (options.share.rank == 0) {  // the other ranks open what rank 0 wrote
    search::writeFileIfChanged(dir_ + "/grid.json", search::readWholeFile(grid_.file, "grid"));
    for (const ModuleVariant& v : grid_.modules)
      search::writeFileIfChanged(moduleVariantPath(dir_, v.name), moduleVariantText(v, grid_.file));
  }
  search::RunShare share = options.share;  // runs spread over the ranks in the grid's order
  share.offset = 0;

  for (const GridExperiment& e : grid_.experiments) {
    EvolveOptions o = e.options;
    o.pool_runs = options.pool_runs;  // checked, and its default found, by Evolution
    if (!e.module_variant.empty()) o.module_file = moduleVariantPath(dir_, e.module_variant);
    const std::string folder = (fs::path(dir_) / e.name).string();
    if (fs::exists(fs::path(folder) / "experiment.json")) {
      o.resume = folder;
      o.given = {"robot", "algorithm", "behaviour", "particles", "generations", "runs", "seed"};
      if (!o.controller.empty()) o.given.push_back("controller");
      if (o.seconds >= 0) o.given.push_back("seconds");
      if (!o.module_file.empty()) o.given.push_back("module");
    } else {
      o.out = folder;
    }
    try {
      evolutions_.push_back(std::make_unique<Evolution>(o, share));
      share.offset += evolutions_.back()->experiment().plan.runs;
    } catch (const InputError& err) {
      throw InputError("experiment '" + e.name + "' (" + folder + "): " + err.what());
    }
  }
  // The pool of the first experiment (by default the one that fills whole blocks with its swarm).
  if (!evolutions_.empty()) pool_runs_ = static_cast<int>(evolutions_.front()->pooledRuns());
}

Reproduction::~Reproduction() = default;

std::string Reproduction::experimentDir(std::size_t i) const { return evolutions_.at(i)->dir(); }

std::size_t Reproduction::totalGenerations() const {
  std::size_t n = 0;
  for (const auto& e : evolutions_) n += e->totalGenerations();
  return n;
}

std::size_t Reproduction::generationsDone() const {
  std::size_t n = 0;
  for (const auto& e : evolutions_) n += e->generationsDone();
  return n;
}

std::size_t Reproduction::experimentsDone() const {
  std::size_t n = 0;
  for (const auto& e : evolutions_) n += e->generationsDone() == e->totalGenerations() ? 1 : 0;
  return n;
}

void Reproduction::evolve(const search::PoolHooks& hooks) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads_));
  std::vector<search::ExperimentRunner*> runners;
  for (auto& e : evolutions_) runners.push_back(&e->runner());
  // One worker per thread, each evolving a pool of runs as one batch.
  search::evolveTogether(runners, static_cast<std::size_t>(threads_), hooks, static_cast<std::size_t>(pool_runs_));
}

}  // namespace ubot
