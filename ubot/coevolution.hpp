#pragma once
// `ubot coevolve` as a library: co-evolution of configuration and control.
// An outer (mu + lambda) evolution over configuration genomes (tree, faces,
// turns, locomotive joints); each candidate's controller genes found by an
// inner OB-PSO run seeded with its parent's best genes; the candidate's
// fitness is the best distance that run reached. Every generation saved, so
// that a killed run resumes bit-identically (docs/coevolution.md). Prints
// nothing.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "search/random.hpp"
#include "ubot/configuration_genome.hpp"
#include "ubot/configuration_mutation.hpp"
#include "ubot/episode.hpp"
#include "ubot/module_description.hpp"

namespace ubot {

struct CoevolveOptions {
  long generations = 20;        // offspring generations after the initial population (generation 0)
  long population = 6;          // mu: configurations kept
  long offspring = 6;           // lambda: children per generation
  long particles = 8;           // inner OB-PSO swarm: 8 fills one block of double lanes
  long inner_generations = 10;  // inner OB-PSO generations per candidate
  long min_modules = 4, max_modules = 12;
  std::string controller = "wave";  // wave or two-joint-wave
  double seconds = -1;              // episode length; < 0: the module file's
  std::uint64_t seed = 1;
  std::string module_file;  // "": the default module file
  std::string engine = "ubot";  // the simulator of every episode: ubot, or a reference engine (mujoco, bullet)
  std::string out, resume;  // a new run's directory, or one to continue
  int threads = 0;          // 0: every core; results do not depend on it
  // Names of the options given (as coevolution.json's "options" keys): on
  // resume each must agree with the stored run.
  std::vector<std::string> given;
};

// One evaluated configuration.
struct Candidate {
  std::uint64_t id = 0;      // 1, 2, ... in the order drawn
  std::uint64_t parent = 0;  // 0: drawn at random
  std::size_t generation = 0;
  std::string op;            // random, add-module, remove-leaf, redock, locomotion
  ConfigurationGenome genome;
  std::vector<double> genes;  // the best controller genes found
  double distance = 0;        // their distance (m); -inf when every episode failed
};

// What the search of one configuration's control gives.
struct ControlResult {
  std::vector<double> genes;
  double distance = 0;
  std::uint64_t episodes = 0;
};
// Finds controller genes for a checked configuration; `inherited` (empty or
// the parent's best genes) seeds it; `id` the candidate's number, its seed.
// Called from several threads at once.
using ControlSearch =
    std::function<ControlResult(const Configuration& c, const std::vector<double>& inherited, std::uint64_t id)>;

struct CoevolutionGeneration {
  std::size_t generation = 0;
  std::size_t evaluated = 0, rejected = 0;
  std::uint64_t episodes = 0;  // so far
  Candidate best;              // best so far
};

class Coevolution {
 public:
  // Opens options.resume (checked against the options given again) or
  // starts options.out. InputError for bad options or files. `search`
  // replaces the inner OB-PSO (tests); the files are then not resumable by
  // the command line.
  explicit Coevolution(const CoevolveOptions& options, ControlSearch search = {});
  ~Coevolution();

  const CoevolveOptions& options() const { return options_; }  // resolved
  const std::string& dir() const { return dir_; }
  const std::vector<std::string>& geneNames() const { return gene_names_; }
  std::size_t generationsDone() const { return next_generation_; }
  std::size_t totalGenerations() const { return static_cast<std::size_t>(options_.generations) + 1; }
  bool done() const { return next_generation_ >= totalGenerations(); }
  int threads() const { return threads_; }
  const std::vector<Candidate>& population() const { return population_; }  // best first
  const std::vector<CoevolutionGeneration>& history() const { return history_; }

  // Evolves and saves one generation; false when done.
  bool step();
  // Generations until done, or until stop() says so after a saved generation.
  void evolve(const std::function<bool()>& stop = {},
              const std::function<void(const CoevolutionGeneration&)>& saved = {});

 private:
  std::vector<Candidate> evaluate(std::vector<Candidate> drawn) const;
  void save(const std::vector<Candidate>& evaluated, const std::vector<bool>& kept) const;
  void restore();

  CoevolveOptions options_;
  ModuleDescription module_;
  std::string module_hash_;
  ControllerType controller_ = ControllerType::Wave;
  EpisodeSettings settings_;
  ValidityRule rule_;
  std::vector<std::string> gene_names_;
  ControlSearch search_;
  std::string dir_;
  int threads_ = 1;
  search::Rng rng_;
  std::size_t next_generation_ = 0;
  std::uint64_t next_id_ = 1;
  std::uint64_t episodes_ = 0;
  std::vector<Candidate> population_;
  std::vector<CoevolutionGeneration> history_;
};

// The inner search: OB-PSO of `particles` x `generations` on the
// configuration's fitness oracle in `engine` (episode_engine.hpp), run `id`
// of the coevolution's seed, its particle 0 placed on the inherited genes.
ControlSearch psoControlSearch(const ModuleDescription& d, ControllerType controller, EpisodeSettings settings,
                               std::uint64_t seed, long particles, long generations,
                               const std::string& engine = "ubot");

// The configuration of a candidate, named coevolved-<id>, as co-evolution
// writes and simulates it.
Configuration candidateConfiguration(const Candidate& c, ControllerType controller);

}  // namespace ubot
