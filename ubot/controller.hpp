#pragma once
// The paper's controllers (equations 4, 5 and 10), omega = 2 pi rad/s:
//   independent   theta_i(t) = p1_i + p2_i sin(wt + p3_i)          3 genes per module
//   wave          theta_i(t) = p1 + p2 sin(wt + i p3)               3 genes
//   two-joint-wave J00_i as wave, J10_i = p1 + p2 sin(wt + i p3 + p4)  4 genes
// Only locomotive joints are driven (Robot::config); the others are held at 0.
// The one-joint equations (4, 5) drive J00 and hold J10 at 0. Eq. 4 gives
// each of config.gene_modules its own genes, in that order; i in eqs. 5 and 10
// is config.wave_index (the module's number unless the file says otherwise).
// Expression controllers (controller_expression.hpp) go through the same
// functions.
#include <memory>
#include <string>
#include <vector>

#include "controller_type.hpp"
#include "robot.hpp"

namespace ubot {

struct GeneRange {
  std::string name;  // p1, p2, ... (with the module for eq. 4: p1[3])
  double lo, hi;
  bool periodic = false;  // a phase: lo and hi are the same angle
};

// "independent", "wave", "two-joint-wave" or "expr:..."; throws InputError
// naming them, or the fault in the expression.
Controller parseController(const std::string& name);
// What parseController reads back as c: an expression's text() for one.
std::string controllerName(const Controller& c);
std::vector<GeneRange> geneRanges(const Controller& c, const Robot& r);

// Throws InputError when controller c cannot drive robot r (e.g. eq. 10 on a
// robot without a locomotive J10), naming the controllers that can.
void checkControllerFits(const Controller& c, const Robot& r);

// Checks that c fits r, the gene vector's length and every gene within its
// range. Throws InputError with the gene's name and range.
void checkGenes(const Controller& c, const Robot& r, const std::vector<double>& genes);

class ExpressionTargets;

// Servo targets of every model joint at time t, for one robot with these
// genes, in a loop over steps: an expression is compiled once, at
// construction. Holds state: one per thread (or block of lanes). r must
// outlive it.
class ControllerTargets {
 public:
  ControllerTargets(Controller c, const Robot& r);
  ~ControllerTargets();
  ControllerTargets(ControllerTargets&&) noexcept;
  ControllerTargets& operator=(ControllerTargets&&) noexcept;
  void operator()(const double* genes, double t, double* targets);

 private:
  Controller c_;
  const Robot* r_;
  std::unique_ptr<ExpressionTargets> expression_;
};

// The same for one call (an expression is compiled at every call).
void controllerTargets(const Controller& c, const Robot& r, const double* genes, double t, double* targets);

}  // namespace ubot
