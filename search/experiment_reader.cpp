#include "search/experiment_reader.hpp"

#include <charconv>
#include <filesystem>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "search/experiment.hpp"
#include "search/file_io.hpp"
#include "search/json_integer.hpp"
#include "search/run_files.hpp"

namespace ubot::search {
namespace {

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Csv readCsv(const std::string& path) {
  std::string text = readWholeFile(path, "stats:");
  // Whole lines only: a kill during an append may leave the last one cut short.
  if (!text.empty() && text.back() != '\n') text.erase(text.rfind('\n') + 1);
  std::istringstream in(text);
  Csv csv;
  std::string line;
  if (!std::getline(in, line)) bad(path + ": empty (expected a header line)");
  csv.header = splitCsvLine(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(splitCsvLine(line));
    if (csv.rows.back().size() != csv.header.size())
      bad(path + ": line " + std::to_string(csv.rows.size() + 1) + " has " + std::to_string(csv.rows.back().size()) +
          " cells, the header " + std::to_string(csv.header.size()));
  }
  return csv;
}

double number(const std::string& cell, const std::string& path, std::size_t line) {
  double x = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size())
    bad(path + ": line " + std::to_string(line) + ": '" + cell + "' is not a number");
  return x;
}

std::optional<std::size_t> findColumn(const Csv& csv, const std::string& name) {
  for (std::size_t c = 0; c < csv.header.size(); ++c)
    if (csv.header[c] == name) return c;
  return std::nullopt;
}

std::size_t column(const Csv& csv, const std::string& name, const std::string& path) {
  if (const std::optional<std::size_t> c = findColumn(csv, name)) return *c;
  bad(path + ": no column '" + name + "'");
}

}  // namespace

ExperimentSummary readExperiment(const std::string& dir, std::size_t top) {
  const std::string file = dir + "/experiment.json";
  if (!std::filesystem::exists(file)) bad(dir + ": no experiment.json; not a directory written by ubot evolve");
  ExperimentSummary s;
  s.dir = dir;
  std::size_t runs = 0;
  try {
    s.record = nlohmann::json::parse(readWholeFile(file, "stats:"));
    const nlohmann::json& j = s.record;
    if (j.value("format", "") != kExperimentFormat) bad(file + ": not an experiment written by ubot evolve");
    s.algorithm = j.at("search").at("algorithm").get<std::string>();
    const auto count = [&](const nlohmann::json& v, const char* field) {
      const std::optional<std::size_t> n = integerFromJson<std::size_t>(v);
      if (!n) bad(file + ": field '" + field + "' must be a non-negative integer");
      return *n;
    };
    s.behaviour_dim = count(j.at("behaviour").at("dimension"), "behaviour.dimension");
    if (j.contains("descriptors")) s.descriptor_names = j.at("descriptors").get<std::vector<std::string>>();
    s.generations = count(j.at("generations_per_run"), "generations_per_run");
    runs = j.at("runs").size();
  } catch (const nlohmann::json::exception& e) {
    bad(file + ": " + e.what());
  }
  for (std::size_t r = 0; r < runs; ++r) {
    const RunFiles f = runFiles(dir, r);
    RunSummary run;
    run.run = r;
    if (!std::filesystem::exists(f.generations)) {  // not started yet
      s.runs.push_back(run);
      continue;
    }
    const Csv gens = readCsv(f.generations);
    const std::size_t best = column(gens, "best_objective", f.generations);
    for (std::size_t i = 0; i < gens.rows.size(); ++i)
      run.best_so_far.push_back(gens.rows[i][best].empty()  // every evaluation so far failed
                                    ? -std::numeric_limits<double>::infinity()
                                    : number(gens.rows[i][best], f.generations, i + 2));
    // MAP-Elites' quality-diversity columns, where the table has them.
    const std::optional<std::size_t> coverage = findColumn(gens, "coverage"), qd = findColumn(gens, "qd_score");
    for (std::size_t i = 0; coverage && qd && i < gens.rows.size(); ++i) {
      run.coverage.push_back(number(gens.rows[i][*coverage], f.generations, i + 2));
      run.qd_score.push_back(number(gens.rows[i][*qd], f.generations, i + 2));
    }
    run.complete = run.best_so_far.size() == s.generations;
    if (!run.complete) {  // still running or stopped: not counted, so its results are not needed
      s.runs.push_back(std::move(run));
      continue;
    }
    const Csv results = readCsv(f.results);
    std::vector<std::size_t> b;
    for (std::size_t k = 1; k <= s.behaviour_dim; ++k) {
      std::string name = "b";
      name += std::to_string(k);
      b.push_back(column(results, name, f.results));
    }
    std::vector<std::size_t> d;
    for (const std::string& name : s.descriptor_names) d.push_back(column(results, name, f.results));
    // The gene columns stand between the objective and b1.
    const std::size_t objective = column(results, "objective", f.results);
    const std::size_t genes_end = b.empty() ? results.header.size() : b.front();
    for (std::size_t i = 0; i < results.rows.size() && i < top; ++i) {
      const std::vector<std::string>& row = results.rows[i];
      run.top_objectives.push_back(number(row[objective], f.results, i + 2));
      std::vector<double> genes, behaviour, descriptors;
      for (std::size_t c = objective + 1; c < genes_end; ++c) genes.push_back(number(row[c], f.results, i + 2));
      for (std::size_t c : b) behaviour.push_back(number(row[c], f.results, i + 2));
      for (std::size_t c : d) descriptors.push_back(number(row[c], f.results, i + 2));
      run.top_genes.push_back(std::move(genes));
      run.top_behaviours.push_back(std::move(behaviour));
      run.top_descriptors.push_back(std::move(descriptors));
    }
    s.runs.push_back(std::move(run));
  }
  return s;
}

}  // namespace ubot::search
