#pragma once
// The files one run of an experiment writes in its directory, and their
// contents: the saved state, the per-generation table and the novelty
// archive's table (together everything needed to resume), and the result
// list of a finished run; the CSV tables hold exact numbers.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "search/individual.hpp"
#include "search/run.hpp"

namespace ubot::search {

inline constexpr std::size_t kMaxRuns = 1000;  // run-000 .. run-999

struct RunFiles {
  std::string state, generations, results, archive;
};
// Paths in dir ("" for bare names): run-007-state.json, run-007-generations.csv,
// run-007-results.csv, run-007-archive.csv (bsb-pso, the hybrid and
// map-elites only: usesArchiveTable).
RunFiles runFiles(const std::string& dir, std::size_t run);

// Shortest text that reads back as the same double; empty for NaN and the
// infinities (no value: a generation in which every individual failed), so
// that no table holds a non-finite number.
std::string exactNumber(double x);

// What a run's tables need besides the run: column names and sizes.
struct TableLayout {
  std::vector<std::string> gene_names;
  std::size_t behaviour_dim = 0;
  std::vector<std::string> descriptor_names;  // Problem::descriptorNames()
};

// generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed
// and, with quality_diversity (MAP-Elites), filled,coverage,qd_score.
std::string generationsCsv(const std::vector<GenerationRecord>& history, bool quality_diversity = false);
// The records of a generations table, read back exactly; whole lines only, so
// a row cut short by a kill during its append is left out. InputError naming
// the file when a whole line is malformed.
std::vector<GenerationRecord> generationsFromCsv(const std::string& csv, const std::string& path,
                                                 bool quality_diversity = false);

// The novelty archive in arrival order, one appended row per entry, exact:
// id,objective,<gene names>,b1..bD,<descriptor names>. Read back whole lines
// only (a row cut short by a kill is left out); InputError naming the file
// when a whole line is malformed.
std::string archiveCsv(std::span<const Individual> entries, const TableLayout& layout);
std::vector<Individual> archiveFromCsv(const std::string& csv, const std::string& path, const TableLayout& layout);

// MAP-Elites' log of elites in arrival order, one appended row per elite that
// entered the grid, exact: cell,id,objective,<gene names>,b1..bD,<descriptor
// names>. The grid is the last row of each cell. Read back as archiveFromCsv
// (the cells are recomputed from the behaviours when the grid is rebuilt).
std::string eliteLogCsv(const EliteGrid& grid, const TableLayout& layout);
std::vector<Individual> eliteLogFromCsv(const std::string& csv, const std::string& path, const TableLayout& layout);

// The run's result list, best objective first (stable): BSB-PSO the archive;
// OB-PSO and SPSO the final personal bests; the hybrid both (the archive is
// frozen in its objective phase); MAP-Elites the grid's elites; and always
// the best individual ever evaluated. Failed and duplicate (same id) entries
// left out.
std::vector<Individual> resultList(const SearchRun& run);


// rank,id,generation,objective,<gene names>,b1..bD,<descriptor names>
std::string resultsCsv(const std::vector<Individual>& results, const TableLayout& layout, std::size_t particles);

// After a generation, in this order: appends the generation's archive
// additions to the archive table (bsb-pso, hybrid; map-elites: its elites
// that entered the grid), writes the state
// (StateScope::tail) atomically, when the run is done writes the result
// list atomically, and appends the generation record to the generations
// table (so a complete table implies a result list). Each append is fsynced and the tables are created with their
// first generation, so the cost of a save does not grow with the
// generations. After a kill the archive table holds at least the state's
// entries and the generations table the state's generations or one fewer.
void saveRun(const RunFiles& files, const SearchRun& run, const TableLayout& layout);
// The tables whole, from the run: generations, archive, and the result list
// once the run is done (on resume: the tables then hold exactly the restored
// run's rows). A file that already holds its content is not written.
void writeTables(const RunFiles& files, const SearchRun& run, const TableLayout& layout);

}  // namespace ubot::search
