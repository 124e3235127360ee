#include "controller_expression.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <regex>

#include <muParser.h>

namespace ubot {

namespace {

constexpr double kPi = std::numbers::pi;
const char* const kNames = "variables t, w, i, m, j, n, p1..p64; constant pi";

std::string trim(const std::string& s, std::size_t* lead = nullptr) {
  const std::size_t a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return lead ? *lead = s.size(), "" : "";
  if (lead) *lead = a;
  return s.substr(a, s.find_last_not_of(" \t\n") - a + 1);
}

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// "p3"; "J10[2]". Appended, not "p" + string: GCC 12 warns falsely (-Wrestrict).
std::string geneName(int k) {
  std::string s = "p";
  s += std::to_string(k);
  return s;
}

std::string targetName(const ExpressionPart& p) {
  std::string s = p.joint == 0 ? "J00" : "J10";
  if (p.module >= 0) s += '[', s += std::to_string(p.module), s += ']';
  return s;
}

// Bad input at character `at` (0-based) of the controller's spec.
[[noreturn]] void fault(const std::string& spec, std::size_t at, const std::string& what) {
  throw InputError("controller '" + spec + "', character " + std::to_string(at + 1) + ": " + what);
}

// The variables every formula may use, bound to one set of values.
struct Variables {
  double t = 0, i = 0, m = 0, j = 0, n = 0;
  double p[kMaxExpressionGenes] = {};

  void bind(mu::Parser& parser) {
    parser.DefineConst("w", 2 * kPi);
    parser.DefineConst("pi", kPi);
    parser.DefineVar("t", &t);
    parser.DefineVar("i", &i);
    parser.DefineVar("m", &m);
    parser.DefineVar("j", &j);
    parser.DefineVar("n", &n);
    for (int k = 0; k < kMaxExpressionGenes; ++k) parser.DefineVar(geneName(k + 1), &p[k]);
  }
};

// A constant such as "-pi/2", at character `at` of spec.
double constant(const std::string& spec, std::size_t at, const std::string& text) {
  mu::Parser parser;
  parser.DefineConst("pi", kPi);
  try {
    parser.SetExpr(text);
    const double x = parser.Eval();
    if (!std::isfinite(x)) fault(spec, at, "bound '" + text + "' is not a finite number");
    return x;
  } catch (const mu::Parser::exception_type& e) {
    fault(spec, at + std::max(0, e.GetPos()), "bound '" + text + "': " + e.GetMsg() + " (only numbers and pi)");
  }
}

// muParser's '=' assigns to a variable; a formula must not change its genes.
std::size_t assignment(const std::string& f) {
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k] != '=') continue;
    const bool paired = (k + 1 < f.size() && f[k + 1] == '=') || (k > 0 && std::string("=<>!").find(f[k - 1]) != std::string::npos);
    if (!paired) return k;
  }
  return std::string::npos;
}

// Checks formula (at character `at` of spec); returns the genes it uses.
std::vector<int> checkFormula(const std::string& spec, std::size_t at, const std::string& formula) {
  if (formula.empty()) fault(spec, at, "empty formula");
  if (const std::size_t k = assignment(formula); k != std::string::npos)
    fault(spec, at + k, "'=' may only follow a target (J00, J10, J00[k], J10[k]) at the start of a part");
  Variables v;
  mu::Parser parser;
  v.bind(parser);
  try {
    parser.SetExpr(formula);
    parser.Eval();
    if (parser.GetNumResults() != 1) fault(spec, at, "one formula per part (parts are separated by ';')");
  } catch (const mu::Parser::exception_type& e) {
    fault(spec, at + std::max(0, e.GetPos()), e.GetMsg() + " (" + kNames + ")");
  }
  std::vector<int> used;
  for (const auto& [name, ptr] : parser.GetUsedVar())
    if (name[0] == 'p') used.push_back(std::stoi(name.substr(1)));
  return used;
}

}  // namespace

