#include "search/run_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <string_view>
#include <system_error>

#include "search/file_io.hpp"

namespace ubot::search {

RunFiles runFiles(const std::string& dir, std::size_t run) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "run-%03zu-", run);
  const std::string base = (dir.empty() ? std::string() : dir + "/") + stem;
  return {base + "state.json", base + "generations.csv", base + "results.csv", base + "archive.csv"};
}

std::string exactNumber(double x) {
  if (!std::isfinite(x)) return "";
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, x);
  return std::string(text, end);
}

namespace {

constexpr const char* kGenerationsHeader =
    "generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed";
constexpr const char* kQualityDiversityColumns = ",filled,coverage,qd_score";

std::string generationsHeader(bool quality_diversity) {
  return std::string(kGenerationsHeader) + (quality_diversity ? kQualityDiversityColumns : "");
}

std::string generationRow(const GenerationRecord& r, bool quality_diversity) {
  std::string row = std::to_string(r.generation) + ',' + std::to_string(r.evaluations) + ',' +
                    exactNumber(r.best_objective) + ',' + std::to_string(r.archive_size) + ',' +
                    exactNumber(r.mean_sparseness) + ',' + exactNumber(r.threshold) + ',' +
                    std::to_string(r.species) + ',' + std::to_string(r.failed);
  if (quality_diversity)
    row += ',' + std::to_string(r.filled) + ',' + exactNumber(r.coverage) + ',' + exactNumber(r.qd_score);
  return row + '\n';
}

bool qualityDiversity(const SearchRun& run) { return run.config().algorithm == Algorithm::map_elites; }

template <class T>
T parseField(std::string_view text, const std::string& path, std::size_t line) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw InputError(path + ":" + std::to_string(line) + ": '" + std::string(text) + "' is not a number");
  return value;
}

// A number or, from an empty cell, `missing` (see exactNumber).
double parseNumberOr(std::string_view text, double missing, const std::string& path, std::size_t line) {
  return text.empty() ? missing : parseField<double>(text, path, line);
}

// Calls row(fields, line) for every whole line after the header, which must
// read `header`; a last line without its newline (cut short by a kill during
// its append) is left out.
template <class Row>
void forEachRow(const std::string& csv, const std::string& path, std::string_view header, const char* what, Row row) {
  std::size_t start = 0;
  std::vector<std::string_view> f;
  for (std::size_t line = 1;; ++line) {
    const std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) break;
    const std::string_view text(csv.data() + start, end - start);
    start = end + 1;
    if (line == 1) {
      if (text != header) throw InputError(path + ": not the " + what + " this run writes (its header differs)");
      continue;
    }
    f.clear();
    std::size_t from = 0;
    for (std::size_t comma; (comma = text.find(',', from)) != std::string_view::npos; from = comma + 1)
      f.push_back(text.substr(from, comma - from));
    f.push_back(text.substr(from));
    row(f, line);
  }
}

std::string archiveHeader(const TableLayout& layout) {
  std::string header = "id,objective";
  for (const std::string& name : layout.gene_names) header += ',' + name;
  for (std::size_t k = 1; k <= layout.behaviour_dim; ++k) header += ",b" + std::to_string(k);
  for (const std::string& name : layout.descriptor_names) header += ',' + name;
  return header;
}

std::string archiveRow(const Individual& ind) {
  std::string row = std::to_string(ind.id) + ',' + exactNumber(ind.objective);
  for (double x : ind.genes) row += ',' + exactNumber(x);
  for (double x : ind.behaviour) row += ',' + exactNumber(x);
  for (double x : ind.descriptors) row += ',' + exactNumber(x);
  return row + '\n';
}

std::string eliteRow(std::size_t cell, const Individual& ind) { return std::to_string(cell) + ',' + archiveRow(ind); }

// The rows of the log of elites from entry `from` on.
std::string eliteRows(const EliteGrid& grid, std::size_t from) {
  std::string rows;
  for (std::size_t i = from; i < grid.log().size(); ++i) rows += eliteRow(grid.logCell(i), grid.log()[i]);
  return rows;
}

}  // namespace

