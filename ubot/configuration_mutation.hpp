#pragma once
// The variation operators of co-evolution on a configuration genome, and the
// validity rule every candidate passes before any episode: the module
// budget, at least one locomotive joint, and checkConfiguration (faces used
// once, no overlap in the zero pose, a controller that fits). A draw that
// breaks the rule is redrawn from the same parent, at most `tries` times,
// every refused draw counted (docs/coevolution.md, "Operators", "Validity").
#include <optional>
#include <string>

#include "configuration_genome.hpp"
#include "module_description.hpp"
#include "search/random.hpp"

namespace ubot {

struct ValidityRule {
  const ModuleDescription* module = nullptr;
  ControllerType controller = ControllerType::Wave;
  int min_modules = 1, max_modules = kMaxModules;
};

// "" when g is valid; else why not, in one line.
std::string whyInvalid(const ValidityRule& rule, const ConfigurationGenome& g);

// One operator, drawn uniformly among those that apply to g, with its name:
//   add-module   a new module docked by a random face and turn to a free face
//                of a random module (below the budget's maximum)
//   remove-leaf  a random module other than 0 with nothing docked to it goes
//                (above the budget's minimum); later modules move down one
//   redock       a random module other than 0 docks again: its parent's face,
//                its own face and the turn redrawn among the free ones
//   locomotion   a random module's locomotive joints change to one of the
//                two other choices (none, J00, J00 and J10)
// The result may break the rule; validMutation redraws.
struct Mutation {
  ConfigurationGenome genome;
  std::string op;
};
Mutation mutate(const ConfigurationGenome& g, const ValidityRule& rule, search::Rng& rng);

// What a bounded redraw gave: a valid genome different from the parent and
// from every `known` one (none when every try failed), and the draws refused
// by the rule on the way (a draw equal to a known genome is redrawn
// uncounted: it is valid, only not new).
struct Drawn {
  std::optional<ConfigurationGenome> genome;
  std::string op;
  int rejected = 0;
};
Drawn validMutation(const ConfigurationGenome& parent, const ValidityRule& rule, search::Rng& rng, int tries,
                    const std::vector<const ConfigurationGenome*>& known = {});

// A random valid genome: a module count uniform in the budget, grown by
// add-module draws (each kept only if the tree so far has no overlap), then
// random locomotion; the whole redrawn until the rule holds.
Drawn validRandomGenome(const ValidityRule& rule, search::Rng& rng, int tries);

}  // namespace ubot
