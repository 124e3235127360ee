#pragma once
// Controller expressions: joint targets typed as formulas whose free
// variables p1..pK are the genes evolution fills in (docs/controllers.md).
//
//   expr:PART; PART; ...
//   PART   = [TARGET =] FORMULA  |  pK in [LO, HI] [periodic]
//   TARGET = J00 | J10 | J00[k] | J10[k]     (k: module number)
//
// A formula without a target drives every locomotive joint; J00 / J10 drive
// that joint of every module where it is locomotive; J00[k] only module k's.
// The most specific part that names a joint drives it; locomotive joints no
// part names, and all others, are held at 0. Formulas are muParser's syntax
// in t (s), w (omega = 2 pi rad/s), i (the module's wave index, as in eqs. 5
// and 10), m (module number), j (0 for J00, 1 for J10), n (modules) and the
// genes p1..pK, K <= kMaxExpressionGenes; every pk needs its range. E.g. the
// wave controller (eq. 5) is
//   expr:J00 = p1 + p2*sin(w*t + i*p3); p1 in [-pi/2, pi/2];
//        p2 in [0, pi/2]; p3 in [-pi, pi] periodic
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller.hpp"

namespace ubot {

constexpr int kMaxExpressionGenes = 64;

struct ExpressionPart {
  int joint = -1;   // -1: every locomotive joint; 0: J00; 1: J10
  int module = -1;  // -1: every module
  std::string formula;
};

class ControllerExpression {
 public:
  // Parses spec ("expr:..."); throws InputError naming the fault and the
  // character of spec where it is.
  static std::shared_ptr<const ControllerExpression> parse(const std::string& spec);

  const std::vector<ExpressionPart>& parts() const { return parts_; }
  const std::vector<GeneRange>& genes() const { return genes_; }
  // "expr:..." with every bound written out to round-trip: parse(text())
  // gives the same controller, bit for bit.
  const std::string& text() const { return text_; }
  // Which part drives J00 and J10 of every module of c (-1: held at 0).
  // Sets why to "" or to why c cannot be driven (a part that drives no
  // locomotive joint of c).
  std::vector<std::array<int, 2>> drivenBy(const Configuration& c, std::string* why) const;

 private:
  std::vector<ExpressionPart> parts_;
  std::vector<GeneRange> genes_;
  std::string text_;
};

// Evaluates an expression controller's targets for robot r. Holds parsers of
// its own: one per thread (or per block of lanes), never shared.
class ExpressionTargets {
 public:
  ExpressionTargets(const ControllerExpression& e, const Robot& r);
  ~ExpressionTargets();
  ExpressionTargets(ExpressionTargets&&) noexcept;
  ExpressionTargets& operator=(ExpressionTargets&&) noexcept;

  // targets of every model joint at time t; no allocation.
  void operator()(const double* genes, double t, double* targets);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ubot
