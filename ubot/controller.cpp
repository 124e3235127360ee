#include "controller.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "controller_expression.hpp"

namespace ubot {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kOmega = 2.0 * kPi;
}  // namespace

Controller::Controller(ControllerType type) : type_(type) {
  if (type == ControllerType::Expression) throw std::logic_error("an expression controller needs its expression");
}

Controller::Controller(std::shared_ptr<const ControllerExpression> expression)
    : type_(ControllerType::Expression), expression_(std::move(expression)) {
  if (!expression_) throw std::logic_error("an expression controller needs its expression");
}

bool operator==(const Controller& a, const Controller& b) {
  if (a.type_ != b.type_) return false;
  return !a.isExpression() || a.expression_->text() == b.expression_->text();
}

Controller parseController(const std::string& name) {
  if (name == "independent") return ControllerType::Independent;
  if (name == "wave") return ControllerType::Wave;
  if (name == "two-joint-wave") return ControllerType::TwoJointWave;
  if (name.rfind("expr:", 0) == 0) return Controller(ControllerExpression::parse(name));
  throw InputError("unknown controller '" + name +
                   "'; allowed: independent, wave, two-joint-wave, or an expression expr:... (docs/controllers.md)");
}

std::string controllerName(const Controller& c) {
  switch (c.type()) {
    case ControllerType::Independent: return "independent";
    case ControllerType::Wave: return "wave";
    case ControllerType::TwoJointWave: return "two-joint-wave";
    case ControllerType::Expression: return c.expression()->text();
  }
  return "?";
}

std::vector<GeneRange> geneRanges(const Controller& c, const Robot& r) {
  if (c.isExpression()) return c.expression()->genes();
  const GeneRange p1{"p1", -kPi / 2, kPi / 2}, p2{"p2", 0.0, kPi / 2};
  const GeneRange p3{"p3", -kPi, kPi, true}, p4{"p4", -kPi, kPi, true};  // phases
  if (c.type() == ControllerType::Wave) return {p1, p2, p3};
  if (c.type() == ControllerType::TwoJointWave) return {p1, p2, p3, p4};
  std::vector<GeneRange> out;
  for (int i : r.config.gene_modules)
    for (GeneRange g : {p1, p2, p3}) {
      g.name += '[';  // not "[" + string: GCC 12 warns falsely (-Wrestrict)
      g.name += std::to_string(i) + "]";
      out.push_back(g);
    }
  return out;
}

void checkControllerFits(const Controller& c, const Robot& r) {
  if (const std::string why = controllerMismatch(r.config, c); !why.empty())
    throw InputError("robot " + r.name + ", controller " + controllerName(c) + ": " + why);
}

void checkGenes(const Controller& c, const Robot& r, const std::vector<double>& genes) {
  checkControllerFits(c, r);
  const std::vector<GeneRange> ranges = geneRanges(c, r);
  if (genes.size() != ranges.size())
    throw InputError("controller " + controllerName(c) + " needs " + std::to_string(ranges.size()) +
                     " genes, got " + std::to_string(genes.size()) + " (robot " + r.name + ")");
  for (std::size_t k = 0; k < genes.size(); ++k)
    if (!(genes[k] >= ranges[k].lo && genes[k] <= ranges[k].hi)) {
      std::ostringstream msg;
      msg << "gene " << k + 1 << " (" << ranges[k].name << ") = " << genes[k] << " is outside its range ["
          << ranges[k].lo << ", " << ranges[k].hi << "]";
      throw InputError(msg.str());
    }
}

namespace {

// Equations 4, 5 and 10.
void builtInTargets(ControllerType c, const Robot& r, const double* g, double t, double* targets) {
  for (int j = 0; j < r.model.numJoints(); ++j) targets[j] = 0.0;
  const Configuration& cf = r.config;
  if (c == ControllerType::Independent) {
    for (std::size_t k = 0; k < cf.gene_modules.size(); ++k)
      targets[r.j00[cf.gene_modules[k]]] = g[3 * k] + g[3 * k + 1] * std::sin(kOmega * t + g[3 * k + 2]);
    return;
  }
  for (int i = 0; i < r.modules; ++i) {
    if (!cf.modules[i].loco00) continue;
    const int w = cf.wave_index[i];
    targets[r.j00[i]] = g[0] + g[1] * std::sin(kOmega * t + w * g[2]);
    if (c == ControllerType::TwoJointWave && cf.modules[i].loco10)
      targets[r.j10[i]] = g[0] + g[1] * std::sin(kOmega * t + w * g[2] + g[3]);
  }
}

}  // namespace

ControllerTargets::ControllerTargets(Controller c, const Robot& r) : c_(std::move(c)), r_(&r) {
  checkControllerFits(c_, r);
  if (c_.isExpression()) expression_ = std::make_unique<ExpressionTargets>(*c_.expression(), r);
}

ControllerTargets::~ControllerTargets() = default;
ControllerTargets::ControllerTargets(ControllerTargets&&) noexcept = default;
ControllerTargets& ControllerTargets::operator=(ControllerTargets&&) noexcept = default;

void ControllerTargets::operator()(const double* genes, double t, double* targets) {
  if (expression_) (*expression_)(genes, t, targets);
  else builtInTargets(c_.type(), *r_, genes, t, targets);
}

void controllerTargets(const Controller& c, const Robot& r, const double* genes, double t, double* targets) {
  if (c.isExpression()) ExpressionTargets(*c.expression(), r)(genes, t, targets);
  else builtInTargets(c.type(), r, genes, t, targets);
}

}  // namespace ubot
