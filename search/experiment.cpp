#include "search/experiment.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <utility>
#include <stdexcept>

#include "search/file_io.hpp"
#include "search/json_integer.hpp"

namespace ubot::search {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

// Temporaries left by a kill: those of the runs evolved here (another rank's
// may be in the middle of a write) and, on rank 0, the others.
void removeStaleTemporaries(const std::string& dir, std::size_t runs, const RunShare& share) {
  std::error_code ec;
  for (std::size_t r = 0; r < runs; ++r)
    if (share.owns(r)) {
      const RunFiles f = runFiles(dir, r);
      for (const std::string* path : {&f.state, &f.generations, &f.results, &f.archive}) fs::remove(*path + ".tmp", ec);
    }
  if (share.rank != 0) return;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".tmp" && !entry.path().filename().string().starts_with("run-"))
      fs::remove(entry.path(), ec);
}

}  // namespace

Config ExperimentPlan::runConfig(std::size_t run) const {
  Config c = search;
  c.run = run;
  return c;
}

json experimentRecord(const ExperimentPlan& plan) {
  json runs = json::array();
  for (std::size_t r = 0; r < plan.runs; ++r) {
    const RunFiles f = runFiles("", r);
    json run = {{"run", r},
                    {"seed", plan.search.seed},
                    {"stream", plan.search.stream},
                    {"rng", plan.search.stream == 0
                                ? "mt19937_64 seeded with seed_seq{lo32(seed), hi32(seed), lo32(run), hi32(run)}"
                                : "mt19937_64 seeded with seed_seq{lo32(seed), hi32(seed), lo32(run), hi32(run), "
                                  "lo32(stream), hi32(stream)}"},
                    {"state", f.state},
                    {"generations", f.generations},
                    {"results", f.results}};
    if (usesArchiveTable(plan.search.algorithm)) run["archive"] = f.archive;
    runs.push_back(run);
  }
  json record = plan.description;
  record["format"] = kExperimentFormat;
  record["version"] = kExperimentVersion;
  record["search"] = configToJson(plan.search);
  record["generations_per_run"] = plan.totalGenerations();
  record["behaviour"]["dimension"] = plan.layout.behaviour_dim;
  record["descriptors"] = plan.layout.descriptor_names;
  record["runs"] = runs;
  return record;
}

void createExperimentDirectory(const std::string& dir, const ExperimentPlan& plan) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    bad("--out " + dir + ": cannot create the directory (" + (ec ? ec.message() : "a file is in the way") + ")");
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "experiment.json" || name.rfind("run-", 0) == 0)
      bad("--out " + dir + " already holds an experiment (" + name + "); continue it with --resume " + dir +
          " or choose another directory");
  }
  writeFileAtomically(dir + "/experiment.json", experimentRecord(plan).dump(2) + "\n");
}

json readExperimentRecord(const std::string& dir) {
  const std::string file = dir + "/experiment.json";
  if (!fs::exists(file)) bad("--resume " + dir + ": no experiment.json there; not a directory written by ubot evolve");
  json stored = readJsonFile(file, "--resume");
  if (!stored.is_object() || stored.value("format", "") != kExperimentFormat ||
      !stored.contains("version") || integerFromJson<int>(stored["version"]) != kExperimentVersion || !stored.contains("options"))
    bad(file + ": not an experiment of this ubot evolve (format '" + std::string(kExperimentFormat) + "', version " +
        std::to_string(kExperimentVersion) + ")");
  return stored;
}

void checkRecordMatches(const json& stored, const ExperimentPlan& plan, const std::string& file) {
  const json now = experimentRecord(plan);
  for (auto it = stored.begin(); it != stored.end(); ++it)
    if (!now.contains(it.key()) || now[it.key()] != it.value())
      bad(file + ": field '" + it.key() + "' differs from what its options give now (" +
          (now.contains(it.key()) ? now[it.key()].dump() : std::string("missing")) +
          "); was the module or robot file changed? Start a new experiment with --out");
  if (now.size() != stored.size()) bad(file + ": fields differ from what ubot evolve writes");
}

// One run: its problem (which the SearchRun points to) and the run itself.
struct ExperimentRunner::Slot {
  std::unique_ptr<Problem> problem;
  std::optional<SearchRun> run;
  RunFiles files;
};

