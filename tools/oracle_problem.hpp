#pragma once
// The UBot fitness oracle seen as a search problem: genes within the
// controller's ranges, one of behaviours 1-4 as the behaviour vector, the
// distance walked as the objective, the oracle's failure flag passed through.
// It lives here, between the two, so that search/ knows no physics and ubot/
// knows no search.
#include "search/problem.hpp"
#include "ubot/fitness_oracle.hpp"

namespace tools {

class OracleProblem : public ubot::search::Problem {
 public:
  // behaviour: 1..4 (the paper's behaviours; InputError otherwise). The oracle
  // must outlive the problem.
  OracleProblem(const ubot::FitnessOracle& oracle, int behaviour);

  // One oracle batch for the whole swarm.
  void evaluate(std::span<const double> genes, std::size_t n,
                std::span<ubot::search::EvalResult> out) override;

  int behaviourIndex() const { return behaviour_; }

 private:
  const ubot::FitnessOracle* oracle_;
  int behaviour_;
};

}  // namespace tools
