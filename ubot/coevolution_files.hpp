#pragma once
// The files of a co-evolution run and their contents (docs/coevolution.md,
// "Files"): the tables hold exact numbers (shortest text that reads back as
// the same double), the state hex floats.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ubot/coevolution.hpp"

namespace ubot::coevolution_files {

inline constexpr const char* kRecord = "coevolution.json";
inline constexpr const char* kState = "state.json";
inline constexpr const char* kGenerations = "generations.csv";
inline constexpr const char* kBest = "best.csv";

std::string generationFile(std::size_t generation);  // generation-007.csv
std::string bestFile(std::size_t rank);              // best-001.json (rank from 1)

// generation,id,parent,operator,modules,locomotive_joints,distance,kept,code,<genes>
std::string generationCsv(const std::vector<Candidate>& evaluated, const std::vector<bool>& kept,
                          const std::vector<std::string>& gene_names);
// generation,evaluated,rejected,episodes,best_id,best_distance,best_modules,best_locomotive_joints,best_code
std::string generationsCsv(const std::vector<CoevolutionGeneration>& history);
// rank,id,generation,file,modules,locomotive_joints,distance,code,<genes>
std::string bestCsv(const std::vector<Candidate>& population, const std::vector<std::string>& gene_names);

nlohmann::json candidateJson(const Candidate& c);
// InputError naming `file` when the entry is not what candidateJson writes.
Candidate candidateFromJson(const nlohmann::json& j, const std::string& file);

}  // namespace ubot::coevolution_files