namespace {

// "pK in [LO, HI] [periodic]" at character `at` of spec, already matched as m.
GeneRange parseRange(const std::string& spec, std::size_t at, const std::smatch& m) {
  if (m[1].length() > 3 || std::stoi(m[1]) < 1 || std::stoi(m[1]) > kMaxExpressionGenes)
    fault(spec, at, "gene p" + m[1].str() + ": genes are p1 to p" + std::to_string(kMaxExpressionGenes));
  const std::string inner = m[2];
  const std::size_t inner_at = at + m.position(2);
  int depth = 0;
  std::size_t comma = std::string::npos;  // the comma outside any function's parentheses
  for (std::size_t c = 0; c < inner.size() && comma == std::string::npos; ++c)
    if (inner[c] == '(') ++depth;
    else if (inner[c] == ')') --depth;
    else if (inner[c] == ',' && depth == 0) comma = c;
  if (comma == std::string::npos) fault(spec, inner_at, "a range is [lo, hi]");
  std::size_t l0 = 0, l1 = 0;
  const std::string lo = trim(inner.substr(0, comma), &l0), hi = trim(inner.substr(comma + 1), &l1);
  GeneRange g{geneName(std::stoi(m[1])), constant(spec, inner_at + l0, lo), constant(spec, inner_at + comma + 1 + l1, hi),
              m[3].matched};
  if (!(g.lo < g.hi)) fault(spec, inner_at, g.name + ": needs lo < hi, got [" + number(g.lo) + ", " + number(g.hi) + "]");
  return g;
}

// "[TARGET =] FORMULA" at character `at` of spec; adds the genes it uses to first_use.
ExpressionPart parsePart(const std::string& spec, std::size_t at, const std::string& part,
                         std::vector<std::size_t>& first_use) {
  static const std::regex target(R"((J00|J10)\s*(\[\s*([0-9]+)\s*\])?\s*=([^=].*|)$)");
  ExpressionPart p;
  p.formula = part;
  std::size_t formula_at = at;
  std::smatch m;
  if (std::regex_match(part, m, target)) {
    p.joint = m[1] == "J00" ? 0 : 1;
    if (m[3].matched) {
      if (m[3].length() > 3) fault(spec, at + m.position(3), "module number " + m[3].str() + " is too large");
      p.module = std::stoi(m[3]);
    }
    std::size_t lead = 0;
    p.formula = trim(m[4], &lead);
    formula_at = at + m.position(4) + lead;
  } else if (part[0] == 'J' && assignment(part) != std::string::npos) {
    fault(spec, at, "a target is J00, J10, J00[k] or J10[k], then '='");
  }
  for (int k : checkFormula(spec, formula_at, p.formula))
    if (first_use[k] == std::string::npos) first_use[k] = formula_at;
  return p;
}

}  // namespace

std::shared_ptr<const ControllerExpression> ControllerExpression::parse(const std::string& spec) {
  const std::string prefix = "expr:";
  if (spec.rfind(prefix, 0) != 0) throw InputError("controller '" + spec + "': an expression starts with 'expr:'");
  static const std::regex range(R"(p([0-9]+)\s+in\s*\[(.*)\]\s*(periodic)?)");

  auto e = std::make_shared<ControllerExpression>();
  std::vector<std::optional<GeneRange>> ranges(kMaxExpressionGenes + 1);
  std::vector<std::size_t> first_use(kMaxExpressionGenes + 1, std::string::npos);
  for (std::size_t start = prefix.size(); start <= spec.size();) {
    const std::size_t end = std::min(spec.find(';', start), spec.size());
    std::size_t lead = 0;
    const std::string part = trim(spec.substr(start, end - start), &lead);
    const std::size_t at = start + lead;
    start = end + 1;
    if (part.empty()) continue;
    std::smatch m;
    if (std::regex_match(part, m, range)) {
      const GeneRange g = parseRange(spec, at, m);
      std::optional<GeneRange>& slot = ranges[std::stoi(m[1])];
      if (slot) fault(spec, at, g.name + " has two ranges");
      slot = g;
      continue;
    }
    const ExpressionPart p = parsePart(spec, at, part, first_use);
    for (const ExpressionPart& q : e->parts_)
      if (q.joint == p.joint && q.module == p.module) fault(spec, at, "two formulas for the same target");
    e->parts_.push_back(p);
  }
  if (e->parts_.empty()) fault(spec, prefix.size(), "no formula (e.g. expr:p1 + p2*sin(w*t + i*p3); p1 in [...]; ...)");

  int K = 0;  // genes p1..pK: the largest index named
  for (int k = 1; k <= kMaxExpressionGenes; ++k)
    if (ranges[k] || first_use[k] != std::string::npos) K = k;
  if (K == 0) fault(spec, prefix.size(), "an expression controller needs at least one gene, p1 (with its range)");
  for (int k = 1; k <= K; ++k) {
    const std::string pk = geneName(k);
    if (!ranges[k])
      fault(spec, first_use[k] == std::string::npos ? spec.size() : first_use[k],
            pk + " has no range: add '; " + pk + " in [lo, hi]' (genes p1..p" + std::to_string(K) + " each need one)");
    e->genes_.push_back(*ranges[k]);
  }

  e->text_ = prefix;
  for (const ExpressionPart& p : e->parts_) {
    if (e->text_.size() > prefix.size()) e->text_ += "; ";
    if (p.joint >= 0) e->text_ += targetName(p) + " = ";
    e->text_ += p.formula;
  }
  for (const GeneRange& g : e->genes_)
    e->text_ += "; " + g.name + " in [" + number(g.lo) + ", " + number(g.hi) + "]" + (g.periodic ? " periodic" : "");
  return e;
}