ExperimentRunner::ExperimentRunner(ExperimentPlan plan, std::string dir, const ProblemFactory& factory, Mode mode,
                                   RunShare share)
    : plan_(std::move(plan)), dir_(std::move(dir)), share_(share) {
  if (share_.ranks == 0 || share_.rank >= share_.ranks)
    throw std::invalid_argument("run share: rank " + std::to_string(share_.rank) + " of " +
                                std::to_string(share_.ranks));
  for (std::size_t r = 0; r < plan_.runs; ++r) {
    auto slot = std::make_unique<Slot>();
    if (!share_.owns(r)) {  // another rank's: not read, not written
      slots_.push_back(std::move(slot));
      continue;
    }
    slot->problem = factory();
    slot->files = runFiles(dir_, r);
    const Config config = plan_.runConfig(r);
    if (mode == Mode::start || !fs::exists(slot->files.state)) {
      slot->run.emplace(config, *slot->problem);
    } else {
      const json state = readJsonFile(slot->files.state, "state");
      if (!state.is_object() || !state.contains("config") || state["config"] != configToJson(config))
        bad(slot->files.state + ": saved by another experiment (its search configuration differs from experiment.json)");
      // The state holds the last generation record; the earlier ones are in
      // the generations table, which may hold one more or one fewer row. The
      // archive's entries are in its table, which may hold more.
      const bool qd = config.algorithm == Algorithm::map_elites;
      std::vector<GenerationRecord> earlier;
      if (fs::exists(slot->files.generations))
        earlier = generationsFromCsv(readWholeFile(slot->files.generations, "generations table"),
                                     slot->files.generations, qd);
      std::vector<Individual> archived;
      if (usesArchiveTable(config.algorithm) && fs::exists(slot->files.archive)) {
        const std::string table = readWholeFile(slot->files.archive, "archive table");
        archived = qd ? eliteLogFromCsv(table, slot->files.archive, plan_.layout)
                      : archiveFromCsv(table, slot->files.archive, plan_.layout);
      }
      // A table shorter than its state needs was cut or damaged: name it.
      const auto expectRows = [&](const std::string& file, std::size_t rows, const json& needed, const char* what) {
        if (needed.is_number_unsigned() && rows < needed.get<std::size_t>())
          bad(file + ": holds " + std::to_string(rows) + " " + what + " but its state " + slot->files.state +
              " follows " + needed.dump() + " (the table was cut short or damaged)");
      };
      expectRows(slot->files.generations, earlier.size(), state.value("history_from", json()), "generations");
      const char* entries = qd ? "grid" : "archive";  // the state's object that the archive table continues
      if (usesArchiveTable(config.algorithm) && state.contains(entries) && state[entries].is_object())
        expectRows(slot->files.archive, archived.size(), state[entries].value("entries_from", json()),
                   "archive entries");
      try {
        slot->run.emplace(SearchRun::restore(state, *slot->problem, earlier, archived));
      } catch (const std::invalid_argument& err) {
        bad(slot->files.state + ": " + err.what());
      }
      // A result list is written once, whole; one that is not the list its
      // state gives was damaged or edited afterwards.
      if (slot->run->done() && fs::exists(slot->files.results) &&
          readWholeFile(slot->files.results, "result list") !=
              resultsCsv(resultList(*slot->run), plan_.layout, config.pso.particles))
        bad(slot->files.results + ": not the result list its run's state gives (damaged or edited?); move it away "
                                  "and resume to write it again from the state");
    }
    slots_.push_back(std::move(slot));
  }
  // Only once every run has been read: rewrite the tables whole from the
  // restored runs, so they hold exactly their rows and a finished run has its
  // result list. A refused resume leaves every file as it was.
  if (mode == Mode::resume) {
    removeStaleTemporaries(dir_, plan_.runs, share_);
    for (const auto& slot : slots_)
      if (slot->run && fs::exists(slot->files.state)) writeTables(slot->files, *slot->run, plan_.layout);
  }
}

ExperimentRunner::~ExperimentRunner() = default;
ExperimentRunner::ExperimentRunner(ExperimentRunner&&) noexcept = default;

std::size_t ExperimentRunner::generationsDone() const {
  std::size_t done = 0;
  for (const auto& s : slots_)
    if (s->run) done += s->run->generation();
  return done;
}

std::vector<RunOutcome> ExperimentRunner::outcomes() const {
  std::vector<RunOutcome> out;
  for (const auto& s : slots_) {
    RunOutcome o;
    if (!s->run) {
      o.here = false;
      out.push_back(o);
      continue;
    }
    o.generations = s->run->generation();
    o.done = s->run->done();
    if (!s->run->best().empty()) o.best = s->run->best().objective;
    out.push_back(o);
  }
  return out;
}