std::string generationsCsv(const std::vector<GenerationRecord>& history, bool quality_diversity) {
  std::string csv = generationsHeader(quality_diversity) + '\n';
  for (const GenerationRecord& r : history) csv += generationRow(r, quality_diversity);
  return csv;
}

std::vector<GenerationRecord> generationsFromCsv(const std::string& csv, const std::string& path,
                                                 bool quality_diversity) {
  std::vector<GenerationRecord> records;
  const std::size_t fields = quality_diversity ? 11 : 8;
  forEachRow(csv, path, generationsHeader(quality_diversity), "generations table", [&](const auto& f,
                                                                                        std::size_t line) {
    if (f.size() != fields)
      throw InputError(path + ":" + std::to_string(line) + ": expected " + std::to_string(fields) + " fields");
    GenerationRecord r;
    r.generation = parseField<std::size_t>(f[0], path, line);
    r.evaluations = parseField<std::uint64_t>(f[1], path, line);
    r.best_objective = parseNumberOr(f[2], -std::numeric_limits<double>::infinity(), path, line);
    r.archive_size = parseField<std::size_t>(f[3], path, line);
    r.mean_sparseness = parseNumberOr(f[4], std::numeric_limits<double>::quiet_NaN(), path, line);
    r.threshold = parseNumberOr(f[5], std::numeric_limits<double>::quiet_NaN(), path, line);
    r.species = parseField<std::size_t>(f[6], path, line);
    r.failed = parseField<std::size_t>(f[7], path, line);
    if (quality_diversity) {
      r.filled = parseField<std::size_t>(f[8], path, line);
      r.coverage = parseField<double>(f[9], path, line);
      r.qd_score = parseField<double>(f[10], path, line);
    }
    records.push_back(r);
  });
  return records;
}

std::string archiveCsv(std::span<const Individual> entries, const TableLayout& layout) {
  std::string csv = archiveHeader(layout) + '\n';
  for (const Individual& ind : entries) csv += archiveRow(ind);
  return csv;
}

namespace {

// The archive table's rows; with `cells`, each after a leading cell column.
std::vector<Individual> entriesFromCsv(const std::string& csv, const std::string& path, const TableLayout& layout,
                                       bool cells) {
  const std::size_t genes = layout.gene_names.size(), dim = layout.behaviour_dim;
  const std::size_t first = cells ? 1 : 0;
  const std::size_t fields = first + 2 + genes + dim + layout.descriptor_names.size();
  std::vector<Individual> entries;
  const std::string header = (cells ? "cell," : "") + archiveHeader(layout);
  forEachRow(csv, path, header, "archive table", [&](const auto& f, std::size_t line) {
    if (f.size() != fields)
      throw InputError(path + ":" + std::to_string(line) + ": expected " + std::to_string(fields) + " fields");
    if (cells) (void)parseField<std::size_t>(f[0], path, line);
    Individual ind;
    ind.id = parseField<std::uint64_t>(f[first], path, line);
    ind.objective = parseField<double>(f[first + 1], path, line);
    ind.failed = false;
    std::vector<double>* parts[] = {&ind.genes, &ind.behaviour, &ind.descriptors};
    const std::size_t sizes[] = {genes, dim, layout.descriptor_names.size()};
    std::size_t c = first + 2;
    for (int p = 0; p < 3; ++p)
      for (std::size_t k = 0; k < sizes[p]; ++k) parts[p]->push_back(parseField<double>(f[c++], path, line));
    entries.push_back(std::move(ind));
  });
  return entries;
}

}  // namespace

std::vector<Individual> archiveFromCsv(const std::string& csv, const std::string& path, const TableLayout& layout) {
  return entriesFromCsv(csv, path, layout, false);
}

std::string eliteLogCsv(const EliteGrid& grid, const TableLayout& layout) {
  return "cell," + archiveHeader(layout) + '\n' + eliteRows(grid, 0);
}

