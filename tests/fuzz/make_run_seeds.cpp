// Writes seed inputs for fuzz_run_files into the folder given: for each
// algorithm, a run of FuzzProblem after 2 of 3 generations and after all 3,
// as the state, generations table and archive table that an experiment keeps.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_problem.hpp"
#include "search/config.hpp"
#include "search/run.hpp"
#include "search/run_files.hpp"

int main(int argc, char** argv) {
  using namespace ubot::search;
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_run_seeds DIR\n");
    return 2;
  }
  const TableLayout layout{{"g1", "g2", "g3"}, 2, {}};
  const Algorithm algorithms[] = {Algorithm::ob_pso, Algorithm::bsb_pso, Algorithm::spso, Algorithm::hybrid};
  const char* names[] = {"ob-pso", "bsb-pso", "spso", "hybrid"};
  for (int a = 0; a < 4; ++a) {
    Config c;
    c.algorithm = algorithms[a];
    c.seed = 7;
    c.generations = 3;
    c.pso.particles = 4;
    c.hybrid.novelty_generations = 2;
    c.hybrid.objective_generations = 1;
    ubot::fuzz::FuzzProblem problem;
    SearchRun run(c, problem);
    for (int g = 1; !run.done(); ++g) {
      run.step();
      if (g < 2) continue;
      const std::string sep = ubot::fuzz::kPartSeparator;
      std::ofstream(std::string(argv[1]) + "/" + names[a] + "-" + std::to_string(g)) <<
          run.save(SearchRun::StateScope::tail).dump() << sep << generationsCsv(run.history()) << sep
          << archiveCsv(run.archive().entries(), layout);
    }
  }
  return 0;
}
