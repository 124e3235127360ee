#include "ubot/coevolution_files.hpp"

#include <cmath>
#include <cstdio>

#include "search/hexfloat.hpp"
#include "search/input_error.hpp"
#include "search/run_files.hpp"

namespace ubot::coevolution_files {
namespace {

std::string numbered(const char* prefix, std::size_t n, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%03zu%s", prefix, n, suffix);
  return name;
}

std::string geneCells(const std::vector<double>& genes) {
  std::string s;
  for (double g : genes) {
    s += ',';
    s += search::exactNumber(g);
  }
  return s;
}

std::string geneHeader(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) {
    s += ',';
    s += n;
  }
  return s;
}

std::string shape(const Candidate& c) {
  return std::to_string(c.genome.modules.size()) + "," + std::to_string(locomotiveJoints(c.genome));
}

}  // namespace

std::string generationFile(std::size_t generation) { return numbered("generation-", generation, ".csv"); }
std::string bestFile(std::size_t rank) { return numbered("best-", rank, ".json"); }

std::string generationCsv(const std::vector<Candidate>& evaluated, const std::vector<bool>& kept,
                          const std::vector<std::string>& gene_names) {
  std::string csv = "generation,id,parent,operator,modules,locomotive_joints,distance,kept,code" + geneHeader(gene_names) + "\n";
  for (std::size_t i = 0; i < evaluated.size(); ++i) {
    const Candidate& c = evaluated[i];
    csv += std::to_string(c.generation) + "," + std::to_string(c.id) + "," + std::to_string(c.parent) + "," + c.op +
           "," + shape(c) + "," + search::exactNumber(c.distance) + "," + (kept[i] ? "1" : "0") + "," +
           genomeCode(c.genome) + geneCells(c.genes) + "\n";
  }
  return csv;
}

std::string generationsCsv(const std::vector<CoevolutionGeneration>& history) {
  std::string csv =
      "generation,evaluated,rejected,episodes,best_id,best_distance,best_modules,best_locomotive_joints,best_code\n";
  for (const CoevolutionGeneration& h : history)
    csv += std::to_string(h.generation) + "," + std::to_string(h.evaluated) + "," + std::to_string(h.rejected) + "," +
           std::to_string(h.episodes) + "," + std::to_string(h.best.id) + "," +
           search::exactNumber(h.best.distance) + "," + shape(h.best) + "," + genomeCode(h.best.genome) + "\n";
  return csv;
}

std::string bestCsv(const std::vector<Candidate>& population, const std::vector<std::string>& gene_names) {
  std::string csv = "rank,id,generation,file,modules,locomotive_joints,distance,code" + geneHeader(gene_names) + "\n";
  for (std::size_t r = 0; r < population.size(); ++r) {
    const Candidate& c = population[r];
    csv += std::to_string(r + 1) + "," + std::to_string(c.id) + "," + std::to_string(c.generation) + "," +
           bestFile(r + 1) + "," + shape(c) + "," + search::exactNumber(c.distance) + "," + genomeCode(c.genome) +
           geneCells(c.genes) + "\n";
  }
  return csv;
}

nlohmann::json candidateJson(const Candidate& c) {
  nlohmann::json genes = nlohmann::json::array();
  for (double g : c.genes) genes.push_back(search::toHexString(g));
  return {{"id", c.id},
          {"parent", c.parent},
          {"generation", c.generation},
          {"operator", c.op},
          {"code", genomeCode(c.genome)},
          {"genes", genes},
          {"distance", search::toHexString(c.distance)}};
}

Candidate candidateFromJson(const nlohmann::json& j, const std::string& file) {
  Candidate c;
  try {
    c.id = j.at("id").get<std::uint64_t>();
    c.parent = j.at("parent").get<std::uint64_t>();
    c.generation = j.at("generation").get<std::size_t>();
    c.op = j.at("operator").get<std::string>();
    c.genome = genomeFromCode(j.at("code").get<std::string>(), file);
    for (const auto& g : j.at("genes")) c.genes.push_back(search::fromHexString(g.get<std::string>(), "genes"));
    c.distance = search::fromHexString(j.at("distance").get<std::string>(), "distance");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": a candidate is not what ubot coevolve writes: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(file + ": a candidate is not what ubot coevolve writes: " + e.what());
  }
  return c;
}

}  // namespace ubot::coevolution_files