std::vector<Individual> eliteLogFromCsv(const std::string& csv, const std::string& path, const TableLayout& layout) {
  return entriesFromCsv(csv, path, layout, true);
}

std::vector<Individual> resultList(const SearchRun& run) {
  std::vector<Individual> list;
  const Algorithm a = run.config().algorithm;
  if (a == Algorithm::bsb_pso || a == Algorithm::hybrid)
    list = run.archive().entries();
  if (a == Algorithm::map_elites)
    list = run.grid().byObjective();
  else if (a != Algorithm::bsb_pso)
    list.insert(list.end(), run.swarm().pbest.begin(), run.swarm().pbest.end());
  list.push_back(run.best());  // the archive may have passed it over
  std::set<std::uint64_t> seen;
  std::vector<Individual> kept;
  for (Individual& ind : list)
    if (!ind.empty() && !ind.failed && seen.insert(ind.id).second) kept.push_back(std::move(ind));
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Individual& x, const Individual& y) { return x.objective > y.objective; });
  return kept;
}

std::string resultsCsv(const std::vector<Individual>& results, const TableLayout& layout, std::size_t particles) {
  std::string csv = "rank,id,generation,objective";
  for (const std::string& name : layout.gene_names) csv += ',' + name;
  for (std::size_t k = 1; k <= layout.behaviour_dim; ++k) csv += ",b" + std::to_string(k);
  for (const std::string& name : layout.descriptor_names) csv += ',' + name;
  csv += '\n';
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Individual& ind = results[i];
    // Ids are given out in order, `particles` per generation.
    csv += std::to_string(i + 1) + ',' + std::to_string(ind.id) + ',' + std::to_string((ind.id - 1) / particles) +
           ',' + exactNumber(ind.objective);
    for (double x : ind.genes) csv += ',' + exactNumber(x);
    for (double x : ind.behaviour) csv += ',' + exactNumber(x);
    for (double x : ind.descriptors) csv += ',' + exactNumber(x);
    csv += '\n';
  }
  return csv;
}

void writeTables(const RunFiles& files, const SearchRun& run, const TableLayout& layout) {
  writeFileIfChanged(files.generations, generationsCsv(run.history(), qualityDiversity(run)));
  if (usesNovelty(run.config().algorithm)) writeFileIfChanged(files.archive, archiveCsv(run.archive().entries(), layout));
  if (qualityDiversity(run)) writeFileIfChanged(files.archive, eliteLogCsv(run.grid(), layout));
  if (run.done())
    writeFileIfChanged(files.results, resultsCsv(resultList(run), layout, run.config().pso.particles));
}

void saveRun(const RunFiles& files, const SearchRun& run, const TableLayout& layout) {
  const std::vector<GenerationRecord>& history = run.history();
  const bool first = history.size() == 1;
  const bool qd = qualityDiversity(run);
  if (usesNovelty(run.config().algorithm)) {
    const std::vector<Individual>& entries = run.archive().entries();
    if (first) {
      writeFileAtomically(files.archive, archiveCsv(entries, layout));
    } else {
      std::string rows;  // this generation's additions
      for (std::size_t i = history[history.size() - 2].archive_size; i < entries.size(); ++i)
        rows += archiveRow(entries[i]);
      if (!rows.empty()) appendToFile(files.archive, rows);
    }
  } else if (qd) {
    if (first) {
      writeFileAtomically(files.archive, eliteLogCsv(run.grid(), layout));
    } else {
      const std::string rows = eliteRows(run.grid(), history[history.size() - 2].archive_size);
      if (!rows.empty()) appendToFile(files.archive, rows);
    }
  }
  writeFileAtomically(files.state, run.save(SearchRun::StateScope::tail).dump() + "\n");
  // Before the last row: a generations table that is complete implies a result list.
  if (run.done())
    writeFileAtomically(files.results, resultsCsv(resultList(run), layout, run.config().pso.particles));
  if (first)
    writeFileAtomically(files.generations, generationsCsv(history, qd));
  else
    appendToFile(files.generations, generationRow(history.back(), qd));
}

}  // namespace ubot::search
