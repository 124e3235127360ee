// libFuzzer harness: what `ubot evolve --resume` reads of a run, i.e. its
// state (JSON with hex floats, config and RNG), its generations table and its
// archive table, restored into a run that then takes one generation. Inputs
// are the three parts separated by kPartSeparator. Anything but the errors
// the readers promise (InputError, std::invalid_argument) is a finding.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_problem.hpp"
#include "search/input_error.hpp"
#include "search/run.hpp"
#include "search/run_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ubot::search;
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (std::size_t from = 0;;) {
    const std::size_t at = input.find(ubot::fuzz::kPartSeparator, from);
    parts.push_back(input.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos || parts.size() == 3) break;
    from = at + std::string(ubot::fuzz::kPartSeparator).size();
  }
  parts.resize(3);
  const TableLayout layout{{"g1", "g2", "g3"}, 2, {}};
  try {
    const std::vector<GenerationRecord> earlier = generationsFromCsv(parts[1], "generations.csv");
    const std::vector<Individual> archived = archiveFromCsv(parts[2], "archive.csv", layout);
    const nlohmann::json state = nlohmann::json::parse(parts[0], nullptr, false);
    if (state.is_discarded()) return 0;
    ubot::fuzz::FuzzProblem problem;
    SearchRun run = SearchRun::restore(state, problem, earlier, archived);
    if (!run.done()) run.step();
    (void)run.save(SearchRun::StateScope::tail).dump();
  } catch (const ubot::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