std::vector<std::array<int, 2>> ControllerExpression::drivenBy(const Configuration& c, std::string* why) const {
  const int n = static_cast<int>(c.modules.size());
  std::vector<std::array<int, 2>> by(n, {-1, -1});
  std::vector<std::array<int, 2>> rank(n, {-1, -1});  // how specific the driving part is
  why->clear();
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const ExpressionPart& p = parts_[k];
    const std::string name = p.joint < 0 ? "the formula for every joint" : targetName(p);
    if (p.module >= n) {
      *why = name + ": the robot has modules 0 to " + std::to_string(n - 1);
      return by;
    }
    const int specific = (p.joint >= 0) + (p.module >= 0);
    bool drives = false;
    for (int m = 0; m < n; ++m) {
      if (p.module >= 0 && m != p.module) continue;
      for (int j = 0; j < 2; ++j) {
        const bool loco = j == 0 ? c.modules[m].loco00 : c.modules[m].loco10;
        if (!loco || (p.joint >= 0 && p.joint != j)) continue;
        drives = true;
        if (specific > rank[m][j]) rank[m][j] = specific, by[m][j] = static_cast<int>(k);
      }
    }
    if (!drives) {
      *why = name + " drives no locomotive joint of this configuration";
      return by;
    }
  }
  return by;
}

struct ExpressionTargets::Impl {
  struct Drive {
    int joint, part;
    double i, m, j;
  };
  Variables v;
  std::vector<std::unique_ptr<mu::Parser>> parsers;  // one per part, all bound to v
  std::vector<Drive> drives;
  int joints = 0, genes = 0;
};

ExpressionTargets::ExpressionTargets(const ControllerExpression& e, const Robot& r) : impl_(std::make_unique<Impl>()) {
  Impl& x = *impl_;
  std::string why;
  const std::vector<std::array<int, 2>> by = e.drivenBy(r.config, &why);
  if (!why.empty()) throw InputError("robot " + r.name + ", controller " + e.text() + ": " + why);
  x.joints = r.model.numJoints();
  x.genes = static_cast<int>(e.genes().size());
  x.v.n = r.modules;
  for (const ExpressionPart& p : e.parts()) {
    auto& parser = x.parsers.emplace_back(std::make_unique<mu::Parser>());
    x.v.bind(*parser);
    parser->SetExpr(p.formula);
    parser->Eval();  // compiles it now, not in the first step
  }
  for (int m = 0; m < r.modules; ++m)
    for (int j = 0; j < 2; ++j)
      if (by[m][j] >= 0)
        x.drives.push_back({j == 0 ? r.j00[m] : r.j10[m], by[m][j], static_cast<double>(r.config.wave_index[m]),
                            static_cast<double>(m), static_cast<double>(j)});
}

ExpressionTargets::~ExpressionTargets() = default;
ExpressionTargets::ExpressionTargets(ExpressionTargets&&) noexcept = default;
ExpressionTargets& ExpressionTargets::operator=(ExpressionTargets&&) noexcept = default;

void ExpressionTargets::operator()(const double* genes, double t, double* targets) {
  Impl& x = *impl_;
  for (int k = 0; k < x.joints; ++k) targets[k] = 0.0;
  for (int k = 0; k < x.genes; ++k) x.v.p[k] = genes[k];
  x.v.t = t;
  for (const Impl::Drive& d : x.drives) {
    x.v.i = d.i, x.v.m = d.m, x.v.j = d.j;
    targets[d.joint] = x.parsers[d.part]->Eval();
  }
}

}  // namespace ubot
