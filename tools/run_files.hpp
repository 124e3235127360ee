#pragma once
// The files one run of an experiment writes in its directory, and their
// contents: the saved state (everything needed to resume), the per-generation
// table and the result list, both CSV made from the state alone so that they
// always agree with it.
#include <cstddef>
#include <string>
#include <vector>

#include "search/individual.hpp"
#include "search/run.hpp"
#include "ubot/controller.hpp"

namespace tools {

inline constexpr long kMaxRuns = 1000;  // run-000 .. run-999

struct RunFiles {
  std::string state, generations, results;
};
// Paths in dir ("" for bare names): run-007-state.json, run-007-generations.csv, run-007-results.csv.
RunFiles runFiles(const std::string& dir, std::size_t run);

// Shortest text that reads back as the same double ("nan", "inf", "-inf" for the specials).
std::string exactNumber(double x);

// generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed
std::string generationsCsv(const std::vector<ubot::search::GenerationRecord>& history);

// The run's result list, best objective first (stable): BSB-PSO the archive;
// OB-PSO and SPSO the final personal bests; the hybrid both (the archive is
// frozen in its objective phase). Failed and duplicate (same id) entries left out.
std::vector<ubot::search::Individual> resultList(const ubot::search::SearchRun& run);

// rank,id,generation,objective,<gene names>,b1..bD
std::string resultsCsv(const std::vector<ubot::search::Individual>& results,
                       const std::vector<ubot::GeneRange>& genes, std::size_t behaviour_dim,
                       std::size_t particles);

// Writes the state, then the two tables, each atomically.
void saveRun(const RunFiles& files, const ubot::search::SearchRun& run, const std::vector<ubot::GeneRange>& genes,
             std::size_t behaviour_dim);
// The two tables only (on resume, in case a kill fell between state and tables).
void writeTables(const RunFiles& files, const ubot::search::SearchRun& run, const std::vector<ubot::GeneRange>& genes,
                 std::size_t behaviour_dim);

}  // namespace tools