bool ExperimentRunner::owns(std::size_t r) const { return slots_.at(r)->run.has_value(); }

const SearchRun& ExperimentRunner::run(std::size_t r) const {
  if (!owns(r)) throw std::logic_error("run " + std::to_string(r) + " is another rank's");
  return *slots_.at(r)->run;
}

bool ExperimentRunner::runDone(std::size_t r) const { return !owns(r) || slots_.at(r)->run->done(); }

void ExperimentRunner::advanceRun(std::size_t r) {
  if (!owns(r)) throw std::logic_error("run " + std::to_string(r) + " is another rank's");
  Slot& slot = *slots_.at(r);
  slot.run->step();
  saveRun(slot.files, *slot.run, plan_.layout);
}

void ExperimentRunner::advanceRuns(std::span<const std::size_t> runs) {
  if (runs.size() == 1) return advanceRun(runs[0]);
  std::vector<double> genes;
  std::size_t n = 0;
  for (const std::size_t r : runs) {
    if (!owns(r)) throw std::logic_error("run " + std::to_string(r) + " is another rank's");
    const SearchRun& run = *slots_.at(r)->run;
    if (run.done()) throw std::logic_error("run " + std::to_string(r) + " has finished");
    genes.insert(genes.end(), run.positions().begin(), run.positions().end());
    n += run.particles();
  }
  std::vector<EvalResult> results(n);
  slots_.at(runs[0])->problem->evaluate(genes, n, results);
  std::size_t first = 0;
  for (const std::size_t r : runs) {
    Slot& slot = *slots_[r];
    const std::size_t k = slot.run->particles();
    slot.run->tell(std::span<EvalResult>(results).subspan(first, k));
    first += k;
    saveRun(slot.files, *slot.run, plan_.layout);
  }
}

void ExperimentRunner::evolve(std::size_t concurrent, const ExperimentHooks& hooks, std::size_t pool) {
  PoolHooks pool_hooks;
  if (hooks.generation_saved)
    pool_hooks.generation_saved = [&](std::size_t, std::size_t run, double best) { hooks.generation_saved(run, best); };
  pool_hooks.stop_requested = hooks.stop_requested;
  evolveTogether({this}, concurrent, pool_hooks, pool);
}

void evolveTogether(const std::vector<ExperimentRunner*>& experiments, std::size_t concurrent,
                    const PoolHooks& hooks, std::size_t pool) {
  // A job: up to `pool` unfinished runs of one experiment, evolved in lockstep.
  struct Job {
    std::size_t experiment;
    std::vector<std::size_t> runs;
  };
  std::vector<Job> jobs;
  pool = std::max<std::size_t>(1, pool);
  for (std::size_t e = 0; e < experiments.size(); ++e)
    for (std::size_t r = 0; r < experiments[e]->plan().runs; ++r) {
      if (experiments[e]->runDone(r)) continue;
      if (jobs.empty() || jobs.back().experiment != e || jobs.back().runs.size() == pool) jobs.push_back({e, {}});
      jobs.back().runs.push_back(r);
    }
  if (jobs.empty()) return;
  const int workers = static_cast<int>(std::max<std::size_t>(1, std::min(concurrent, jobs.size())));
  const auto stopRequested = [&] { return hooks.stop_requested && hooks.stop_requested(); };
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  // `workers` workers, each taking the next unfinished run.
  tbb::parallel_for(
      tbb::blocked_range<int>(0, workers, 1),
      [&](const tbb::blocked_range<int>& range) {
        for (int w = range.begin(); w != range.end(); ++w) {
          try {
            for (std::size_t j = next++; j < jobs.size(); j = next++) {
              const std::size_t e = jobs[j].experiment;
              ExperimentRunner& experiment = *experiments[e];
              std::vector<std::size_t> left = jobs[j].runs;
              while (!left.empty() && !stop && !stopRequested()) {
                experiment.advanceRuns(left);
                if (hooks.generation_saved)
                  for (const std::size_t r : left) hooks.generation_saved(e, r, experiment.run(r).best().objective);
                std::erase_if(left, [&](std::size_t r) { return experiment.runDone(r); });
              }
            }
          } catch (...) {
            stop = true;
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
          }
        }
      },
      tbb::simple_partitioner());
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ubot::search
